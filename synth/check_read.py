#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Checks that Yosys reads the binary32 units as Verilator does (docs/design.md §11, "The subset
# both tools read"): each unit, as Yosys elaborates it (read, proc, flatten) and optimises it, is
# run through its pipeline by Yosys's SAT solver on a few dozen operands, one issued per cycle, and
# every result must be the correctly rounded one on the cycle the unit's latency names. The
# simulation suite checks the same units under Verilator against the golden model bit for bit;
# this test catches a construct that Yosys reads differently (it found a typed localparam's '1
# read as 1).
#
# Expected results come from Python's binary64 arithmetic rounded once to binary32, which is the
# correctly rounded binary32 result for +, -, * and / (binary64 carries more than 2p + 2 bits);
# exp's operands are ones whose binary64 exp lies far from a binary32 rounding boundary.
#
#   synth/check_read.py [UNIT...]      (default: fp_addsub fp_mul fp_div fp_exp)
import math
import os
import random
import re
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CANONICAL_NAN = 0x7FC00000


def latency(name):
    with open(os.path.join(ROOT, "hdl", "fp_unit_latencies.svh")) as f:
        m = re.search(r"localparam int unsigned %s\s*=\s*(\d+);" % name, f.read())
    return int(m.group(1))


def f32(x):
    try:
        bits = struct.unpack("<I", struct.pack("<f", x))[0]
    except OverflowError:
        bits = 0x7F800000 if x > 0 else 0xFF800000
    return CANONICAL_NAN if math.isnan(x) else bits


def val(bits):
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def op_add(a, b, sub):
    x, y = val(a), val(b)
    if sub:
        y = -y
    if math.isinf(x) and math.isinf(y) and x != y:
        return CANONICAL_NAN
    r = x + y
    # an exact zero sum is +0 unless both addends are -0
    if r == 0:
        both_neg = math.copysign(1, x) < 0 and math.copysign(1, y) < 0
        return 0x80000000 if both_neg else 0
    return f32(r)


def op_mul(a, b):
    x, y = val(a), val(b)
    if (math.isinf(x) and y == 0) or (x == 0 and math.isinf(y)):
        return CANONICAL_NAN
    return f32(x * y)


def op_div(a, b):
    x, y = val(a), val(b)
    if math.isnan(x) or math.isnan(y) or (x == 0 and y == 0) or (math.isinf(x) and math.isinf(y)):
        return CANONICAL_NAN
    if y == 0:
        neg = (math.copysign(1, x) < 0) != (math.copysign(1, y) < 0)
        return 0xFF800000 if neg else 0x7F800000
    return f32(x / y)


def op_exp(a):
    x = val(a)
    if math.isnan(x):
        return CANONICAL_NAN
    try:
        return f32(math.exp(x))
    except OverflowError:
        return 0x7F800000


SPECIAL = [0x00000000, 0x80000000, 0x7F800000, 0xFF800000, 0x7FC00001, 0x00000001, 0x007FFFFF,
           0x00800000, 0x7F7FFFFF, 0x3F800000, 0xBF800000, 0x40490FDB]


def operand_pairs(rng, n):
    pairs = [(a, b) for a in SPECIAL[:6] for b in SPECIAL[:6]][::5]
    pairs += [(0x3FC00000, 0x40000000), (0x7F7FFFFF, 0x7F7FFFFF), (0x00800000, 0x3F000000),
              (0x3F800001, 0xBF800000), (0x4B000001, 0xCB000000)]
    while len(pairs) < n:
        pairs.append((rng.getrandbits(32), rng.getrandbits(32)))
    return pairs


def exp_safe(rng, n):
    out = [0x00000000, 0x80000000, 0x7F800000, 0xFF800000, 0x7FC00001, 0x42FE0000, 0xC2FE0000,
           0x33000000]
    while len(out) < n:
        a = f32(rng.uniform(-80.0, 80.0))
        e = math.exp(val(a))
        lo, hi = val(f32(e)), 0.0
        # keep operands whose binary64 exp is well inside a binary32 rounding interval
        ulp = math.ulp(lo) * 2**29 if lo > 0 else 1
        m = math.frexp(e)[0] * 2**25
        if abs(m - round(m)) > 1e-3 and not math.isinf(e):
            out.append(a)
    return out


UNITS = {
    "fp_addsub": ("AddSubLatency", ["sub_i", "a_i", "b_i"]),
    "fp_mul": ("MulLatency", ["a_i", "b_i"]),
    "fp_div": ("DivLatency", ["a_i", "b_i"]),
    "fp_exp": ("ExpLatency", ["a_i"]),
}


def vectors(unit, rng, n):
    if unit == "fp_addsub":
        v = []
        for i, (a, b) in enumerate(operand_pairs(rng, n)):
            v.append(((i % 2, a, b), op_add(a, b, i % 2)))
        return v
    if unit == "fp_mul":
        return [((a, b), op_mul(a, b)) for a, b in operand_pairs(rng, n)]
    if unit == "fp_div":
        return [((a, b), op_div(a, b)) for a, b in operand_pairs(rng, n)]
    return [((a,), op_exp(a)) for a in exp_safe(rng, n)]


def run(unit, node, count):
    lat_name, inputs = UNITS[unit]
    lat = latency(lat_name)
    vecs = vectors(unit, random.Random(unit), count)
    steps = len(vecs) + lat + 1
    sets = ["-set en_i 1", "-set rst_ni 1"]
    for step in range(1, steps + 1):
        k = step - 1
        if k < len(vecs):
            sets.append("-set-at %d valid_i 1" % step)
            for name, value in zip(inputs, vecs[k][0]):
                width = 1 if name == "sub_i" else 32
                sets.append("-set-at %d %s %d'h%x" % (step, name, width, value))
        else:
            sets.append("-set-at %d valid_i 0" % step)
            for name in inputs:
                sets.append("-set-at %d %s 0" % (step, name))
    with open(os.path.join(ROOT, "hdl", "files.f")) as f:
        sources = [l.strip() for l in f if l.strip() and not l.strip().startswith("//")]
    # After the reading, the word-level optimisations synthesis runs too (opt -full, wreduce,
    # peepopt): they keep the logic's meaning and make the SAT problem about half as large.
    script = ("read_verilog -sv -DSYNTHESIS %s; hierarchy -check -top %s; proc; flatten; opt; "
              "memory_map; opt; async2sync; dffunmap; opt -full; wreduce; peepopt; opt -full; "
              "wreduce; opt_clean -purge; sat -seq %d -set-init-zero %s "
              "-show valid_o,res_o" % (" ".join(sources), unit, steps, " ".join(sets)))
    out = subprocess.run([node, os.path.join(ROOT, "synth", "yosys.mjs"), "--in", "hdl", "--",
                          "-p", script], cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        sys.stdout.write(out.stdout[-3000:] + out.stderr[-3000:])
        return False
    got = {}
    for m in re.finditer(r"^\s+(\d+)\s+\\(valid_o|res_o)\s+\S+\s+\S+\s+([01]+)\s*$", out.stdout, re.M):
        got[(int(m.group(1)), m.group(2))] = int(m.group(3), 2)
    ok = True
    for k, (ops, want) in enumerate(vecs):
        step = k + 1 + lat
        valid, res = got.get((step, "valid_o")), got.get((step, "res_o"))
        if valid != 1 or res != want:
            ok = False
            print("%s: operands %s: got valid %s result %s on cycle %d, want 0x%08x" %
                  (unit, " ".join("0x%x" % o for o in ops), valid,
                   "none" if res is None else "0x%08x" % res, lat, want))
    extra = [s for (s, n), v in got.items() if n == "valid_o" and v and not 1 + lat <= s <= len(vecs) + lat]
    if extra:
        ok = False
        print("%s: valid_o set on cycles %s, where no result is due" % (unit, sorted(extra)))
    print("%s: %d operations, %s" % (unit, len(vecs), "every result correctly rounded on its cycle" if ok else "MISMATCH"))
    return ok


def main():
    units = sys.argv[1:] or list(UNITS)
    node = os.environ.get("NODE", "node")
    results = [run(u, node, 24) for u in units]
    sys.exit(0 if all(results) else 1)


if __name__ == "__main__":
    main()
