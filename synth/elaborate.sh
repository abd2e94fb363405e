#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Elaborates the whole RTL in Yosys as synthesis reads it (docs/design.md §11): every file of
# hdl/files.f with SYNTHESIS defined, hierarchy -check from emo_processor (every module under
# it) and proc, and fails on any error, on a latch, or on a parameter table that is not memory
# (one memory per two read ports, emo_param_table at ReadPorts 8). The CTest rtl_yosys_elaborate.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
node=${NODE:-node}
sources=$(grep -v '^[[:space:]]*//' hdl/files.f | grep -v '^[[:space:]]*$' | tr '\n' ' ')
read_rtl="read_verilog -sv -DSYNTHESIS $sources"

"$node" synth/yosys.mjs --in hdl -- -q -p "$read_rtl; hierarchy -check -top emo_processor; proc;
  check -assert; select -assert-none t:\$dlatch t:\$adlatch t:\$sr t:\$dlatchsr"
echo "yosys: hdl/files.f elaborates from emo_processor, no latches"

"$node" synth/yosys.mjs --in hdl -- -q -p "$read_rtl;
  hierarchy -check -top emo_param_table -chparam ReadPorts 8; proc; flatten; opt; memory -nomap; opt;
  select -assert-count 4 t:\$mem_v2; select -assert-max 2 t:\$dff t:\$dffe t:\$sdff t:\$sdffe %u %u %u"
echo "yosys: emo_param_table at 8 read ports is 4 memories"
