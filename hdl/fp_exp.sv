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
module fp_exp
  import fp_pkg::*;
  import fp_exp_tables_pkg::*;
(
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  // |x| < 2^-26 rounds to exactly 1; |x| >= 2^7 overflows to +inf or underflows to +0.
  localparam int unsigned MinExpField = Bias - 26;
  localparam int unsigned MaxExpField = Bias + 7;
  localparam int unsigned FixedFrac   = 64;          // x and r are Q64
  localparam int unsigned XWidth      = 7 + FixedFrac + 2;  // |x| < 2^7, plus sign
  localparam int unsigned KViewShift  = 50;          // x >> 50: Q14 view for picking k
  localparam int unsigned KWidth      = 11;
  localparam int unsigned T1Shift     = FixedFrac - 7;   // r >> 57 = floor(128 r)
  localparam int unsigned R3Bits      = FixedFrac - 14;
  localparam int unsigned StickyBits  = 63 - (ManWidth + 1);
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

  s1_t s1_d, s1_q;
  s2_t s2_d, s2_q;
  s3_t s3_d, s3_q;
  s4_t s4_d, s4_q;
  s5_t s5_d, s5_q;
  logic [Stages-1:0] valid_q;

  // Stage 1: classify, x in fixed point, k.
  always_comb begin
    fp32_t                    x;
    logic [XWidth-1:0]        x_mag;
    logic signed [XWidth-KViewShift-1:0] x_view;
    logic signed [XWidth-KViewShift+17:0] k_scaled;
    int unsigned              shift;
    s1_d = '0;
    x        = '0;
    x_mag    = '0;
    x_view   = '0;
    k_scaled = '0;
    shift    = 0;
    if (stage_active(valid_i)) begin
      x = fp32_t'(a_i);
      s1_d.c.special     = 1'b1;
      s1_d.c.special_res = PosOne;
      if (x.exponent == ExpAllOnes) begin
        s1_d.c.special_res = (x.mantissa != '0) ? CanonicalNan : (x.sign ? PosZero : PosInf);
      end else if (int'(x.exponent) >= int'(MaxExpField)) begin
        s1_d.c.special_res = x.sign ? PosZero : PosInf;
      end else if (int'(x.exponent) < int'(MinExpField)) begin
        s1_d.c.special_res = PosOne;
      end else begin
        s1_d.c.special = 1'b0;
      end
      // For non-special inputs shift is 15 .. 47; others are masked by `special`.
      shift  = s1_d.c.special ? 0
             : int'(x.exponent) - int'(Bias) - int'(ManWidth) + int'(FixedFrac);
      x_mag  = XWidth'({1'b1, x.mantissa}) << shift;
      s1_d.x = x.sign ? -$signed(x_mag) : $signed(x_mag);
      x_view = s1_d.x[XWidth-1:KViewShift];
      k_scaled = $signed(x_view) * $signed({1'b0, Log2eQ16});
      s1_d.c.k = KWidth'((k_scaled + (1 <<< 29)) >>> 30);
    end
  end

  // Stage 2: r = x - k ln2 in Q64.
  always_comb begin
    logic signed [KWidth+81-1:0] k_ln2;
    logic signed [XWidth-1:0]    k_ln2_q64;
    logic signed [XWidth-1:0]    r_wide;
    s2_d = '0;
    k_ln2     = '0;
    k_ln2_q64 = '0;
    r_wide    = '0;
    if (stage_active(valid_q[0])) begin
      k_ln2     = $signed(s1_q.c.k) * $signed({1'b0, Ln2Q80});
      k_ln2_q64 = XWidth'((k_ln2 + (1 <<< 15)) >>> 16);
      r_wide    = s1_q.x - k_ln2_q64;
      s2_d.c    = s1_q.c;
      s2_d.r    = r_wide[63:0];
    end
  end

  // Stage 3: split r, read the tables, square r3, multiply the table values.
  always_comb begin
    logic signed [6:0]  i;
    logic [6:0]         j;
    logic [99:0]        r3_sq_full;
    logic [127:0]       t12_full;
    s3_d = '0;
    i          = '0;
    j          = '0;
    r3_sq_full = '0;
    t12_full   = '0;
    if (stage_active(valid_q[1])) begin
      i          = s2_q.r[63:T1Shift];
      j          = s2_q.r[T1Shift-1:R3Bits];
      s3_d.c     = s2_q.c;
      s3_d.r3    = s2_q.r[R3Bits-1:0];
      r3_sq_full = 100'(s3_d.r3) * 100'(s3_d.r3);
      s3_d.r3_sq = r3_sq_full[99:64];
      t12_full   = 128'(exp_t1(7'(i + 7'(T1Offset)))) * 128'(exp_t2(j));
      s3_d.t12   = t12_full[126:63];
    end
  end

  // Stage 4: e^r3 - 1 = r3 + r3^2/2 + r3^3/6 + r3^4/24.
  always_comb begin
    logic [85:0]  cube_full;
    logic [71:0]  quart_full;
    logic [85:0]  cube6_full;
    logic [71:0]  quart24_full;
    s4_d = '0;
    cube_full    = '0;
    quart_full   = '0;
    cube6_full   = '0;
    quart24_full = '0;
    if (stage_active(valid_q[2])) begin
      cube_full    = 86'(s3_q.r3_sq) * 86'(s3_q.r3);
      quart_full   = 72'(s3_q.r3_sq) * 72'(s3_q.r3_sq);
      cube6_full   = 86'(cube_full[85:64]) * 86'(Inv6Q64);
      quart24_full = 72'(quart_full[71:64]) * 72'(Inv24Q64);
      s4_d.c       = s3_q.c;
      s4_d.t12     = s3_q.t12;
      s4_d.poly    = 64'(s3_q.r3) + 64'(s3_q.r3_sq[35:1]) + 64'(cube6_full[85:64])
                     + 64'(quart24_full[71:64]);
    end
  end

  // Stage 5: e^r = T1 T2 (1 + poly) in Q63.
  always_comb begin
    logic [127:0] tail;
    s5_d = '0;
    tail = '0;
    if (stage_active(valid_q[3])) begin
      tail     = 128'(s4_q.t12) * 128'(s4_q.poly);
      s5_d.c   = s4_q.c;
      s5_d.e_r = s4_q.t12 + tail[127:64];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (en_i) begin
      valid_q <= {valid_q[Stages-2:0], valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      if (stage_active(valid_i))    s1_q <= s1_d;
      if (stage_active(valid_q[0])) s2_q <= s2_d;
      if (stage_active(valid_q[1])) s3_q <= s3_d;
      if (stage_active(valid_q[2])) s4_q <= s4_d;
      if (stage_active(valid_q[3])) s5_q <= s5_d;
    end
  end

  // Stage 6: normalize e^r into [1, 2), scale by 2^k and round.
  logic [31:0] exp_res;

  always_comb begin
    logic [63:0] e_r;
    wide_exp_t   exp;
    e_r     = s5_q.e_r;
    exp     = wide_exp_t'($signed(s5_q.c.k)) + wide_exp_t'(Bias);
    exp_res = '0;
    if (stage_active(valid_q[Stages-1])) begin
      if (!e_r[63]) begin
        e_r = e_r << 1;
        exp = exp - 1;
      end
      exp_res = s5_q.c.special ? s5_q.c.special_res
              : fp_round_pack(1'b0, exp, e_r[63:StickyBits], |e_r[StickyBits-1:0]);
    end
  end

  fp_pipe #(
    .Width(32),
    .Depth(ExpLatency - Stages)
  ) u_balance (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q[Stages-1]),
    .data_i (exp_res),
    .valid_o,
    .data_o (res_o)
  );

endmodule
