// SPDX-License-Identifier: Apache-2.0
// Cover points for one unit's rounding step (round to nearest, ties to even): rounding bugs sit
// in the carry of a round-up, in the tie's even choice, and at both ends of the exponent range.
// Holds only cover properties; instantiated by the units when verilated for coverage
// (+define+EMO_COVER_UNITS). ExactResults is off for a unit whose rounded results are never exact,
// and so never halfway: exp of a binary32 other than 0 is transcendental (exp(0) = 1 is settled
// before the rounding step). TinyInexact is off for a unit whose results below the normal range
// are always exact: a sum of binary32 values that is subnormal is exact.
module fp_round_cover
  import fp_pkg::*;
#(
  parameter bit ExactResults = 1'b1,
  parameter bit TinyInexact  = 1'b1
) (
  input logic        clk_i,
  input logic        en_i,
  input round_kind_t kind_i
);

  logic rounds;
  assign rounds = en_i && kind_i.valid;

  RoundUp: cover property (@(posedge clk_i) rounds && kind_i.inexact && !kind_i.tie && kind_i.up);
  RoundDown: cover property (@(posedge clk_i) rounds && kind_i.inexact && !kind_i.tie && !kind_i.up);
  Overflow: cover property (@(posedge clk_i) rounds && kind_i.overflow);
  if (TinyInexact) begin : gen_underflow
    Underflow: cover property (@(posedge clk_i) rounds && kind_i.tiny && kind_i.inexact);
  end
  if (ExactResults) begin : gen_exact
    Exact: cover property (@(posedge clk_i) rounds && !kind_i.inexact);
    ExactSubnormal: cover property (@(posedge clk_i) rounds && kind_i.tiny && !kind_i.inexact);
    TieToEvenUp: cover property (@(posedge clk_i) rounds && kind_i.tie && kind_i.up);
    TieToEvenDown: cover property (@(posedge clk_i) rounds && kind_i.tie && !kind_i.up);
  end

endmodule
