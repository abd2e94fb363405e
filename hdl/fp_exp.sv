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
// Each stage holds no more logic than the depth budget, and each product has a stage of its own
// (a DSP block between registers), each table read too (a ROM with a registered address and
// output) (docs/design.md §11, "The depth budget"):
//   stage 1  classify, the shift that puts x in fixed point      stage 7  the table addresses, r3^2
//   stage 2  x in Q64 (shifted, negated)                          stage 8  the table reads, r3^3, r3^4
//   stage 3  x log2e (product)                                    stage 9  T1 T2, r3^3/6, r3^4/24
//   stage 4  k, rounded                                           stage 10 the polynomial's sum
//   stage 5  k ln2 (product)                                      stage 11 T1 T2 poly (product)
//   stage 6  r = x - k ln2                                        stage 12 e^r = T1 T2 + that
//   stage 13 e^r normalized into [1, 2), scaled by 2^k: what fp_round rounds
// then fp_round's stages, which end the unit at fp_pkg::ExpLatency.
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
  localparam int unsigned KScaledWidth = XWidth - KViewShift + 18;
  localparam int unsigned KLn2Width   = KWidth + 81;
  localparam int unsigned T1Shift     = FixedFrac - 7;   // r >> 57 = floor(128 r)
  localparam int unsigned R3Bits      = FixedFrac - 14;
  localparam int unsigned StickyBits  = 63 - (fp_pkg::ManWidth + 1);
  localparam int unsigned ShiftWidth  = 6;           // x's shift into Q64: 15 .. 47
  localparam int unsigned OwnStages   = 13;

  typedef struct packed {
    logic        special;
    logic [31:0] special_res;
  } fixed_t;

  typedef struct packed {
    fixed_t                  f;
    logic                    sign;
    logic [fp_pkg::ManWidth-1:0] mantissa;
    logic [ShiftWidth-1:0]   shift;
  } s1_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [XWidth-1:0] x;
  } s2_t;

  typedef struct packed {
    fixed_t                         f;
    logic signed [XWidth-1:0]       x;
    logic signed [KScaledWidth-1:0] k_scaled;
  } s3_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [XWidth-1:0] x;
    logic signed [KWidth-1:0] k;
  } s4_t;

  typedef struct packed {
    fixed_t                      f;
    logic signed [XWidth-1:0]    x;
    logic signed [KWidth-1:0]    k;
    logic signed [KLn2Width-1:0] k_ln2;
  } s5_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic signed [63:0]       r;
  } s6_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic [6:0]               t1_index;
    logic [6:0]               t2_index;
    logic [R3Bits-1:0]        r3;
    logic [35:0]              r3_sq;
  } s7_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic [63:0]              t1;
    logic [63:0]              t2;
    logic [R3Bits-1:0]        r3;
    logic [35:0]              r3_sq;
    logic [21:0]              cube;     // r3^3, its bits from 2^-64 up
    logic [7:0]               quart;    // r3^4, likewise
  } s8_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic [63:0]              t12;
    logic [R3Bits-1:0]        r3;
    logic [35:0]              r3_sq;
    logic [21:0]              cube6;
    logic [7:0]               quart24;
  } s9_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic [63:0]              t12;
    logic [63:0]              poly;
  } s10_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic [63:0]              t12;
    logic [63:0]              tail;
  } s11_t;

  typedef struct packed {
    fixed_t                   f;
    logic signed [KWidth-1:0] k;
    logic [63:0]              e_r;
  } s12_t;

  typedef struct packed {
    fixed_t            f;
    fp_pkg::round_in_t r;
  } to_round_t;

  s1_t  s1_q;
  s2_t  s2_q;
  s3_t  s3_q;
  s4_t  s4_q;
  s5_t  s5_q;
  s6_t  s6_q;
  s7_t  s7_q;
  s8_t  s8_q;
  s9_t  s9_q;
  s10_t s10_q;
  s11_t s11_q;
  s12_t s12_q;
  to_round_t to_round_q;
  logic [OwnStages-1:0] valid_q;

  // Each stage is a function of the stage before it, computed only where a register loads (see
  // the register block below), so an idle stage costs a simulator one test of its valid bit.

  // Stage 1: classify; the shift that puts x in fixed point.
  function automatic s1_t stage1(input logic [31:0] a);
    s1_t           s;
    fp_pkg::fp32_t x;
    x               = fp_pkg::fp32_t'(a);
    s.f.special     = 1'b1;
    s.f.special_res = fp_pkg::PosOne;
    if (x.exponent == fp_pkg::ExpAllOnes) begin
      s.f.special_res = (x.mantissa != '0) ? fp_pkg::CanonicalNan : (x.sign ? fp_pkg::PosZero : fp_pkg::PosInf);
    end else if (int'(x.exponent) >= int'(MaxExpField)) begin
      s.f.special_res = x.sign ? fp_pkg::PosZero : fp_pkg::PosInf;
    end else if (int'(x.exponent) < int'(MinExpField)) begin
      s.f.special_res = fp_pkg::PosOne;
    end else begin
      s.f.special = 1'b0;
    end
    s.sign     = x.sign;
    s.mantissa = x.mantissa;
    // For non-special inputs the shift is 15 .. 47; what others compute `special` masks.
    s.shift    = ShiftWidth'(x.exponent - 8'(fp_pkg::Bias + fp_pkg::ManWidth - FixedFrac));
    stage1     = s;
  endfunction

  // Stage 2: x in Q64.
  function automatic s2_t stage2(input s1_t p);
    s2_t               s;
    logic [XWidth-1:0] x_mag;
    x_mag  = XWidth'({1'b1, p.mantissa}) << p.shift;
    s.f    = p.f;
    s.x    = p.sign ? -$signed(x_mag) : $signed(x_mag);
    stage2 = s;
  endfunction

  // Stage 3: x log2e from a Q14 view of x.
  function automatic s3_t stage3(input s2_t p);
    s3_t                                 s;
    logic signed [XWidth-KViewShift-1:0] x_view;
    x_view     = p.x[XWidth-1:KViewShift];
    s.f        = p.f;
    s.x        = p.x;
    s.k_scaled = $signed(x_view) * $signed({1'b0, fp_exp_tables_pkg::Log2eQ16});
    stage3     = s;
  endfunction

  // Stage 4: k = round(x log2e).
  function automatic s4_t stage4(input s3_t p);
    s4_t s;
    s.f    = p.f;
    s.x    = p.x;
    s.k    = KWidth'((p.k_scaled + (1 <<< 29)) >>> 30);
    stage4 = s;
  endfunction

  // Stage 5: k ln2 in Q80.
  function automatic s5_t stage5(input s4_t p);
    s5_t s;
    s.f     = p.f;
    s.x     = p.x;
    s.k     = p.k;
    s.k_ln2 = $signed(p.k) * $signed({1'b0, fp_exp_tables_pkg::Ln2Q80});
    stage5  = s;
  endfunction

  // Stage 6: r = x - k ln2 in Q64.
  function automatic s6_t stage6(input s5_t p);
    s6_t                      s;
    logic signed [XWidth-1:0] k_ln2_q64;
    logic signed [XWidth-1:0] r_wide;
    k_ln2_q64 = XWidth'((p.k_ln2 + (1 <<< 15)) >>> 16);
    r_wide    = p.x - k_ln2_q64;
    s.f       = p.f;
    s.k       = p.k;
    s.r       = r_wide[63:0];
    stage6    = s;
  endfunction

  // Stage 7: split r = i/128 + j/2^14 + r3; the table addresses; r3^2.
  function automatic s7_t stage7(input s6_t p);
    s7_t               s;
    logic signed [6:0] i;
    logic [99:0]       r3_sq_full;
    i          = p.r[63:T1Shift];
    s.f        = p.f;
    s.k        = p.k;
    s.t1_index = 7'(i + 7'(fp_exp_tables_pkg::T1Offset));
    s.t2_index = p.r[T1Shift-1:R3Bits];
    s.r3       = p.r[R3Bits-1:0];
    r3_sq_full = 100'(s.r3) * 100'(s.r3);
    s.r3_sq    = r3_sq_full[99:64];
    stage7     = s;
  endfunction

  // Stage 8: read the tables; r3^3 and r3^4.
  function automatic s8_t stage8(input s7_t p);
    s8_t         s;
    logic [85:0] cube_full;
    logic [71:0] quart_full;
    cube_full  = 86'(p.r3_sq) * 86'(p.r3);
    quart_full = 72'(p.r3_sq) * 72'(p.r3_sq);
    s.f        = p.f;
    s.k        = p.k;
    s.t1       = fp_exp_tables_pkg::exp_t1(p.t1_index);
    s.t2       = fp_exp_tables_pkg::exp_t2(p.t2_index);
    s.r3       = p.r3;
    s.r3_sq    = p.r3_sq;
    s.cube     = cube_full[85:64];
    s.quart    = quart_full[71:64];
    stage8     = s;
  endfunction

  // Stage 9: T1 T2; r3^3/6 and r3^4/24.
  function automatic s9_t stage9(input s8_t p);
    s9_t          s;
    logic [127:0] t12_full;
    logic [85:0]  cube6_full;
    logic [71:0]  quart24_full;
    t12_full     = 128'(p.t1) * 128'(p.t2);
    cube6_full   = 86'(p.cube) * 86'(fp_exp_tables_pkg::Inv6Q64);
    quart24_full = 72'(p.quart) * 72'(fp_exp_tables_pkg::Inv24Q64);
    s.f          = p.f;
    s.k          = p.k;
    s.t12        = t12_full[126:63];
    s.r3         = p.r3;
    s.r3_sq      = p.r3_sq;
    s.cube6      = cube6_full[85:64];
    s.quart24    = quart24_full[71:64];
    stage9       = s;
  endfunction

  // Stage 10: e^r3 - 1 = r3 + r3^2/2 + r3^3/6 + r3^4/24.
  function automatic s10_t stage10(input s9_t p);
    s10_t s;
    s.f     = p.f;
    s.k     = p.k;
    s.t12   = p.t12;
    s.poly  = 64'(p.r3) + 64'(p.r3_sq[35:1]) + 64'(p.cube6) + 64'(p.quart24);
    stage10 = s;
  endfunction

  // Stage 11: T1 T2 (e^r3 - 1).
  function automatic s11_t stage11(input s10_t p);
    s11_t         s;
    logic [127:0] tail;
    tail    = 128'(p.t12) * 128'(p.poly);
    s.f     = p.f;
    s.k     = p.k;
    s.t12   = p.t12;
    s.tail  = tail[127:64];
    stage11 = s;
  endfunction

  // Stage 12: e^r = T1 T2 (1 + poly) in Q63.
  function automatic s12_t stage12(input s11_t p);
    s12_t s;
    s.f     = p.f;
    s.k     = p.k;
    s.e_r   = p.t12 + p.tail;
    stage12 = s;
  endfunction

  // Stage 13: normalize e^r into [1, 2) and scale by 2^k: what fp_round rounds.
  function automatic to_round_t stage13(input s12_t p);
    to_round_t         t;
    logic [63:0]       e_r;
    fp_pkg::wide_exp_t exp;
    e_r = p.e_r;
    exp = fp_pkg::wide_exp_t'($signed(p.k)) + fp_pkg::wide_exp_t'(fp_pkg::Bias);
    if (!e_r[63]) begin
      e_r = e_r << 1;
      exp = exp - 1;
    end
    t.f            = p.f;
    t.r.sign       = 1'b0;
    t.r.mag.exp    = exp;
    t.r.mag.sig    = e_r[63:StickyBits];
    t.r.mag.sticky = |e_r[StickyBits-1:0];
    stage13        = t;
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (en_i) begin
      valid_q <= {valid_q[OwnStages-2:0], valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      if (fp_pkg::stage_active(valid_i))     s1_q       <= stage1(a_i);
      if (fp_pkg::stage_active(valid_q[0]))  s2_q       <= stage2(s1_q);
      if (fp_pkg::stage_active(valid_q[1]))  s3_q       <= stage3(s2_q);
      if (fp_pkg::stage_active(valid_q[2]))  s4_q       <= stage4(s3_q);
      if (fp_pkg::stage_active(valid_q[3]))  s5_q       <= stage5(s4_q);
      if (fp_pkg::stage_active(valid_q[4]))  s6_q       <= stage6(s5_q);
      if (fp_pkg::stage_active(valid_q[5]))  s7_q       <= stage7(s6_q);
      if (fp_pkg::stage_active(valid_q[6]))  s8_q       <= stage8(s7_q);
      if (fp_pkg::stage_active(valid_q[7]))  s9_q       <= stage9(s8_q);
      if (fp_pkg::stage_active(valid_q[8]))  s10_q      <= stage10(s9_q);
      if (fp_pkg::stage_active(valid_q[9]))  s11_q      <= stage11(s10_q);
      if (fp_pkg::stage_active(valid_q[10])) s12_q      <= stage12(s11_q);
      if (fp_pkg::stage_active(valid_q[11])) to_round_q <= stage13(s12_q);
    end
  end

  fp_round u_round (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i      (valid_q[OwnStages-1]),
    .special_i    (to_round_q.f.special),
    .special_res_i(to_round_q.f.special_res),
    .round_in_i   (to_round_q.r),
    .valid_o,
    .res_o
  );

`ifndef SYNTHESIS
  if (fp_pkg::ExpLatency != OwnStages + fp_pkg::RoundLatency) begin : gen_latency_check
    $fatal(1, "fp_exp: its stages do not add up to fp_pkg::ExpLatency");
  end
`endif

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, the rounding
  // decision on what fp_round rounds (never exact, so no ties), and
  // the clamp: the input ranges stage1 settles without computing, and the exponents just inside.
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q[OwnStages-1] && !to_round_q.f.special) round_kind = fp_pkg::fp_round_kind(to_round_q.r);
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
