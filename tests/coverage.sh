#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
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
# The RTL tests as `ctest -L rtl` runs them, less the lint and Yosys's tests (no model runs
# there; and make deps installs Yosys into the main build, not this one).
echo "coverage: running the RTL tests, then the firmware, link-stream and platform tests"
(cd "$build" && ctest -L rtl -E '^rtl_(lint|yosys_.*)$' -j "$jobs" --output-on-failure >"$out/ctest_rtl.log" 2>&1) \
  || failed="$failed ctest-L-rtl"
tail -3 "$out/ctest_rtl.log"
# The firmware and the platform through their tests, as `ctest` runs them less the slow
# full-size and quarter-size cycles (CosimFullSize, CosimQuarterSize: label system-slow).
for t in $cpp_tests; do
  "$build/tests/$t" "--gtest_filter=-CosimFullSize.*:CosimQuarterSize.*" >"$out/$t.log" 2>&1 || failed="$failed $t"
  tail -1 "$out/$t.log"
done
tested=$(date +%s)

# RTL: the points summed over instances (line, branch, toggle, and the cover properties as one
# source line each) for the report; the cover properties per instance for the summary's count.
python3 "$root/tests/coverage_report.py" merge "$out/dat" "$out/rtl.dat"
# In batches: one command line does not hold every test process's files.
find "$out/dat" -name '*.user.dat' -print0 |
  xargs -0 -n 400 sh -c 'verilator_coverage --write "$0.part.$$" "$@"' "$out/cover_points.dat"
verilator_coverage --write "$out/cover_points.dat" "$out/cover_points.dat".part.*
rm -f "$out/cover_points.dat".part.*
verilator_coverage --write-info "$out/rtl.info" "$out/rtl.dat"
# Each test process's files (some 200 MB) are all in the two merged ones.
rm -rf "$out/dat"

# C++: gcov's counts of the instrumented folders only.
lcov --quiet --capture --directory "$build" --output-file "$out/cpp_all.info" >/dev/null 2>&1
lcov --quiet --extract "$out/cpp_all.info" "$root/firmware/*" "$root/cosim/*" \
  --output-file "$out/cpp.info" >/dev/null 2>&1

genhtml --quiet --prefix "$root" --title "emocosim coverage" --legend \
  --output-directory "$out/html" "$out/rtl.info" "$out/cpp.info" >"$out/genhtml.log" 2>&1 \
  || { cat "$out/genhtml.log"; exit 1; }
finished=$(date +%s)

python3 "$root/tests/coverage_report.py" summary "$root" "$out" | tee "$out/summary.txt"
echo "  report: $out/html/index.html"
echo "  time: build $((built - started)) s, tests $((tested - built)) s, report $((finished - tested)) s, total $(( $(date +%s) - started )) s"
if [ -n "$failed" ]; then
  echo "coverage: failed:$failed (logs in $out)" >&2
  exit 1
fi
