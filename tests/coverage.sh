#!/bin/sh
# make coverage: RTL coverage of the Verilated models (line, branch, toggle and the cover
# properties in hdl/) and gcov line coverage of firmware/ and cosim/, through the RTL tests and the
# firmware, link-stream and platform tests, in one HTML report, with a one-screen summary.
#
#   tests/coverage.sh [BUILD_DIR [OUT_DIR]]    (default build/coverage-build, build/coverage)
#
# The build is a separate one (EMO_COVERAGE=ON): instrumented models run several times slower, and
# the product's build must stay uninstrumented. It makes the processor models the RTL tests need
# and no more (EMO_PROCESSOR_REPLICAS, default 1;2;8: the smallest, a pair, the largest device;
# the tests run every count up to the largest built). JOBS sets the build's and CTest's -j.
# Writes OUT_DIR/html/index.html, OUT_DIR/summary.txt and OUT_DIR/uncovered.txt.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/coverage-build}
out=${2:-$root/build/coverage}
mkdir -p "$build" "$out"
build=$(cd "$build" && pwd)
out=$(cd "$out" && pwd)
jobs=${JOBS:-$(nproc)}
replicas=${EMO_PROCESSOR_REPLICAS:-1;2;8}
started=$(date +%s)

for tool in verilator_coverage lcov genhtml python3; do
  command -v "$tool" >/dev/null || { echo "coverage: $tool is missing (make deps installs lcov)" >&2; exit 2; }
done

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DEMO_COVERAGE=ON \
  "-DEMO_PROCESSOR_REPLICAS=$replicas" >/dev/null
cpp_tests="test_firmware test_link_stream test_cosim"
echo "coverage: building in $build (log: $build/coverage_build.log)"
cmake --build "$build" -j "$jobs" --target test_fp_units_rtl test_emo_rtl test_rtl_assertions $cpp_tests \
  >"$build/coverage_build.log" 2>&1 || { tail -40 "$build/coverage_build.log"; exit 1; }
built=$(date +%s)

# Counts from an earlier run would be summed into this one.
rm -rf "$out"
mkdir -p "$out/dat" "$out/html"
find "$build" -name '*.gcda' -delete

EMO_COVERAGE_DIR="$out/dat"
export EMO_COVERAGE_DIR
failed=""
# The RTL tests as `ctest -L rtl` runs them, less the lint (no model runs there).
echo "coverage: running the RTL tests, then the firmware, link-stream and platform tests"
(cd "$build" && ctest -L rtl -E '^rtl_lint$' -j "$jobs" --output-on-failure >"$out/ctest_rtl.log" 2>&1) \
  || failed="$failed ctest-L-rtl"
tail -3 "$out/ctest_rtl.log"
# The firmware and the platform through their tests, as `ctest` runs them less the slow
# full-size cycles (CosimFullSize, label system-slow).
for t in $cpp_tests; do
  "$build/tests/$t" --gtest_filter=-CosimFullSize.* >"$out/$t.log" 2>&1 || failed="$failed $t"
  tail -1 "$out/$t.log"
done
tested=$(date +%s)

# RTL: the points summed over instances (line, branch, toggle, and the cover properties as one
# source line each) for the report; the cover properties per instance for the summary's count.
# In batches: one command line does not hold every test process's files.
merge() {
  target=$1
  shift
  find "$out/dat" -name '*.dat' "$@" -print0 |
    xargs -0 -n 400 sh -c 'verilator_coverage --write "$0.part.$$" "$@"' "$target"
  verilator_coverage --write "$target" "$target".part.*
  rm -f "$target".part.*
}
merge "$out/rtl.dat" ! -name '*.user.dat'
merge "$out/cover_points.dat" -name '*.user.dat'
verilator_coverage --write-info "$out/rtl.info" "$out/rtl.dat"

# C++: gcov's counts of the instrumented folders only.
lcov --quiet --capture --directory "$build" --output-file "$out/cpp_all.info" >/dev/null 2>&1
lcov --quiet --extract "$out/cpp_all.info" "$root/firmware/*" "$root/cosim/*" \
  --output-file "$out/cpp.info" >/dev/null 2>&1

genhtml --quiet --prefix "$root" --title "emocosim coverage" --legend \
  --output-directory "$out/html" "$out/rtl.info" "$out/cpp.info" >"$out/genhtml.log" 2>&1 \
  || { cat "$out/genhtml.log"; exit 1; }
finished=$(date +%s)

python3 - "$root" "$out" <<'EOF' | tee "$out/summary.txt"
import collections, re, sys

root, out = sys.argv[1], sys.argv[2]

def points(path):
    # verilator_coverage's format: C '<\001key\002value...>' count
    for line in open(path, encoding="utf-8", errors="replace"):
        if not line.startswith("C '"):
            continue
        body, count = line[3:].rstrip("\n").rsplit("' ", 1)
        fields = dict(kv.split("\002", 1) for kv in body.split("\001") if "\002" in kv)
        yield fields, int(count)

def rel(path):
    return path[len(root) + 1:] if path.startswith(root + "/") else path

def pct(hit, total):
    return f"{100.0 * hit / total:5.1f} % ({hit} of {total})" if total else "  n/a"

# The RTL proper: hdl/ (the simulation wrapper verilated/sv/ is the testbench's).
kinds = collections.defaultdict(lambda: [0, 0])
files = collections.defaultdict(lambda: [0, 0])
missed = []
for f, n in points(f"{out}/rtl.dat"):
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
for f, n in points(f"{out}/cover_points.dat"):
    if "/hdl/" in f.get("f", ""):
        h = f.get("h", "?").split(".", 1)[-1].replace("__BRA__", "[").replace("__KET__", "]")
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
EOF
echo "  report: $out/html/index.html"
echo "  time: build $((built - started)) s, tests $((tested - built)) s, report $((finished - tested)) s, total $(( $(date +%s) - started )) s"
if [ -n "$failed" ]; then
  echo "coverage: failed:$failed (logs in $out)" >&2
  exit 1
fi
