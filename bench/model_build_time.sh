#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The build time of one processor model per replica count given (default 1 8 16), and of the
# operator's hierarchy block that every model shares (docs/design.md §4, "The operator verilated
# once"): verilate it and compile its C++ on one core with the project's flags and per-file
# optimisation (build/hdl/processor_model_build.sh, written by hdl/CMakeLists.txt), as a fresh
# build does; prints seconds and the generated C++'s size. A fresh build makes the block once
# and then each model.
# Usage: bench/model_build_time.sh [BUILD_DIR] [R ...]
set -euo pipefail
build=${1:-build}; shift || true
counts=${*:-1 8 16}
settings="$build/hdl/processor_model_build.sh"
[ -f "$settings" ] || { echo "model_build_time: $settings missing (run make build first)" >&2; exit 2; }
# shellcheck source=/dev/null
. "$settings"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
echo "model_build_time: one core, $CXX $CXXFLAGS (__Slow files $OPT_SLOW, the dump's $OPT_TRACE)"
printf "  %-22s %10s %10s %12s\n" model verilate_s compile_s generated_MB

# compile DIR: every C++ file Verilator wrote there, with the optimisation the build gives it.
compile() {
  for f in "$1"/*.cpp; do
    case $f in
      *__Slow.cpp) opt=$OPT_SLOW ;;
      *__Trace__[0-9]*.cpp) opt=$OPT_TRACE ;;
      *) opt= ;;
    esac
    # shellcheck disable=SC2086
    "$CXX" $CXXFLAGS $opt -I"$1" -I/usr/share/verilator/include -I/usr/share/verilator/include/vltstd \
      -DVM_TRACE=1 -DVM_TRACE_FST=1 -DVM_COVERAGE=0 -DVM_SC=0 -c "$f" -o "$f.o"
  done
}

# report PREFIX START MID END DIR
report() {
  size=$(cat "$5"/"$1"*.cpp | wc -c)
  awk -v p="$1" -v s="$2" -v m="$3" -v e="$4" -v b="$size" \
    'BEGIN { printf "  %-22s %10.1f %10.1f %12.1f\n", p, m - s, e - m, b / 1e6 }'
}

wrapper=""
if [ -n "$BLOCK_MODULE" ]; then
  dir="$scratch/block"
  prefix="V$BLOCK_MODULE"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  verilator --cc $BLOCK_ARGS $BLOCK_SOURCES --top-module "$BLOCK_MODULE" --prefix "$prefix" \
    -Mdir "$dir" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 1; }
  mid=$(date +%s.%N)
  compile "$dir"
  report "$prefix" "$start" "$mid" "$(date +%s.%N)" "$dir"
  wrapper="$dir/$BLOCK_MODULE.sv"
fi
for r in $counts; do
  dir="$scratch/r$r"
  prefix="Vemo_processor_r$r"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  verilator --cc $VERILATOR_ARGS -GReplicas="$r" $wrapper $RTL_SOURCES --top-module emo_processor_probe \
    --prefix "$prefix" -Mdir "$dir" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 1; }
  mid=$(date +%s.%N)
  compile "$dir"
  report "$prefix" "$start" "$mid" "$(date +%s.%N)" "$dir"
done
