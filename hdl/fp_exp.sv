// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// Pipelined binary32 exponential: res_o = e^a_i, correctly rounded for every input.
//
// Range reduction, two tables and a short polynomial, in the manner of FloPoCo's FPExp but carried
// to about 2^-61 relative accuracy so that the final rounding is correct (binary32 exp needs about
// 2^-53; faithful rounding would need only a few guard bits):
//   x = k ln2 + r,  k = round(x log2e) from a Q14 view of x,  |r| <= ln2/2 + 2^-9
//   r = i/128 + j/2^14 + r3,  0 <= r3 < 2^-14
//   e^x = 2^k * T1[i] * T2[j] * (1 + r3 + r3^2/2 + r3^3/6 + r3^4/24)
// x and r are Q64 (ln2 carried to 80 bits), the tables Q63, every product keeps 64 fraction bits.
// golden/fp_exp.cpp models this step for step; the suite checks the model against MPFR on all
// 2^32 inputs and this RTL against the model.
//
// Stage 1 unpacks and picks k, stage 2 reduces, stage 3 reads the tables, stage 4 evaluates the
// polynomial, stage 5 multiplies, stage 6 rounds; the rest balance the unit to ExpLatency.
module fp_exp (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  // |x| < 2^-26 rounds to exactly 1; |x| >= 2^7 overflows to +inf or underflows to +0.
  localparam int unsigned MinExpField = fp_pkg::Bias - 26;
  localparam int unsigned MaxExpField = fp_pkg::Bias + 7;
  localparam int unsigned FixedFrac   = 64;          // x and r are Q64
  localparam int unsigned XWidth      = 7 + FixedFrac + 2;  // |x| < 2^7, plus sign
  localparam int unsigned KViewShift  = 50;          // x >> 50: Q14 view for picking k
  localparam int unsigned KWidth      = 11;
  localparam int unsigned T1Shift     = FixedFrac - 7;   // r >> 57 = floor(128 r)
  localparam int unsigned R3Bits      = FixedFrac - 14;
  localparam int unsigned StickyBits  = 63 - (fp_pkg::ManWidth + 1);
  localparam int unsigned Stages      = 5;           // registered logic stages before rounding

  typedef struct packed {
    logic        special;
    logic [31:0] special_res;
    logic signed [KWidth-1:0] k;
  } common_t;

  typedef struct packed {
    common_t                  c;
    logic signed [XWidth-1:0] x;
  } s1_t;

  typedef struct packed {
    common_t            c;
    logic signed [63:0] r;
  } s2_t;

  typedef struct packed {
    common_t           c;
    logic [R3Bits-1:0] r3;
    logic [35:0]       r3_sq;
    logic [63:0]       t12;
  } s3_t;

  typedef struct packed {
    common_t     c;
    logic [63:0] poly;
    logic [63:0] t12;
  } s4_t;

  typedef struct packed {
    common_t     c;
    logic [63:0] e_r;
  } s5_t;

  s1_t s1_q;
  s2_t s2_q;
  s3_t s3_q;
  s4_t s4_q;
  s5_t s5_q;
  logic [Stages-1:0] valid_q;

  // Each stage is a function of the stage before it, computed only where a register loads (see
  // the register block below), so an idle stage costs a simulator one test of its valid bit.

  // Stage 1: classify, x in fixed point, k.
  function automatic s1_t stage1(input logic [31:0] a);
    s1_t                      s;
    fp_pkg::fp32_t                    x;
    logic [XWidth-1:0]        x_mag;
    logic signed [XWidth-KViewShift-1:0] x_view;
    logic signed [XWidth-KViewShift+17:0] k_scaled;
    int unsigned              shift;
    s = '0;
    x = fp_pkg::fp32_t'(a);
    s.c.special     = 1'b1;
    s.c.special_res = fp_pkg::PosOne;
    if (x.exponent == fp_pkg::ExpAllOnes) begin
      s.c.special_res = (x.mantissa != '0) ? fp_pkg::CanonicalNan : (x.sign ? fp_pkg::PosZero : fp_pkg::PosInf);
    end else if (int'(x.exponent) >= int'(MaxExpField)) begin
      s.c.special_res = x.sign ? fp_pkg::PosZero : fp_pkg::PosInf;
    end else if (int'(x.exponent) < int'(MinExpField)) begin
      s.c.special_res = fp_pkg::PosOne;
    end else begin
      s.c.special = 1'b0;
    end
    // For non-special inputs shift is 15 .. 47; others are masked by `special`.
    shift    = s.c.special ? 0 : int'(x.exponent) - int'(fp_pkg::Bias) - int'(fp_pkg::ManWidth) + int'(FixedFrac);
    x_mag    = XWidth'({1'b1, x.mantissa}) << shift;
    s.x      = x.sign ? -$signed(x_mag) : $signed(x_mag);
    x_view   = s.x[XWidth-1:KViewShift];
    k_scaled = $signed(x_view) * $signed({1'b0, fp_exp_tables_pkg::Log2eQ16});
    s.c.k    = KWidth'((k_scaled + (1 <<< 29)) >>> 30);
    stage1 = s;
  endfunction

  // Stage 2: r = x - k ln2 in Q64.
  function automatic s2_t stage2(input s1_t p);
    s2_t                         s;
    logic signed [KWidth+81-1:0] k_ln2;
    logic signed [XWidth-1:0]    k_ln2_q64;
    logic signed [XWidth-1:0]    r_wide;
    k_ln2     = $signed(p.c.k) * $signed({1'b0, fp_exp_tables_pkg::Ln2Q80});
    k_ln2_q64 = XWidth'((k_ln2 + (1 <<< 15)) >>> 16);
    r_wide    = p.x - k_ln2_q64;
    s.c       = p.c;
    s.r       = r_wide[63:0];
    stage2 = s;
  endfunction

  // Stage 3: split r, read the tables, square r3, multiply the table values.
  function automatic s3_t stage3(input s2_t p);
    s3_t               s;
    logic signed [6:0] i;
    logic [6:0]        j;
    logic [99:0]       r3_sq_full;
    logic [127:0]      t12_full;
    i          = p.r[63:T1Shift];
    j          = p.r[T1Shift-1:R3Bits];
    s.c        = p.c;
    s.r3       = p.r[R3Bits-1:0];
    r3_sq_full = 100'(s.r3) * 100'(s.r3);
    s.r3_sq    = r3_sq_full[99:64];
    t12_full   = 128'(fp_exp_tables_pkg::exp_t1(7'(i + 7'(fp_exp_tables_pkg::T1Offset)))) * 128'(fp_exp_tables_pkg::exp_t2(j));
    s.t12      = t12_full[126:63];
    stage3 = s;
  endfunction

  // Stage 4: e^r3 - 1 = r3 + r3^2/2 + r3^3/6 + r3^4/24.
  function automatic s4_t stage4(input s3_t p);
    s4_t         s;
    logic [85:0] cube_full;
    logic [71:0] quart_full;
    logic [85:0] cube6_full;
    logic [71:0] quart24_full;
    cube_full    = 86'(p.r3_sq) * 86'(p.r3);
    quart_full   = 72'(p.r3_sq) * 72'(p.r3_sq);
    cube6_full   = 86'(cube_full[85:64]) * 86'(fp_exp_tables_pkg::Inv6Q64);
    quart24_full = 72'(quart_full[71:64]) * 72'(fp_exp_tables_pkg::Inv24Q64);
    s.c          = p.c;
    s.t12        = p.t12;
    s.poly       = 64'(p.r3) + 64'(p.r3_sq[35:1]) + 64'(cube6_full[85:64]) + 64'(quart24_full[71:64]);
    stage4 = s;
  endfunction

  // Stage 5: e^r = T1 T2 (1 + poly) in Q63.
  function automatic s5_t stage5(input s4_t p);
    s5_t          s;
    logic [127:0] tail;
    tail  = 128'(p.t12) * 128'(p.poly);
    s.c   = p.c;
    s.e_r = p.t12 + tail[127:64];
    stage5 = s;
  endfunction

  // Stage 6: normalize e^r into [1, 2), scale by 2^k and round.
  function automatic fp_pkg::round_in_t exp_normalize(input s5_t p);
    logic [63:0] e_r;
    fp_pkg::wide_exp_t   exp;
    fp_pkg::round_in_t n;
    e_r = p.e_r;
    exp = fp_pkg::wide_exp_t'($signed(p.c.k)) + fp_pkg::wide_exp_t'(fp_pkg::Bias);
    if (!e_r[63]) begin
      e_r = e_r << 1;
      exp = exp - 1;
    end
    n.sign       = 1'b0;
    n.mag.exp    = exp;
    n.mag.sig    = e_r[63:StickyBits];
    n.mag.sticky = |e_r[StickyBits-1:0];
    exp_normalize = n;
  endfunction

  function automatic logic [31:0] stage6(input s5_t p);
    stage6 = p.c.special ? p.c.special_res : fp_pkg::fp_round_pack(exp_normalize(p));
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (en_i) begin
      valid_q <= {valid_q[Stages-2:0], valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      if (fp_pkg::stage_active(valid_i))    s1_q <= stage1(a_i);
      if (fp_pkg::stage_active(valid_q[0])) s2_q <= stage2(s1_q);
      if (fp_pkg::stage_active(valid_q[1])) s3_q <= stage3(s2_q);
      if (fp_pkg::stage_active(valid_q[2])) s4_q <= stage4(s3_q);
      if (fp_pkg::stage_active(valid_q[3])) s5_q <= stage5(s4_q);
    end
  end

  logic [31:0] exp_res;
  // An if, not a ?: , so that a simulator evaluates the function only when the stage is valid.
  always_comb begin
    exp_res = '0;
    if (fp_pkg::stage_active(valid_q[Stages-1])) exp_res = stage6(s5_q);
  end

  fp_pipe #(
    .Width(32),
    .Depth(fp_pkg::ExpLatency - Stages)
  ) u_balance (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q[Stages-1]),
    .data_i (exp_res),
    .valid_o,
    .data_o (res_o)
  );

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, the rounding
  // decision on stage6's own normalization (never exact, so no ties), and
  // the clamp: the input ranges stage1 settles without computing, and the exponents just inside.
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q[Stages-1] && !s5_q.c.special) round_kind = fp_pkg::fp_round_kind(exp_normalize(s5_q));
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover #(.Negative(1'b0)) u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover #(.ExactResults(1'b0)) u_cover_round (.clk_i, .en_i, .kind_i(round_kind));

  logic       cover_in;
  logic [7:0] cover_exponent;
  assign cover_in       = en_i && valid_i && (a_i[30:23] != fp_pkg::ExpAllOnes);
  assign cover_exponent = a_i[30:23];

  `EMO_COVER(ClampToInf, cover_in && !a_i[31] &&
                         int'(cover_exponent) >= int'(MaxExpField))
  `EMO_COVER(ClampToZero, cover_in && a_i[31] &&
                          int'(cover_exponent) >= int'(MaxExpField))
  `EMO_COVER(ClampToOne, cover_in && a_i[30:0] != '0 &&
                         int'(cover_exponent) < int'(MinExpField))
  `EMO_COVER(ComputedBelowClamp, cover_in &&
                                 int'(cover_exponent) == int'(MaxExpField) - 1)
  `EMO_COVER(ComputedAboveOne, cover_in &&
                               int'(cover_exponent) == int'(MinExpField))
`endif

endmodule
