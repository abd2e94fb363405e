// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// Cover points for the class of one binary32 value at a unit's port: a unit's special cases are
// decided by its operands' classes, so each class must reach each port at least once. Holds only
// cover properties; instantiated by the units when verilated for coverage (+define+EMO_COVER_UNITS).
// Negative is off for a port that never carries a negative value (exp's result).
module fp_class_cover #(
  parameter bit Negative = 1'b1
) (
  input logic        clk_i,
  input logic        valid_i,
  input logic [31:0] bits_i
);

  fp_pkg::fp32_t x;
  logic  exp_zero, exp_ones, man_zero;

  assign x        = fp_pkg::fp32_t'(bits_i);
  assign exp_zero = x.exponent == '0;
  assign exp_ones = x.exponent == fp_pkg::ExpAllOnes;
  assign man_zero = x.mantissa == '0;

  `EMO_COVER(Zero, valid_i && exp_zero && man_zero)
  `EMO_COVER(Subnormal, valid_i && exp_zero && !man_zero)
  `EMO_COVER(Normal, valid_i && !exp_zero && !exp_ones)
  `EMO_COVER(Inf, valid_i && exp_ones && man_zero)
  `EMO_COVER(Nan, valid_i && exp_ones && !man_zero)
  // Signs are where a unit's zero and infinity results go wrong.
  if (Negative) begin : gen_negative
    `EMO_COVER(NegativeZero, valid_i && x.sign && exp_zero && man_zero)
    `EMO_COVER(NegativeInf, valid_i && x.sign && exp_ones && man_zero)
  end else begin : gen_positive
    logic unused_sign;
    assign unused_sign = x.sign;
  end

endmodule
