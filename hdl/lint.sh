#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Lints every top that the build verilates with Verilator's -Wall and the waivers in
# hdl/lint_waivers.vlt, three times: without --assert, with --assert and the few waivers that only
# the assertions need (hdl/lint_waivers_assert.vlt), as the build compiles them by default, and
# as synthesis reads the RTL (-DSYNTHESIS: no assertions, no cover bind file; docs/design.md §11).
# Fails if any run gives a warning or an error.
#
#   hdl/lint.sh [REPLICA_COUNT...]
#
# The processor is linted inside verilated/sv/emo_processor_probe, once per replica count given
# (default: 1 8 16, the smallest, the largest device and the largest built). CTest runs it as
# the test rtl_lint with the build's EMO_PROCESSOR_REPLICAS. VERILATOR names the binary.
set -u

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root" || exit 2
verilator=${VERILATOR:-verilator}
[ $# -gt 0 ] || set -- 1 8 16

units="fp_addsub fp_mul fp_div fp_exp emo_tanh emo_tanh_param emo_contribution emo_operator emo_fifo
       emo_processor"
failed=0
clean=0

lint_once() {
  name=$1
  shift
  if out=$("$verilator" --lint-only -Wall -Ihdl hdl/lint_waivers.vlt "$@" 2>&1) && [ -z "$out" ]; then
    clean=$((clean + 1))
  else
    printf '%s\n' "$out"
    echo "rtl lint: $name FAILED"
    failed=$((failed + 1))
  fi
}

# The waiver files come before the sources: Verilator applies a file's waivers only to files
# read after it.
# Simulation reads the cover points bound into emo_processor (hdl/emo_processor_cover.sv) beside
# hdl/files.f; synthesis reads hdl/files.f alone.
lint() {
  top_name=$1
  shift
  lint_once "$top_name" -f hdl/files.f hdl/emo_processor_cover.sv "$@"
  lint_once "$top_name (--assert)" --assert hdl/lint_waivers_assert.vlt -f hdl/files.f \
    hdl/emo_processor_cover.sv "$@"
  lint_once "$top_name (-DSYNTHESIS)" -DSYNTHESIS -f hdl/files.f "$@"
}

for top in $units; do
  lint "$top" --top-module "$top"
done
for replicas in "$@"; do
  lint "emo_processor_probe Replicas=$replicas" verilated/sv/emo_processor_probe.sv \
    --top-module emo_processor_probe "-GReplicas=$replicas"
done

echo "rtl lint: $clean clean, $failed failed"
[ "$failed" -eq 0 ]
