#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Synthesizes RTL modules with Yosys (synth/yosys.mjs) for the two targets of docs/design.md §11,
# "Synthesis", and writes each mapped netlist as JSON for synth/report.py:
#   intel  Cyclone V ALMs, M10K/MLAB and DSP blocks: synth_intel_alm, the nearest Intel target
#          Yosys maps to (Stratix III and IV, the paper's devices, have none)
#   lut6   generic 6-input LUTs with carry chains: adders and comparisons stay adder cells
#          ($alu, a carry chain on any FPGA), memories stay memories and multipliers stay
#          multiplier cells (DSP blocks), the rest is mapped by ABC for the fewest LUT levels;
#          the depth budget is judged on this netlist
#
#   synth/synth.sh OUT_DIR MODULE[:Replicas=N][:hier] ...
#
# EMO_SYNTH_TARGETS chooses the targets (default "intel lut6").
# Writes OUT_DIR/<name>.<target>.json and OUT_DIR/<name>.<target>.log, name being the module with
# _rN appended for a Replicas parameter and _hier for :hier. :hier keeps the hierarchy (each
# distinct module mapped once, so the processor's replicas cost one operator's run;
# synth/report.py sums the instances and follows paths through the ports).
# Run from anywhere; paths are the repository's.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
[ $# -ge 2 ] || { echo "usage: synth/synth.sh OUT_DIR MODULE[:Replicas=N] ..." >&2; exit 2; }
out=$1
shift
mkdir -p "$out"
node=${NODE:-node}

# hdl/files.f: one path a line; blank lines and // comments are not paths.
sources=$(grep -v '^[[:space:]]*//' hdl/files.f | grep -v '^[[:space:]]*$' | tr '\n' ' ')
read_rtl="read_verilog -sv -DSYNTHESIS $sources"

for spec in "$@"; do
  top=${spec%%:*}
  chparam=""
  name=$top
  flatten=flatten
  noflatten=""
  case $spec in
    *:hier*) flatten=""; noflatten=-noflatten; spec=${spec%:hier}; suffix=_hier ;;
    *) suffix="" ;;
  esac
  case $spec in
    *:Replicas=*)
      replicas=${spec##*:Replicas=}
      chparam="-chparam Replicas $replicas"
      name=${top}_r$replicas
      ;;
  esac
  name=$name$suffix
  hier="hierarchy -check -top $top $chparam"

  intel="$read_rtl; $hier; synth_intel_alm -family cyclonev -top $top -noiopad -noclkbuf $noflatten;"
  intel="$intel check -assert; write_json $out/$name.intel.json"

  lut6="$read_rtl; $hier; proc; $flatten; opt_expr; opt_clean; check -assert; opt -nodffe -nosdff; fsm; opt;"
  lut6="$lut6 wreduce; peepopt; opt_clean; share; opt; alumacc t:\$mul %n; opt; memory -nomap; opt_clean;"
  # Everything but multipliers, memories and adders to gates; twice: the first pass maps
  # multi-operand adders to full adders and $alu, the second the full adders.
  to_gates="techmap t:\$mul t:\$mem_v2 %u t:\$alu %u %n"
  lut6="$lut6 $to_gates; $to_gates;"
  lut6="$lut6 opt -fast; abc -lut 6; opt_clean;"
  lut6="$lut6 check -assert; stat; write_json $out/$name.lut6.json"

  for target in ${EMO_SYNTH_TARGETS:-intel lut6}; do
    eval "script=\$$target"
    echo "synth: $name ($target)"
    if ! "$node" synth/yosys.mjs --in hdl --out "$out" -- -q -l "$out/$name.$target.log" \
         -p "$script" > /dev/null; then
      echo "synth: $name ($target) FAILED; see $out/$name.$target.log" >&2
      exit 1
    fi
  done
done
