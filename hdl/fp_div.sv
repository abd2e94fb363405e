// Pipelined binary32 divider: res_o = a_i / b_i.
//
// Radix-2 restoring digit recurrence, as in HardFloat's divider: after normalizing subnormal
// operands to significands in [1, 2), QuoBits quotient bits are produced (the quotient lies in
// (1/2, 2), so one integer bit, 23 fraction bits, a guard bit and one spare for the (1/2, 1)
// case); the final remainder is exact, so "remainder != 0" is the sticky bit.
// Stage 1 unpacks and normalizes, stages 2..DivLatency-1 each retire 2 or 3 quotient bits, and
// the last stage rounds.
module fp_div
  import fp_pkg::*;
(
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  localparam int unsigned SigWidth      = ManWidth + 1;
  localparam int unsigned QuoBits       = SigWidth + 2;
  localparam int unsigned IterStages    = DivLatency - 2;
  localparam int unsigned BaseIters     = QuoBits / IterStages;
  localparam int unsigned ExtraIterStgs = QuoBits % IterStages;  // these stages do one more

  typedef struct packed {
    logic                special;
    logic [31:0]         special_res;
    logic                sign;
    wide_exp_t           exp;        // biased exponent of quotient bit QuoBits-1
    logic [SigWidth-1:0] divisor;
    logic [SigWidth:0]   rem;        // partial remainder, always < 2 * divisor
    logic [QuoBits-1:0]  quo;
  } div_state_t;

  function automatic int unsigned iters_in_stage(int unsigned stage);
    return BaseIters + ((stage < ExtraIterStgs) ? 1 : 0);
  endfunction

  div_state_t  state_d [IterStages+1];
  div_state_t  state_q [IterStages+1];
  logic [IterStages:0] valid_q;

  always_comb begin
    fp_unpacked_t a, b;
    logic [6:0]   lz_a, lz_b;
    state_d[0] = '0;
    a          = '0;
    b          = '0;
    lz_a       = '0;
    lz_b       = '0;
    if (stage_active(valid_i)) begin
      a    = fp_unpack(a_i);
      b    = fp_unpack(b_i);
      lz_a = fp_lzc64({a.sig, {(64-SigWidth){1'b0}}});
      lz_b = fp_lzc64({b.sig, {(64-SigWidth){1'b0}}});

      state_d[0].sign    = a.sign ^ b.sign;
      state_d[0].special = 1'b1;
      if (a.is_nan || b.is_nan || (a.is_zero && b.is_zero) || (a.is_inf && b.is_inf)) begin
        state_d[0].special_res = CanonicalNan;
      end else if (a.is_inf || b.is_zero) begin
        state_d[0].special_res = {state_d[0].sign, ExpAllOnes, {ManWidth{1'b0}}};
      end else if (a.is_zero || b.is_inf) begin
        state_d[0].special_res = {state_d[0].sign, 31'b0};
      end else begin
        state_d[0].special     = 1'b0;
        state_d[0].special_res = PosZero;
      end
      state_d[0].exp     = wide_exp_t'(a.exp) - wide_exp_t'(lz_a) - wide_exp_t'(b.exp)
                           + wide_exp_t'(lz_b) + wide_exp_t'(Bias);
      state_d[0].divisor = b.sig << lz_b;
      state_d[0].rem     = {1'b0, a.sig << lz_a};
      state_d[0].quo     = '0;
    end
  end

  for (genvar s = 0; s <= IterStages; s++) begin : gen_stage
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q[s] <= 1'b0;
      end else if (en_i) begin
        valid_q[s] <= (s == 0) ? valid_i : valid_q[s-1];
      end
    end

    always_ff @(posedge clk_i) begin
      if (en_i && stage_active((s == 0) ? valid_i : valid_q[s-1])) state_q[s] <= state_d[s];
    end

    if (s < IterStages) begin : gen_iterate
      always_comb begin
        div_state_t st;
        st = '0;
        if (stage_active(valid_q[s])) begin
          st = state_q[s];
          for (int unsigned i = 0; i < iters_in_stage(s); i++) begin
            if (st.rem >= {1'b0, st.divisor}) begin
              st.rem = st.rem - {1'b0, st.divisor};
              st.quo = {st.quo[QuoBits-2:0], 1'b1};
            end else begin
              st.quo = {st.quo[QuoBits-2:0], 1'b0};
            end
            st.rem = st.rem << 1;
          end
        end
        state_d[s+1] = st;
      end
    end
  end

  logic [31:0] div_res;

  always_comb begin
    div_state_t last;
    logic       sticky;
    last    = state_q[IterStages];
    sticky  = last.rem != '0;
    div_res = '0;
    if (!stage_active(valid_q[IterStages])) begin
      div_res = '0;
    end else if (last.special) begin
      div_res = last.special_res;
    end else if (last.quo[QuoBits-1]) begin
      div_res = fp_round_pack(last.sign, last.exp, last.quo[QuoBits-1:1], last.quo[0] | sticky);
    end else begin
      div_res = fp_round_pack(last.sign, last.exp - 1, last.quo[QuoBits-2:0], sticky);
    end
  end

  fp_pipe #(
    .Width(32),
    .Depth(DivLatency - IterStages - 1)
  ) u_round (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q[IterStages]),
    .data_i (div_res),
    .valid_o,
    .data_o (res_o)
  );

endmodule
