#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The build time of one processor model per replica count given (default 1 8 16): verilate it and
# compile its C++ on one core with the project's flags (build/hdl/processor_model_build.sh, written
# by hdl/CMakeLists.txt), as a fresh build does; prints seconds and the generated C++'s size.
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
echo "model_build_time: one core, $CXX $CXXFLAGS"
printf "  %-22s %10s %10s %12s\n" model verilate_s compile_s generated_MB
for r in $counts; do
  dir="$scratch/r$r"
  prefix="Vemo_processor_r$r"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  verilator --cc $VERILATOR_ARGS -GReplicas="$r" $RTL_SOURCES --top-module emo_processor_probe \
    --prefix "$prefix" -Mdir "$dir" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; exit 1; }
  mid=$(date +%s.%N)
  for f in "$dir"/"$prefix"*.cpp; do
    # shellcheck disable=SC2086
    "$CXX" $CXXFLAGS -I"$dir" -I/usr/share/verilator/include -I/usr/share/verilator/include/vltstd \
      -DVM_TRACE=1 -DVM_TRACE_FST=1 -DVM_COVERAGE=0 -DVM_SC=0 -c "$f" -o "$f.o"
  done
  end=$(date +%s.%N)
  size=$(cat "$dir"/"$prefix"*.cpp | wc -c)
  awk -v p="$prefix" -v s="$start" -v m="$mid" -v e="$end" -v b="$size" \
    'BEGIN { printf "  %-22s %10.1f %10.1f %12.1f\n", p, m - s, e - m, b / 1e6 }'
done
