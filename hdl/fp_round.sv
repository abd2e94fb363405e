// SPDX-License-Identifier: Apache-2.0
// The rounding step of the binary32 units, over RoundLatency register stages so that no stage
// holds more logic than the depth budget (docs/design.md §11, "The depth budget"): round to
// nearest, ties to even; a result below the normal range denormalized first; past the largest
// finite +-inf (golden/fp_bits.hpp's round_pack is the same step in C++).
//
//   stage 1  the denormalizing shift: how far (0 unless the exponent is below 1), and exp 1
//   stage 2  the shift's multiple of 8, the bits the whole shift drops; the exponent's two
//            rounding outcomes
//   stage 3  the rest of the shift, and the rounding increment
//   stage 4  the carry's renormalization, overflow to infinity, the pack, the unit's special result
//
// A unit hands in its result magnitude (round_in_i) or, for a result the operand classes fix
// (NaN, infinity, zero), special_i with the bits; each stage computes and loads only while the
// operation in it is valid, as the units' own stages do (fp_pkg::stage_active).
module fp_round (
  input  logic              clk_i,
  input  logic              rst_ni,
  input  logic              en_i,
  input  logic              valid_i,
  input  logic              special_i,
  input  logic [31:0]       special_res_i,
  input  fp_pkg::round_in_t round_in_i,
  output logic              valid_o,
  output logic [31:0]       res_o
);

  localparam int unsigned SigWidth   = fp_pkg::RoundSigWidth;
  localparam int unsigned ShiftWidth = $clog2(SigWidth + 1);

  // What every stage but the last carries beside its own fields.
  typedef struct packed {
    logic        special;
    logic [31:0] special_res;
    logic        sign;
  } carry_t;

  typedef struct packed {
    carry_t                  c;
    fp_pkg::wide_exp_t       exp;    // 1 where the value is denormalized
    fp_pkg::round_sig_t      sig;
    logic                    sticky;
    logic [ShiftWidth-1:0]   shift;  // right shift that denormalizes, at most SigWidth
  } shift_amount_t;

  // The exponent field of the result, with and without a carry out of the rounding increment.
  typedef struct packed {
    logic [fp_pkg::ExpWidth-1:0] exp;
    logic [fp_pkg::ExpWidth-1:0] exp_carry;
    logic                        overflow;        // past the finite range without the carry ...
    logic                        overflow_carry;  // ... and with it
  } exp_outcomes_t;

  typedef struct packed {
    carry_t             c;
    exp_outcomes_t      e;
    fp_pkg::round_sig_t sig;          // shifted by the multiple of 8
    logic               sticky;       // with every bit the whole shift drops
    logic [2:0]         shift_rest;   // the shift still to make
  } coarse_t;

  typedef struct packed {
    carry_t                      c;
    exp_outcomes_t               e;
    logic [fp_pkg::ManWidth+1:0] rounded;     // {carry, integer bit, fraction}
  } rounded_t;

  function automatic shift_amount_t shift_amount(input logic special, input logic [31:0] special_res,
                                                 input fp_pkg::round_in_t r);
    shift_amount_t                  s;
    logic                           below_one;
    logic [fp_pkg::WideExpWidth-1:0] below_clamp;  // exp + SigWidth - 1: negative below the clamp
    s.c.special     = special;
    s.c.special_res = special_res;
    s.c.sign        = r.sign;
    s.sig           = r.mag.sig;
    s.sticky        = r.mag.sticky;
    s.exp           = r.mag.exp;
    s.shift         = '0;
    // Below 1 and below 1 - SigWidth told by sign bits, not by signed comparisons: Yosys 0.55
    // compares this signed member with a negative constant unsigned (docs/design.md §11, "The
    // subset both tools read"). The exponent is above about -300 (fp_pkg), so this sum cannot wrap.
    below_one   = r.mag.exp[fp_pkg::WideExpWidth-1] || r.mag.exp == '0;
    below_clamp = fp_pkg::WideExpWidth'(r.mag.exp + fp_pkg::wide_exp_t'(SigWidth - 1));
    if (below_one) begin
      s.exp   = 1;
      s.shift = below_clamp[fp_pkg::WideExpWidth-1]
                ? ShiftWidth'(SigWidth) : ShiftWidth'(fp_pkg::wide_exp_t'(1) - r.mag.exp);
    end
    shift_amount = s;
  endfunction

  // The bits of `sig` below `shift` (a shift right drops them): a mask of ones below the shift
  // (each of its bits a function of the shift alone, the same gates as comparing the bit's index
  // with it), then one OR of them all (a reduction, which synthesis builds as a tree, not a
  // chain). A mask, not a loop over the bits: Verilator makes one operation of it, not one a bit.
  function automatic logic dropped_bits(input fp_pkg::round_sig_t sig, input logic [ShiftWidth-1:0] shift);
    dropped_bits = |(sig & ~({SigWidth{1'b1}} << shift));
  endfunction

  function automatic coarse_t shift_coarse(input shift_amount_t s);
    coarse_t                 d;
    logic [ShiftWidth-1:0]   coarse;
    coarse             = {s.shift[ShiftWidth-1:3], 3'b000};
    d.c                = s.c;
    d.sig              = s.sig >> coarse;
    d.sticky           = s.sticky | dropped_bits(s.sig, s.shift);
    d.shift_rest       = s.shift[2:0];
    d.e.exp            = s.exp[fp_pkg::ExpWidth-1:0];
    d.e.exp_carry      = s.exp[fp_pkg::ExpWidth-1:0] + 1'b1;
    d.e.overflow       = s.exp >= fp_pkg::wide_exp_t'(fp_pkg::ExpAllOnes);
    d.e.overflow_carry = s.exp >= fp_pkg::wide_exp_t'(fp_pkg::ExpAllOnes) - 1;
    shift_coarse       = d;
  endfunction

  function automatic rounded_t round_up(input coarse_t d);
    rounded_t           r;
    fp_pkg::round_sig_t sig;
    logic               up;
    sig       = d.sig >> d.shift_rest;
    up        = sig[0] & (d.sticky | sig[1]);
    r.c       = d.c;
    r.e       = d.e;
    r.rounded = {1'b0, sig[SigWidth-1:1]} + (fp_pkg::ManWidth+2)'(up);
    round_up  = r;
  endfunction

  function automatic logic [31:0] pack(input rounded_t r);
    logic                        carry, integer_bit, overflow;
    logic [fp_pkg::ExpWidth-1:0] exp;
    logic [fp_pkg::ManWidth-1:0] fraction;
    // A carry out of the increment leaves 10.000...: shifted right, the fraction is zero.
    carry       = r.rounded[fp_pkg::ManWidth+1];
    integer_bit = carry | r.rounded[fp_pkg::ManWidth];
    fraction    = carry ? '0 : r.rounded[fp_pkg::ManWidth-1:0];
    exp         = carry ? r.e.exp_carry : r.e.exp;
    overflow    = carry ? r.e.overflow_carry : r.e.overflow;
    if (r.c.special) begin
      pack = r.c.special_res;
    end else if (overflow) begin
      pack = {r.c.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else begin
      pack = {r.c.sign, integer_bit ? exp : {fp_pkg::ExpWidth{1'b0}}, fraction};
    end
  endfunction

  shift_amount_t shift_q;
  coarse_t       coarse_q;
  rounded_t      rounded_q;
  logic [31:0]   res_q;
  // One valid bit a stage: fp_pkg::RoundLatency names the four stages above.
  logic [fp_pkg::RoundLatency-1:0] valid_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (en_i) begin
      valid_q <= {valid_q[fp_pkg::RoundLatency-2:0], valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(valid_i)) begin
      shift_q <= shift_amount(special_i, special_res_i, round_in_i);
    end
    if (en_i && fp_pkg::stage_active(valid_q[0])) coarse_q <= shift_coarse(shift_q);
    if (en_i && fp_pkg::stage_active(valid_q[1])) rounded_q <= round_up(coarse_q);
    if (en_i && fp_pkg::stage_active(valid_q[2])) res_q <= pack(rounded_q);
  end

  assign valid_o = valid_q[fp_pkg::RoundLatency-1];
  assign res_o   = res_q;

endmodule
