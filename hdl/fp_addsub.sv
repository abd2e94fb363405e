// Pipelined binary32 adder/subtracter: res_o = a_i + b_i, or a_i - b_i when sub_i.
//
// Stage 1 unpacks, orders the operands by magnitude and aligns the smaller one, keeping guard,
// round and a jammed sticky bit (three bits below the significand are enough for a correctly
// rounded sum, as in HardFloat and cvfpu). Stage 2 adds, normalizes and rounds. The remaining
// stages balance the unit to fp_pkg::AddSubLatency.
module fp_addsub
  import fp_pkg::*;
(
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
  localparam int unsigned AlignWidth = ManWidth + 1 + ExtraBits;

  typedef struct packed {
    logic                  special;      // result fixed by the operand classes
    logic [31:0]           special_res;
    logic                  sign_big;
    logic                  eff_sub;
    logic [ExpWidth-1:0]   exp_big;
    logic [AlignWidth-1:0] sig_big;
    logic [AlignWidth-1:0] sig_small;    // aligned, sticky jammed into bit 0
  } aligned_t;

  aligned_t aligned_d, aligned_q;
  logic     valid_q;

  always_comb begin
    fp_unpacked_t a, b, op_big, op_small;
    logic         b_sign;
    int unsigned  align_dist;
    logic [AlignWidth-1:0] small_sig;

    aligned_d = '0;
    a          = '0;
    b          = '0;
    op_big     = '0;
    op_small   = '0;
    b_sign     = 1'b0;
    align_dist = 0;
    small_sig  = '0;
    if (stage_active(valid_i)) begin
      a      = fp_unpack(a_i);
      b      = fp_unpack(b_i);
      b_sign = b.sign ^ sub_i;
      b.sign = b_sign;

      aligned_d.special     = 1'b0;
      aligned_d.special_res = PosZero;
      if (a.is_nan || b.is_nan || (a.is_inf && b.is_inf && (a.sign != b.sign))) begin
        aligned_d.special     = 1'b1;
        aligned_d.special_res = CanonicalNan;
      end else if (a.is_inf) begin
        aligned_d.special     = 1'b1;
        aligned_d.special_res = {a.sign, ExpAllOnes, {ManWidth{1'b0}}};
      end else if (b.is_inf) begin
        aligned_d.special     = 1'b1;
        aligned_d.special_res = {b.sign, ExpAllOnes, {ManWidth{1'b0}}};
      end

      if ({a.exp, a.sig} >= {b.exp, b.sig}) begin
        op_big   = a;
        op_small = b;
      end else begin
        op_big   = b;
        op_small = a;
      end
      align_dist      = int'(op_big.exp) - int'(op_small.exp);
      small_sig = {op_small.sig, {ExtraBits{1'b0}}};
      if (align_dist >= AlignWidth) begin
        aligned_d.sig_small = {{(AlignWidth-1){1'b0}}, small_sig != '0};
      end else begin
        aligned_d.sig_small = (small_sig >> align_dist) |
                              AlignWidth'(|(small_sig & ~({AlignWidth{1'b1}} << align_dist)));
      end
      aligned_d.sig_big  = {op_big.sig, {ExtraBits{1'b0}}};
      aligned_d.exp_big  = op_big.exp;
      aligned_d.sign_big = op_big.sign;
      aligned_d.eff_sub  = op_big.sign != op_small.sign;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= 1'b0;
    end else if (en_i) begin
      valid_q <= valid_i;
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && stage_active(valid_i)) aligned_q <= aligned_d;
  end

  logic [31:0] sum_res;

  always_comb begin
    logic [AlignWidth:0] sum;      // one carry bit above the aligned width
    wide_exp_t           exp;
    int unsigned         lz, shift;
    logic                sticky;

    sum_res = '0;
    sum     = '0;
    exp     = '0;
    lz      = 0;
    shift   = 0;
    sticky  = 1'b0;
    if (stage_active(valid_q)) begin
      sum = aligned_q.eff_sub ? {1'b0, aligned_q.sig_big} - {1'b0, aligned_q.sig_small}
                              : {1'b0, aligned_q.sig_big} + {1'b0, aligned_q.sig_small};
      exp = wide_exp_t'(aligned_q.exp_big);
      lz    = 0;
      shift = 0;
      if (sum[AlignWidth]) begin
        sum = (sum >> 1) | (AlignWidth+1)'(sum[0]);
        exp = exp + 1;
      end else begin
        lz    = int'(fp_lzc64({sum[AlignWidth-1:0], {(64-AlignWidth){1'b0}}}));
        // Normalize no further than the subnormal exponent: such a sum is exact.
        shift = (lz < int'(exp) - 1) ? lz : int'(exp) - 1;
        sum   = sum << shift;
        exp   = exp - wide_exp_t'(shift);
      end
      sticky = |sum[ExtraBits-2:0];

      if (aligned_q.special) begin
        sum_res = aligned_q.special_res;
      end else if (sum == '0) begin
        // An exact zero is +0 in round-to-nearest, unless both operands were -0.
        sum_res = {aligned_q.sign_big & ~aligned_q.eff_sub, 31'b0};
      end else begin
        sum_res = fp_round_pack(aligned_q.sign_big, exp,
                                sum[AlignWidth-1:ExtraBits-1], sticky);
      end
    end
  end

  fp_pipe #(
    .Width(32),
    .Depth(AddSubLatency - 1)
  ) u_balance (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q),
    .data_i (sum_res),
    .valid_o,
    .data_o (res_o)
  );

endmodule
