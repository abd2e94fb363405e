// SPDX-License-Identifier: Apache-2.0
// The rounding step of the binary32 units, fp_pkg::fp_round_pack spread over RoundLatency register
// stages so that no stage holds more logic than the depth budget (docs/design.md §11, "The depth
// budget"); the bits are fp_round_pack's (round to nearest, ties to even; a result below the
// normal range denormalized first; past the largest finite +-inf).
//
//   stage 1  the denormalizing shift: how far (0 unless the exponent is below 1), and exp 1
//   stage 2  the shift, and the bits it drops into the sticky bit
//   stage 3  the rounding increment, with both exponents the carry out of it may leave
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

  typedef struct packed {
    carry_t             c;
    fp_pkg::wide_exp_t  exp;
    fp_pkg::round_sig_t sig;         // denormalized: sig[0] the guard bit
    logic               sticky;
  } shifted_t;

  typedef struct packed {
    carry_t                      c;
    logic [fp_pkg::ManWidth+1:0] rounded;     // {carry, integer bit, fraction}
    logic [fp_pkg::ExpWidth-1:0] exp;         // the exponent field without a carry ...
    logic [fp_pkg::ExpWidth-1:0] exp_carry;   // ... and with one
    logic                        overflow;    // the exponent is past the finite range ...
    logic                        overflow_carry;  // ... once the carry is added
  } rounded_t;

  function automatic shift_amount_t shift_amount(input logic special, input logic [31:0] special_res,
                                                 input fp_pkg::round_in_t r);
    shift_amount_t s;
    s.c.special     = special;
    s.c.special_res = special_res;
    s.c.sign        = r.sign;
    s.sig           = r.mag.sig;
    s.sticky        = r.mag.sticky;
    s.exp           = r.mag.exp;
    s.shift         = '0;
    if (r.mag.exp < 1) begin
      s.exp   = 1;
      s.shift = (r.mag.exp < fp_pkg::wide_exp_t'(1 - int'(SigWidth)))
                ? ShiftWidth'(SigWidth) : ShiftWidth'(fp_pkg::wide_exp_t'(1) - r.mag.exp);
    end
    shift_amount = s;
  endfunction

  function automatic shifted_t denormalize(input shift_amount_t s);
    shifted_t d;
    logic     dropped;
    dropped = 1'b0;
    // Each bit below the shift is dropped: one comparison of its index a bit, then their OR.
    for (int unsigned i = 0; i < SigWidth; i++) begin
      dropped = dropped | (s.sig[i] & (ShiftWidth'(i) < s.shift));
    end
    d.c      = s.c;
    d.exp    = s.exp;
    d.sig    = s.sig >> s.shift;
    d.sticky = s.sticky | dropped;
    denormalize = d;
  endfunction

  function automatic rounded_t round_up(input shifted_t d);
    rounded_t r;
    logic     up;
    up               = d.sig[0] & (d.sticky | d.sig[1]);
    r.c              = d.c;
    r.rounded        = {1'b0, d.sig[SigWidth-1:1]} + (fp_pkg::ManWidth+2)'(up);
    r.exp            = d.exp[fp_pkg::ExpWidth-1:0];
    r.exp_carry      = d.exp[fp_pkg::ExpWidth-1:0] + 1'b1;
    r.overflow       = d.exp >= fp_pkg::wide_exp_t'(fp_pkg::ExpAllOnes);
    r.overflow_carry = d.exp >= fp_pkg::wide_exp_t'(fp_pkg::ExpAllOnes) - 1;
    round_up = r;
  endfunction

  function automatic logic [31:0] pack(input rounded_t r);
    logic                        carry, integer_bit, overflow;
    logic [fp_pkg::ExpWidth-1:0] exp;
    logic [fp_pkg::ManWidth-1:0] fraction;
    // A carry out of the increment leaves 10.000...: shifted right, the fraction is zero.
    carry       = r.rounded[fp_pkg::ManWidth+1];
    integer_bit = carry | r.rounded[fp_pkg::ManWidth];
    fraction    = carry ? '0 : r.rounded[fp_pkg::ManWidth-1:0];
    exp         = carry ? r.exp_carry : r.exp;
    overflow    = carry ? r.overflow_carry : r.overflow;
    if (r.c.special) begin
      pack = r.c.special_res;
    end else if (overflow) begin
      pack = {r.c.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else begin
      pack = {r.c.sign, integer_bit ? exp : {fp_pkg::ExpWidth{1'b0}}, fraction};
    end
  endfunction

  shift_amount_t shift_q;
  shifted_t      shifted_q;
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
    if (en_i && fp_pkg::stage_active(valid_q[0])) shifted_q <= denormalize(shift_q);
    if (en_i && fp_pkg::stage_active(valid_q[1])) rounded_q <= round_up(shifted_q);
    if (en_i && fp_pkg::stage_active(valid_q[2])) res_q <= pack(rounded_q);
  end

  assign valid_o = valid_q[fp_pkg::RoundLatency-1];
  assign res_o   = res_q;

endmodule
