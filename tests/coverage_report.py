#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""make coverage's helpers (tests/coverage.sh).

  coverage_report.py merge DAT_DIR MERGED.dat   sum the models' coverage files
  coverage_report.py summary ROOT OUT_DIR       print the summary, write OUT_DIR/uncovered.txt
"""
import collections
import os
import sys


def points(path):
    # verilator_coverage's format: C '<\001key\002value...>' count
    for line in open(path, encoding="utf-8", errors="replace"):
        if not line.startswith("C '"):
            continue
        body, count = line[3:].rstrip("\n").rsplit("' ", 1)
        fields = dict(kv.split("\002", 1) for kv in body.split("\001") if "\002" in kv)
        yield body, fields, int(count)


def merge(dat_dir, merged_path):
    # A summed point still names the hierarchies it was summed over, which differ from model to
    # model (and with the name its owner gave the model), and verilator_coverage would keep them
    # apart: merged on everything else, a line of fp_addsub is one point whichever model ran it.
    counts = collections.Counter()
    for name in os.listdir(dat_dir):
        if name.endswith(".dat") and not name.endswith(".user.dat"):
            for body, _, n in points(os.path.join(dat_dir, name)):
                counts["\001".join(kv for kv in body.split("\001") if not kv.startswith("h\002"))] += n
    with open(merged_path, "w", encoding="utf-8") as merged:
        merged.write("# SystemC::Coverage-3\n")
        merged.writelines(f"C '{key}' {n}\n" for key, n in sorted(counts.items()))


def summary(root, out):
    def rel(path):
        return path[len(root) + 1:] if path.startswith(root + "/") else path

    def pct(hit, total):
        return f"{100.0 * hit / total:5.1f} % ({hit} of {total})" if total else "  n/a"

    # The RTL proper: hdl/ (the simulation wrapper verilated/sv/ is the testbench's).
    kinds = collections.defaultdict(lambda: [0, 0])
    files = collections.defaultdict(lambda: [0, 0])
    missed = []
    for _, f, n in points(f"{out}/rtl.dat"):
        if "/hdl/" not in f.get("f", ""):
            continue
        kind = f.get("page", "").split("/")[0]
        kinds[kind][0] += n > 0
        kinds[kind][1] += 1
        if kind in ("v_line", "v_branch"):
            files[rel(f["f"])][0] += n > 0
            files[rel(f["f"])][1] += 1
            if n == 0:
                missed.append(f"{rel(f['f'])}:{f.get('l')} {kind[2:]} {f.get('o', '')}")

    # A hierarchy starts with the name its owner gave the model (which differs between owners of the
    # same top): from the top module down, the same instance is the same cover point.
    cover_counts = collections.Counter()
    for _, f, n in points(f"{out}/cover_points.dat"):
        if "/hdl/" in f.get("f", ""):
            h = f.get("h", "?").split(".", 1)[-1].replace("__BRA__", "[").replace("__KET__", "]")
            # Verilator gives a non-inlined module's instances one set of counters (the first
            # instance's): emo_operator's own points count in the operator alone, and the processor
            # covers each replica's lanes itself (hdl/emo_processor.sv, hdl/emo_processor_cover.sv).
            if ".u_operator." in h:
                continue
            cover_counts[h] += n
    covers = sorted(cover_counts.items())
    unhit = [h for h, n in covers if n == 0]

    cpp = collections.defaultdict(lambda: [0, 0])
    sf = None
    for line in open(f"{out}/cpp.info"):
        if line.startswith("SF:"):
            sf = rel(line[3:].strip()).split("/")[0]
        elif line.startswith("LH:"):
            cpp[sf][0] += int(line[3:])
        elif line.startswith("LF:"):
            cpp[sf][1] += int(line[3:])

    with open(f"{out}/uncovered.txt", "w") as u:
        u.write("cover points never hit (per instance):\n")
        u.writelines(f"  {h}\n" for h in unhit)
        u.write("RTL lines and branches never run:\n")
        u.writelines(f"  {m}\n" for m in missed)

    lines = [kinds["v_line"][0] + kinds["v_branch"][0], kinds["v_line"][1] + kinds["v_branch"][1]]
    print("coverage summary")
    print(f"  RTL line (lines and branches): {pct(*lines)}")
    print(f"  RTL toggle:                    {pct(*kinds['v_toggle'])}")
    print(f"  cover points hit:              {len(covers) - len(unhit)} of {len(covers)}")
    for folder in sorted(cpp):
        print(f"  C++ line, {folder + '/:':<20}{pct(*cpp[folder])}")
    print(f"  C++ line, firmware/ + cosim/:  {pct(sum(v[0] for v in cpp.values()), sum(v[1] for v in cpp.values()))}")
    print("  RTL line by file:")
    for name, (h, t) in sorted(files.items()):
        print(f"    {name:<26}{pct(h, t)}")
    if unhit:
        print(f"  cover points never hit ({len(unhit)}; all in {out}/uncovered.txt):")
        for h in unhit[:12]:
            print(f"    {h}")

if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "merge":
        merge(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4 and sys.argv[1] == "summary":
        summary(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
