// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// Cover points for one unit's rounding step (round to nearest, ties to even): rounding bugs sit
// in the carry of a round-up, in the tie's even choice, and at both ends of the exponent range.
// Holds only cover properties; instantiated by the units when verilated for coverage
// (+define+EMO_COVER_UNITS). ExactResults is off for a unit whose rounded results are never exact,
// and so never halfway: exp of a binary32 other than 0 is transcendental (exp(0) = 1 is settled
// before the rounding step). TinyInexact is off for a unit whose results below the normal range
// are always exact: a sum of binary32 values that is subnormal is exact.
module fp_round_cover #(
  parameter bit ExactResults = 1'b1,
  parameter bit TinyInexact  = 1'b1
) (
  input logic        clk_i,
  input logic        en_i,
  input fp_pkg::round_kind_t kind_i
);

  logic rounds;
  assign rounds = en_i && kind_i.valid;

  `EMO_COVER(RoundUp, rounds && kind_i.inexact && !kind_i.tie && kind_i.up)
  `EMO_COVER(RoundDown, rounds && kind_i.inexact && !kind_i.tie && !kind_i.up)
  `EMO_COVER(Overflow, rounds && kind_i.overflow)
  if (TinyInexact) begin : gen_underflow
    `EMO_COVER(Underflow, rounds && kind_i.tiny && kind_i.inexact)
  end
  if (ExactResults) begin : gen_exact
    `EMO_COVER(Exact, rounds && !kind_i.inexact)
    `EMO_COVER(ExactSubnormal, rounds && kind_i.tiny && !kind_i.inexact)
    `EMO_COVER(TieToEvenUp, rounds && kind_i.tie && kind_i.up)
    `EMO_COVER(TieToEvenDown, rounds && kind_i.tie && !kind_i.up)
  end

endmodule
