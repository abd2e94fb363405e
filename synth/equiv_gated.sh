#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Proves with Yosys that a unit's gated stages (the default) and its ungated ones
# (+define+EMO_UNGATED_STAGES, hdl/fp_pkg.sv) give the same results on the same cycles
# (docs/design.md §11, "Gated and ungated stages"): both elaborations side by side in a miter
# that asserts, out of reset, equal valid_o and, where valid_o is set, equal res_o; proved by
# temporal induction from any state (sat -tempinduct), not from reset alone. What a stage holds
# while invalid is never read, so nothing else is compared. The simulation suite compares the
# two processor models on the same streams.
#
#   synth/equiv_gated.sh [UNIT] [MAX_STEPS]     (default fp_mul, 16 steps)
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
node=${NODE:-node}
unit=${1:-fp_mul}
steps=${2:-16}
sources=$(grep -v '^[[:space:]]*//' hdl/files.f | grep -v '^[[:space:]]*$' | tr '\n' ' ')

case $unit in
  fp_addsub) operands="sub_i a_i b_i" ;;
  fp_exp) operands="a_i" ;;
  *) operands="a_i b_i" ;;
esac
ports=""
conns=""
for p in $operands; do
  width="[31:0]"
  [ "$p" = sub_i ] && width=""
  ports="$ports, input logic $width $p"
  conns="$conns, .$p"
done

# The control state of both copies (the stages' valid bits) is proved equal alongside (it is in
# every reachable state: both leave reset alike and advance on the same enables); without it the
# induction starts from states where the two copies' valid bits differ, which no run reaches.
case $unit in
  fp_mul | fp_addsub) control="valid_q u_round.valid_q u_balance.gen_regs.gen_valid.valid_q" ;;
  *) control="valid_q u_round.valid_q" ;;
esac
strengthen=""
for r in $control; do
  strengthen="$strengthen -prove u_gated.$r u_ungated.$r"
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/miter"
cat > "$tmp/miter/miter.sv" <<MITER
module miter (input logic clk_i, input logic rst_ni, input logic en_i, input logic valid_i$ports);
  logic valid_gated, valid_ungated;
  logic [31:0] res_gated, res_ungated;
  ${unit}_gated u_gated (.clk_i, .rst_ni, .en_i, .valid_i$conns, .valid_o(valid_gated), .res_o(res_gated));
  ${unit}_ungated u_ungated (.clk_i, .rst_ni, .en_i, .valid_i$conns, .valid_o(valid_ungated), .res_o(res_ungated));
  always_comb begin
    if (rst_ni) assert (valid_gated == valid_ungated && (!valid_gated || res_gated == res_ungated));
  end
endmodule
MITER

elaborate() {
  echo "read_verilog -sv -DSYNTHESIS $1 $sources; hierarchy -check -top $unit; proc; flatten;"
  echo "rename $unit ${unit}_$2; design -stash $2;"
}
script="$(elaborate -DEMO_UNGATED_STAGES ungated) $(elaborate '' gated)
  design -copy-from ungated -as ${unit}_ungated ${unit}_ungated;
  design -copy-from gated -as ${unit}_gated ${unit}_gated;
  read_verilog -sv -formal $tmp/miter/miter.sv; hierarchy -check -top miter; proc; flatten; opt;
  memory_map; opt; async2sync; dffunmap;
  sat -tempinduct -prove-asserts $strengthen -set-init-zero -maxsteps $steps -verify"
"$node" synth/yosys.mjs --in hdl --in "$tmp/miter" -- ${EMO_EQUIV_QUIET--q} -p "$script"
echo "yosys: $unit gated and ungated proved equivalent (temporal induction)"
