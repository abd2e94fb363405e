#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Reads the netlists synth/synth.sh wrote and writes the resource and logic-depth report
# (docs/design.md §11, "Synthesis"): per module and target the LUTs, flip-flops, DSP blocks and
# their 18-bit-element equivalent and memory bits, one operator beside the paper's Table 6, the
# replica limits recomputed, and the LUT levels between registers against the depth budget.
#
#   synth/report.py SYNTH_DIR NAME...        writes SYNTH_DIR/resources.md and prints it
#   synth/report.py --check-mapped JSON      exits 1 unless the netlist is all mapped cells
#   synth/report.py --check-depth JSON       exits 1 unless every stage is within the budget
#
# LUT levels (docs/design.md §11, "The depth budget"): a LUT is one level; a register
# (flip-flop), a memory port and a DSP block (a multiplier) end a path and start the next; a path
# into a submodule's input port continues inside it. A carry chain (an $alu of the generic netlist,
# a carry-chain cell on the Intel target) is one level from its data inputs and none along the
# chain; a LUT of up to 4 inputs before an $alu is in the adder's level.
import json
import os
import sys
from collections import defaultdict

# The paper's Table 6: one emotion operator on Stratix III.
PAPER = {"comb_aluts": 4091, "mem_aluts": 662, "registers": 5640, "mem_bits": 17536,
         "dsp18": 51}
# DSP elements of the paper's devices (docs/design.md §4; paper Tables 7 and 8) and the replica
# counts the paper reports for them.
DEVICES = [("Stratix III (EP3SL150)", 384, 7), ("Stratix IV (EP4SGX230)", 1288, 8)]
# The depth budget (docs/design.md §11, "The depth budget"): the paper's Stratix IV clock at 8
# replicas, less the register's overhead (clock to output, setup, and a margin for clock skew),
# over the delay of one LUT level with its routing: a LUT's delay as the Stratix II handbook
# gives it at its fastest speed grade (a 40-nm Stratix IV is no slower) and an assumed hop of
# local routing.
PERIOD_NS = 1000.0 / 230.47
REGISTER_OVERHEAD_NS = 0.5
LUT_NS = 0.38
ROUTING_NS = 0.30
LEVEL_NS = LUT_NS + ROUTING_NS
BUDGET = int((PERIOD_NS - REGISTER_OVERHEAD_NS) / LEVEL_NS)

SEQ_PREFIXES = ("$_DFF", "$_SDFF", "$_DLATCH", "$_ALDFF", "$_DFFSR", "$_SR_", "MISTRAL_FF")
# An ALM in arithmetic mode puts two 4-input LUTs before each adder bit (Cyclone V handbook).
PRE_ADDER_INPUTS = 4
LATCH_PREFIXES = ("$_DLATCH", "$dlatch", "$_SR_", "$sr")


def top_module(netlist):
    # Yosys writes an attribute's value as a binary string
    for name, mod in netlist["modules"].items():
        if int(str(mod.get("attributes", {}).get("top", "0")), 2):
            return name, mod
    raise SystemExit("no top module in netlist")


def load(path):
    with open(path) as f:
        netlist = json.load(f)
    return netlist, top_module(netlist)


def load_targets(out_dir, run):
    """The run's Cyclone V and generic 6-LUT netlists, each as load() gives it."""
    return (load(os.path.join(out_dir, run + ".intel.json")),
            load(os.path.join(out_dir, run + ".lut6.json")))


def is_seq(t):
    return t.startswith(SEQ_PREFIXES)


def is_lut(t):
    return t == "$lut" or t == "$alu" or (t.startswith("MISTRAL_ALUT") and t != "MISTRAL_ALUT_ARITH") or t == "MISTRAL_NOT"


def is_mem(t):
    return t.startswith("$mem") or t in ("MISTRAL_M10K", "MISTRAL_MLAB")


def is_dsp(t):
    return t == "$mul" or t.startswith("MISTRAL_MUL")


def dsp18(cell):
    t = cell["type"]
    if t == "MISTRAL_MUL27X27":
        return 2.0  # a Cyclone V DSP block: one 27x27 or two 18x19 multipliers
    if t == "MISTRAL_MUL18X18":
        return 1.0
    if t == "MISTRAL_MUL9X9":
        return 0.5
    p = cell["parameters"]
    a, b = int(p["A_WIDTH"], 2), int(p["B_WIDTH"], 2)
    return float(-(-a // 18) * -(-b // 18))


def submodule(netlist, t):
    """The netlist's own module that a cell of type t instantiates, or None for a primitive."""
    mod = netlist["modules"].get(t)
    if mod is None or int(str(mod.get("attributes", {}).get("blackbox", "0")), 2):
        return None
    return mod


def resources(netlist, mod):
    """The module's cells, with every instance of a submodule counted in full."""
    r = defaultdict(float)
    for cell in mod["cells"].values():
        t = cell["type"]
        sub = submodule(netlist, t)
        if sub is not None:
            for k, v in resources(netlist, sub).items():
                r[k] += v
            continue
        if t == "$alu":
            r["luts"] += int(cell["parameters"]["Y_WIDTH"], 2)
        elif is_lut(t) or t == "MISTRAL_ALUT_ARITH":
            r["luts"] += 1
        elif is_seq(t):
            r["ffs"] += 1
        elif is_dsp(t):
            r["dsp"] += 1
            r["dsp18"] += dsp18(cell)
        elif t == "$mem_v2":
            p = cell["parameters"]
            r["mem_bits"] += int(p["WIDTH"], 2) * int(p["SIZE"], 2)
            r["memories"] += 1
        elif t == "MISTRAL_M10K":
            r["m10k"] += 1
        elif t == "MISTRAL_MLAB":
            r["mlab_cells"] += 1
        if t.startswith(LATCH_PREFIXES):
            r["latches"] += 1
    return r


def used_modules(netlist, name, seen=None):
    seen = [] if seen is None else seen
    if name not in seen:
        seen.append(name)
        for cell in netlist["modules"][name]["cells"].values():
            if submodule(netlist, cell["type"]) is not None:
                used_modules(netlist, cell["type"], seen)
    return seen


def depth_hier(netlist, name):
    """depth() of every module the top uses, a path into a submodule continuing inside it: an
    instance's stage is the logic before its input port plus the submodule's logic from that port
    to its first registers (port_depth), so a module's ports cut no path."""
    stages = {}
    memo = {}
    for m in used_modules(netlist, name):
        prefix = "" if m == name else m.split("\\")[-1] + ": "
        for k, v in depth(netlist, netlist["modules"][m], memo=memo).items():
            stages[prefix + k] = max(stages.get(prefix + k, 0), v)
    return stages


# A path from a module's input port is found by starting that port this many levels up.
PORT_OFFSET = 1 << 20


def port_depth(netlist, mod_name, port, memo):
    """The LUT levels from the module's input `port` to the registers (or deeper submodules'
    registers) it reaches; 0 where it reaches none through logic."""
    key = (mod_name, port)
    if key not in memo:
        memo[key] = 0  # a recursive instance cannot occur; guards the memo while computing
        mod = netlist["modules"][mod_name]
        levels = depth(netlist, mod, source_port=port, memo=memo).values()
        memo[key] = max([v - PORT_OFFSET for v in levels if v >= PORT_OFFSET] or [0])
    return memo[key]


def depth(netlist, mod, source_port=None, memo=None):
    """Per register (named by its output net), the LUT levels of the logic before it. With
    source_port, that input port starts at PORT_OFFSET (paths from it can be told apart)."""
    memo = {} if memo is None else memo
    cells = mod["cells"]
    driver = {}
    for name, cell in cells.items():
        dirs = cell.get("port_directions", {})
        for port, bits in cell["connections"].items():
            if dirs.get(port) == "output":
                for b in bits:
                    if isinstance(b, int):
                        driver[b] = (name, port)
    start = {}
    if source_port is not None:
        for b in mod["ports"][source_port]["bits"]:
            if isinstance(b, int):
                start[b] = PORT_OFFSET

    def pre_adder(name):
        """A $lut of at most PRE_ADDER_INPUTS inputs, as an adder's operand or carry-in: on an ALM
        in arithmetic mode such logic is the LUT in front of the adder bit (duplicated there where
        other logic reads it too), so the adder's level counts from the LUT's inputs."""
        cell = cells[name]
        return cell["type"] == "$lut" and \
            len([b for b in cell["connections"]["A"] if isinstance(b, int)]) <= PRE_ADDER_INPUTS

    level = {}

    def cell_level(name, port):
        cell = cells[name]
        t = cell["type"]
        if not (is_lut(t) or t == "MISTRAL_ALUT_ARITH"):
            return 0
        key = (name, port)
        if key in level:
            return level[key]
        # iterative DFS over the LUT cone
        stack = [key]
        while stack:
            n, p = stack[-1]
            c = cells[n]
            pending = []
            best = 0
            dirs = c.get("port_directions", {})
            for ip, bits in c["connections"].items():
                if dirs.get(ip) != "input":
                    continue
                weight = 0 if (c["type"] == "MISTRAL_ALUT_ARITH" and ip == "CI") else 1
                for b in bits:
                    if not isinstance(b, int) or b not in driver:
                        best = max(best, start.get(b, 0) + weight)
                        continue
                    dn, dp = driver[b]
                    dt = cells[dn]["type"]
                    w = 0 if (c["type"] == "$alu" and ip in ("A", "B", "CI") and pre_adder(dn)) else weight
                    if not (is_lut(dt) or dt == "MISTRAL_ALUT_ARITH"):
                        best = max(best, w)
                    elif (dn, dp) in level:
                        best = max(best, level[(dn, dp)] + w)
                    else:
                        pending.append((dn, dp))
            if pending:
                stack.extend(pending)
            else:
                level[(n, p)] = best
                stack.pop()
        return level[key]

    def bit_level(b):
        if not isinstance(b, int):
            return 0
        if b not in driver:
            return start.get(b, 0)
        return cell_level(*driver[b])

    names = {}
    for net, info in mod["netnames"].items():
        if net.startswith("$"):
            continue
        for b in info["bits"]:
            if isinstance(b, int) and (b not in names or len(net) < len(names[b])):
                names[b] = net
    stages = defaultdict(int)
    for name, cell in cells.items():
        t = cell["type"]
        dirs = cell.get("port_directions", {})
        sub = submodule(netlist, t)
        if not (is_seq(t) or is_mem(t) or is_dsp(t) or sub is not None):
            continue
        if sub is not None:
            # The logic before each input port, continued inside the submodule.
            d = 0
            for p, bits in cell["connections"].items():
                if dirs.get(p) == "input" or (dirs.get(p) is None and p in sub["ports"] and
                                              sub["ports"][p]["direction"] == "input"):
                    glue = max([bit_level(b) for b in bits] or [0])
                    inner = port_depth(netlist, t, p, memo)
                    if inner > 0 or glue > 0:
                        d = max(d, glue + inner)
            stages["instance " + name] = max(stages["instance " + name], d)
            continue
        d = max([bit_level(b) for p, bits in cell["connections"].items()
                 if dirs.get(p) == "input" for b in bits] or [0])
        outs = [b for p, bits in cell["connections"].items() if dirs.get(p) == "output" for b in bits]
        label = next((names[b] for b in outs if isinstance(b, int) and b in names), name)
        if is_mem(t):
            label = "memory " + label
        elif is_dsp(t):
            label = "DSP " + label
        stages[label] = max(stages[label], d)
    for port, info in mod["ports"].items():
        if info["direction"] == "output":
            stages["output " + port] = max([bit_level(b) for b in info["bits"]] or [0])
    return stages


def check_mapped(path):
    """A Cyclone V netlist (*.intel.json) must be device cells only, memories in M10K or MLAB; a
    generic one (*.lut6.json) LUTs, flip-flops, multipliers and memories. No latches in either."""
    netlist, (name, mod) = load(path)
    if path.endswith(".intel.json"):
        allowed = ("MISTRAL_FF", "MISTRAL_ALUT", "MISTRAL_NOT", "MISTRAL_MUL", "MISTRAL_M10K",
                   "MISTRAL_MLAB", "$scopeinfo")
    else:
        allowed = ("$lut", "$alu", "$mul", "$mem_v2", "$scopeinfo") + SEQ_PREFIXES
    bad = defaultdict(int)
    for cell in mod["cells"].values():
        t = cell["type"]
        if t.startswith(LATCH_PREFIXES) or not t.startswith(allowed):
            bad[t] += 1
    r = resources(netlist, mod)
    if bad:
        print("%s: unmapped or latch cells: %s" % (name, dict(bad)))
        return 1
    if r["luts"] == 0 or r["ffs"] == 0:
        print("%s: no LUTs or no flip-flops: not a mapped unit" % name)
        return 1
    print("%s: %d LUTs, %d flip-flops, %d memories, %d M10K, %d MLAB cells, %d multipliers, all mapped" %
          (name, r["luts"], r["ffs"], r["memories"], r["m10k"], r["mlab_cells"], r["dsp"]))
    return 0


def check_depth(path):
    """Exits 1 unless every stage of the netlist is within the depth budget."""
    netlist, (name, _) = load(path)
    stages = depth_hier(netlist, name)
    over = sorted(((v, k) for k, v in stages.items() if v > BUDGET), reverse=True)
    for v, k in over:
        print("%s: %s holds %d LUT levels, over the budget of %d" % (name, k, v, BUDGET))
    if not over:
        print("%s: %d stages, the deepest %d LUT levels, within the budget of %d" % (
            name, len(stages), max(stages.values() or [0]), BUDGET))
    return 1 if over else 0


def fmt(x):
    return "%d" % x if float(x).is_integer() else "%.1f" % x


def main():
    if sys.argv[1:2] == ["--check-mapped"]:
        sys.exit(check_mapped(sys.argv[2]))
    if sys.argv[1:2] == ["--check-depth"]:
        sys.exit(check_depth(sys.argv[2]))
    out_dir, runs = sys.argv[1], sys.argv[2:]
    # A module synthesized both flattened and with its hierarchy kept (NAME and NAME_hier) takes
    # its resources from the flattened run and its depth from the hierarchical one.
    names = []
    for run in runs:
        base = run[:-len("_hier")] if run.endswith("_hier") else run
        if base not in names:
            names.append(base)
    rows, depths = [], {}
    for name in names:
        res_run = name if name in runs else name + "_hier"
        depth_run = name + "_hier" if name + "_hier" in runs else name
        (ni, (ti, intel)), (nl, (tl, lut6)) = load_targets(out_dir, res_run)
        rows.append((name, resources(ni, intel), resources(nl, lut6)))
        if depth_run != res_run:
            (ni, (ti, intel)), (nl, (tl, lut6)) = load_targets(out_dir, depth_run)
        depths[name] = (depth_hier(nl, tl), depth_hier(ni, ti))
    md = []
    md.append("# Synthesis: resources and logic depth\n")
    version = "unknown"
    with open(os.path.join(out_dir, runs[0] + ".lut6.log")) as f:
        for line in f:
            if line.strip().startswith("Yosys "):
                version = line.strip()
                break
    md.append("Written by `make synth` (synth/synth.sh, synth/report.py; docs/design.md §11). "
              "%s.\n" % version)
    md.append("## Resources\n")
    md.append("Cyclone V (`synth_intel_alm`): ALUTs (LUT and carry-chain cells; Yosys does not pack "
              "ALMs), flip-flops, DSP blocks and their 18-bit equivalent (a 27x27 block is two "
              "18x18), M10K blocks and MLAB bits. Generic 6-LUT with carry chains: LUTs (an "
              "adder a LUT a bit), flip-flops, multipliers kept as DSP cells (18-bit equivalent: "
              "18x18 tiles), memory bits of the inferred memories.\n")
    md.append("| module | C5 ALUTs | C5 FFs | C5 DSP blocks | C5 DSP 18-bit | C5 M10K | C5 MLAB bits "
              "| LUT6 | LUT6 FFs | LUT6 multipliers | LUT6 18-bit | memories | memory bits |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, ri, rl in rows:
        md.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            name, fmt(ri["luts"]), fmt(ri["ffs"]), fmt(ri["dsp"]), fmt(ri["dsp18"]),
            fmt(ri["m10k"]), fmt(ri["mlab_cells"] * 32), fmt(rl["luts"]), fmt(rl["ffs"]),
            fmt(rl["dsp"]), fmt(rl["dsp18"]), fmt(rl["memories"]), fmt(rl["mem_bits"])))
    md.append("")
    op = next((r for r in rows if r[0] == "emo_operator"), None)
    if op is not None:
        _, ri, rl = op
        md.append("## One operator beside the paper's Table 6 (Stratix III)\n")
        md.append("| | paper (Stratix III) | here (Cyclone V, Yosys) |")
        md.append("|---|---|---|")
        md.append("| combinational ALUTs | %d | %s |" % (PAPER["comb_aluts"], fmt(ri["luts"])))
        md.append("| memory ALUTs | %d | %s (MLAB bits / 32) |" % (PAPER["mem_aluts"], fmt(ri["mlab_cells"])))
        md.append("| registers | %d | %s |" % (PAPER["registers"], fmt(ri["ffs"])))
        md.append("| block memory bits | %d | %s (M10K blocks: %s) |" % (
            PAPER["mem_bits"], fmt(ri["m10k"] * 10240), fmt(ri["m10k"])))
        md.append("| DSP 18-bit elements | %d | %s (%s DSP blocks) |" % (
            PAPER["dsp18"], fmt(ri["dsp18"]), fmt(ri["dsp"])))
        md.append("")
        md.append("Replica limits, bounded by DSP elements (device elements / elements per operator):\n")
        md.append("| device | DSP 18-bit elements | paper | from the paper's 51 | from ours (%s) |" % fmt(ri["dsp18"]))
        md.append("|---|---|---|---|---|")
        for dev, elems, paper in DEVICES:
            ours = int(elems // ri["dsp18"]) if ri["dsp18"] else 0
            md.append("| %s | %d | %d | %d | %d |" % (dev, elems, paper, elems // PAPER["dsp18"], ours))
        md.append("")
    md.append("## Logic depth per register stage\n")
    md.append("LUT levels between registers (memory ports and DSP blocks also end a path; a path "
              "into a submodule continues inside it; an adder is one level, with the LUTs of up to "
              "4 inputs before it). Budget: %d levels (%.2f ns at 230.47 MHz, less %.1f ns for the "
              "register, over %.2f ns per LUT level: %.2f ns LUT, %.2f ns routing; docs/design.md "
              "§11), judged on the generic 6-LUT netlist with carry chains; Cyclone V for "
              "information.\n" % (BUDGET, PERIOD_NS, REGISTER_OVERHEAD_NS, LEVEL_NS, LUT_NS,
                                   ROUTING_NS))
    md.append("| module | worst, generic 6-LUT | within budget | worst, Cyclone V | deepest stages (6-LUT) |")
    md.append("|---|---|---|---|---|")
    for name in names:
        dl, di = depths[name]
        wl, wi = max(dl.values() or [0]), max(di.values() or [0])
        top = sorted(dl.items(), key=lambda kv: -kv[1])[:3]
        md.append("| %s | %d | %s | %d | %s |" % (name, wl, "yes" if wl <= BUDGET else "**no**", wi,
                                                 ", ".join("`%s` %d" % kv for kv in top)))
    md.append("")
    for name in names:
        dl, _ = depths[name]
        hist = defaultdict(int)
        for v in dl.values():
            hist[v] += 1
        md.append("- %s, registers and ports by LUT levels before them (6-LUT): %s" % (
            name, ", ".join("%d: %d" % (k, hist[k]) for k in sorted(hist))))
    md.append("")
    text = "\n".join(md) + "\n"
    with open(os.path.join(out_dir, "resources.md"), "w") as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
