// Cover points for one unit's rounding step (round to nearest, ties to even): rounding bugs sit
// in the carry of a round-up, in the tie's even choice, and at both ends of the exponent range.
// Holds only cover properties; instantiated by the units when verilated for coverage
// (+define+EMO_COVER_UNITS). CoverTies is off for a unit whose results are never halfway (exp of
// a binary32 other than 0 is transcendental).
module fp_round_cover
  import fp_pkg::*;
#(
  parameter bit CoverTies = 1'b1
) (
  input logic        clk_i,
  input logic        en_i,
  input round_kind_t kind_i
);

  logic rounds;
  assign rounds = en_i && kind_i.valid;

  Exact: cover property (@(posedge clk_i) rounds && !kind_i.inexact);
  RoundUp: cover property (@(posedge clk_i) rounds && kind_i.inexact && !kind_i.tie && kind_i.up);
  RoundDown: cover property (@(posedge clk_i) rounds && kind_i.inexact && !kind_i.tie && !kind_i.up);
  if (CoverTies) begin : gen_ties
    TieToEvenUp: cover property (@(posedge clk_i) rounds && kind_i.tie && kind_i.up);
    TieToEvenDown: cover property (@(posedge clk_i) rounds && kind_i.tie && !kind_i.up);
  end
  Overflow: cover property (@(posedge clk_i) rounds && kind_i.overflow);
  Underflow: cover property (@(posedge clk_i) rounds && kind_i.tiny && kind_i.inexact);
  ExactSubnormal: cover property (@(posedge clk_i) rounds && kind_i.tiny && !kind_i.inexact);

endmodule
