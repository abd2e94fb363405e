// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// Pipelined binary32 adder/subtracter: res_o = a_i + b_i, or a_i - b_i when sub_i.
//
// Stage 1 unpacks, orders the operands by magnitude and aligns the smaller one, keeping guard,
// round and a jammed sticky bit (three bits below the significand are enough for a correctly
// rounded sum, as in HardFloat and cvfpu). Stage 2 adds, normalizes and rounds. The remaining
// stages balance the unit to fp_pkg::AddSubLatency.
module fp_addsub (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic        sub_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  localparam int unsigned ExtraBits = 3;                   // guard, round, sticky
  localparam int unsigned AlignWidth = fp_pkg::ManWidth + 1 + ExtraBits;

  typedef struct packed {
    logic                  special;      // result fixed by the operand classes
    logic [31:0]           special_res;
    logic                  sign_big;
    logic                  eff_sub;
    logic [fp_pkg::ExpWidth-1:0]   exp_big;
    logic [AlignWidth-1:0] sig_big;
    logic [AlignWidth-1:0] sig_small;    // aligned, sticky jammed into bit 0
  } aligned_t;

  aligned_t aligned_q;
  logic     valid_q;

  // Each stage is a function of the stage before it, computed only where its register loads or
  // its valid is set, so an idle stage costs a simulator one test of its valid bit.
  function automatic aligned_t align(input logic [31:0] a_bits, input logic [31:0] b_bits, input logic sub);
    fp_pkg::fp_unpacked_t          a, b, op_big, op_small;
    int unsigned           align_dist;
    logic [AlignWidth-1:0] small_sig;
    aligned_t              al;
    a      = fp_pkg::fp_unpack(a_bits);
    b      = fp_pkg::fp_unpack(b_bits);
    b.sign = b.sign ^ sub;

    al.special     = 1'b0;
    al.special_res = fp_pkg::PosZero;
    if (a.is_nan || b.is_nan || (a.is_inf && b.is_inf && (a.sign != b.sign))) begin
      al.special     = 1'b1;
      al.special_res = fp_pkg::CanonicalNan;
    end else if (a.is_inf) begin
      al.special     = 1'b1;
      al.special_res = {a.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else if (b.is_inf) begin
      al.special     = 1'b1;
      al.special_res = {b.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end

    if ({a.exp, a.sig} >= {b.exp, b.sig}) begin
      op_big   = a;
      op_small = b;
    end else begin
      op_big   = b;
      op_small = a;
    end
    align_dist = int'(op_big.exp) - int'(op_small.exp);
    small_sig  = {op_small.sig, {ExtraBits{1'b0}}};
    if (align_dist >= AlignWidth) begin
      al.sig_small = {{(AlignWidth-1){1'b0}}, small_sig != '0};
    end else begin
      al.sig_small = (small_sig >> align_dist) |
                     AlignWidth'(|(small_sig & ~({AlignWidth{1'b1}} << align_dist)));
    end
    al.sig_big  = {op_big.sig, {ExtraBits{1'b0}}};
    al.exp_big  = op_big.exp;
    al.sign_big = op_big.sign;
    al.eff_sub  = op_big.sign != op_small.sign;
    align = al;
  endfunction

  // The sum, normalized into what fp_round_pack rounds.
  function automatic fp_pkg::round_in_t add_normalize(input aligned_t al);
    logic [AlignWidth:0] sum;      // one carry bit above the aligned width
    fp_pkg::wide_exp_t           exp;
    int unsigned         lz, shift;
    fp_pkg::round_in_t n;
    sum = al.eff_sub ? {1'b0, al.sig_big} - {1'b0, al.sig_small}
                     : {1'b0, al.sig_big} + {1'b0, al.sig_small};
    exp = fp_pkg::wide_exp_t'(al.exp_big);
    if (sum[AlignWidth]) begin
      sum = (sum >> 1) | (AlignWidth+1)'(sum[0]);
      exp = exp + 1;
    end else begin
      lz    = int'(fp_pkg::fp_lzc64({sum[AlignWidth-1:0], {(64-AlignWidth){1'b0}}}));
      // Normalize no further than the subnormal exponent: such a sum is exact.
      shift = (lz < int'(exp) - 1) ? lz : int'(exp) - 1;
      sum   = sum << shift;
      exp   = exp - fp_pkg::wide_exp_t'(shift);
    end
    // After normalization the carry bit is clear: the sum is zero exactly when sig and sticky are.
    n.sign       = al.sign_big;
    n.mag.exp    = exp;
    n.mag.sig    = sum[AlignWidth-1:ExtraBits-1];
    n.mag.sticky = |sum[ExtraBits-2:0];
    add_normalize = n;
  endfunction

  function automatic logic exact_zero(input fp_pkg::round_sig_t sig, input logic sticky);
    exact_zero = sig == '0 && !sticky;
  endfunction

  function automatic logic [31:0] add_round(input aligned_t al);
    fp_pkg::round_in_t r;
    r = add_normalize(al);
    if (al.special) begin
      add_round = al.special_res;
    end else if (exact_zero(r.mag.sig, r.mag.sticky)) begin
      // An exact zero is +0 in round-to-nearest, unless both operands were -0.
      add_round = {al.sign_big & ~al.eff_sub, 31'b0};
    end else begin
      add_round = fp_pkg::fp_round_pack(r);
    end
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= 1'b0;
    end else if (en_i) begin
      valid_q <= valid_i;
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(valid_i)) aligned_q <= align(a_i, b_i, sub_i);
  end

  logic [31:0] sum_res;
  // An if, not a ?: , so that a simulator evaluates the function only when the stage is valid.
  always_comb begin
    sum_res = '0;
    if (fp_pkg::stage_active(valid_q)) sum_res = add_round(aligned_q);
  end

  fp_pipe #(
    .Width(32),
    .Depth(fp_pkg::AddSubLatency - 1)
  ) u_balance (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q),
    .data_i (sum_res),
    .valid_o,
    .data_o (res_o)
  );

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, and the rounding
  // decision on add_round's own normalization.
  function automatic fp_pkg::round_kind_t add_round_kind(input aligned_t al);
    fp_pkg::round_in_t r;
    r = add_normalize(al);
    add_round_kind = (al.special || exact_zero(r.mag.sig, r.mag.sticky)) ? '0
                                                                         : fp_pkg::fp_round_kind(r);
  endfunction

  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q) round_kind = add_round_kind(aligned_q);
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover u_cover_b (.clk_i, .valid_i(en_i && valid_i), .bits_i(b_i));
  fp_class_cover u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover #(.TinyInexact(1'b0)) u_cover_round (.clk_i, .en_i, .kind_i(round_kind));

  // Cancellation: an effective subtraction of close operands, whose sum normalizes far left.
  `EMO_COVER(EffectiveSubtraction, en_i && valid_q && !aligned_q.special &&
                                   aligned_q.eff_sub)
  `EMO_COVER(ExactCancellation, en_i && valid_q && !aligned_q.special &&
                                aligned_q.eff_sub && aligned_q.sig_big == aligned_q.sig_small)
`endif

endmodule
