// SPDX-License-Identifier: Apache-2.0
// Pipelined binary32 divider: res_o = a_i / b_i.
//
// Radix-2 restoring digit recurrence, as in HardFloat's divider: after normalizing subnormal
// operands to significands in [1, 2), QuoBits quotient bits are produced (the quotient lies in
// (1/2, 2), so one integer bit, 23 fraction bits, a guard bit and one spare for the (1/2, 1)
// case); the final remainder is exact, so "remainder != 0" is the sticky bit.
// Stage 1 unpacks and normalizes, stages 2..DivLatency-1 each retire 2 or 3 quotient bits, and
// the last stage rounds.
module fp_div (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  localparam int unsigned SigWidth      = fp_pkg::ManWidth + 1;
  localparam int unsigned QuoBits       = SigWidth + 2;
  localparam int unsigned IterStages    = fp_pkg::DivLatency - 2;
  localparam int unsigned BaseIters     = QuoBits / IterStages;
  localparam int unsigned ExtraIterStgs = QuoBits % IterStages;  // these stages do one more

  typedef struct packed {
    logic                special;
    logic [31:0]         special_res;
    logic                sign;
    fp_pkg::wide_exp_t           exp;        // biased exponent of quotient bit QuoBits-1
    logic [SigWidth-1:0] divisor;
    logic [SigWidth:0]   rem;        // partial remainder, always < 2 * divisor
    logic [QuoBits-1:0]  quo;
  } div_state_t;

  function automatic int unsigned iters_in_stage(int unsigned stage);
    iters_in_stage = BaseIters + ((stage < ExtraIterStgs) ? 1 : 0);
  endfunction

  // One state per stage, as a packed array of plain vectors: Yosys drops the dimension of an
  // array of a struct type (docs/design.md §11).
  localparam int unsigned StateWidth = 1 + 32 + 1 + fp_pkg::WideExpWidth + SigWidth + (SigWidth + 1)
                                     + QuoBits;
  logic [IterStages:0][StateWidth-1:0] state_q;
  div_state_t                          last_state;
  assign last_state = state_q[IterStages];
  logic [IterStages:0] valid_q;

  // Each stage is a function of the stage before it, computed only where its register loads or
  // its valid is set, so an idle stage costs a simulator one test of its valid bit.
  function automatic div_state_t unpack_normalize(input logic [31:0] a_bits, input logic [31:0] b_bits);
    fp_pkg::fp_unpacked_t a, b;
    logic [6:0]   lz_a, lz_b;
    div_state_t   st;
    a    = fp_pkg::fp_unpack(a_bits);
    b    = fp_pkg::fp_unpack(b_bits);
    lz_a = fp_pkg::fp_lzc64({a.sig, {(64-SigWidth){1'b0}}});
    lz_b = fp_pkg::fp_lzc64({b.sig, {(64-SigWidth){1'b0}}});

    st.sign    = a.sign ^ b.sign;
    st.special = 1'b1;
    if (a.is_nan || b.is_nan || (a.is_zero && b.is_zero) || (a.is_inf && b.is_inf)) begin
      st.special_res = fp_pkg::CanonicalNan;
    end else if (a.is_inf || b.is_zero) begin
      st.special_res = {st.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else if (a.is_zero || b.is_inf) begin
      st.special_res = {st.sign, 31'b0};
    end else begin
      st.special     = 1'b0;
      st.special_res = fp_pkg::PosZero;
    end
    st.exp     = fp_pkg::wide_exp_t'(a.exp) - fp_pkg::wide_exp_t'(lz_a) - fp_pkg::wide_exp_t'(b.exp) + fp_pkg::wide_exp_t'(lz_b)
               + fp_pkg::wide_exp_t'(fp_pkg::Bias);
    st.divisor = b.sig << lz_b;
    st.rem     = {1'b0, a.sig << lz_a};
    st.quo     = '0;
    unpack_normalize = st;
  endfunction

  function automatic div_state_t iterate(input div_state_t prev, input int unsigned iters);
    div_state_t st;
    st = prev;
    for (int unsigned i = 0; i < iters; i++) begin
      if (st.rem >= {1'b0, st.divisor}) begin
        st.rem = st.rem - {1'b0, st.divisor};
        st.quo = {st.quo[QuoBits-2:0], 1'b1};
      end else begin
        st.quo = {st.quo[QuoBits-2:0], 1'b0};
      end
      st.rem = st.rem << 1;
    end
    iterate = st;
  endfunction

  // The quotient, normalized into what fp_round_pack rounds: the final remainder is exact, so
  // "remainder != 0" is the sticky bit.
  function automatic fp_pkg::round_in_t div_normalize(input div_state_t last);
    logic sticky;
    fp_pkg::round_in_t n;
    sticky = last.rem != '0;
    n.sign = last.sign;
    if (last.quo[QuoBits-1]) begin
      n.mag.exp    = last.exp;
      n.mag.sig    = last.quo[QuoBits-1:1];
      n.mag.sticky = last.quo[0] | sticky;
    end else begin
      n.mag.exp    = last.exp - 1;
      n.mag.sig    = last.quo[QuoBits-2:0];
      n.mag.sticky = sticky;
    end
    div_normalize = n;
  endfunction

  function automatic logic [31:0] round_quotient(input div_state_t last);
    round_quotient = last.special ? last.special_res : fp_pkg::fp_round_pack(div_normalize(last));
  endfunction

  for (genvar s = 0; s <= IterStages; s++) begin : gen_stage
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q[s] <= 1'b0;
      end else if (en_i) begin
        valid_q[s] <= (s == 0) ? valid_i : valid_q[s-1];
      end
    end

    if (s == 0) begin : gen_unpack
      always_ff @(posedge clk_i) begin
        if (en_i && fp_pkg::stage_active(valid_i)) state_q[0] <= unpack_normalize(a_i, b_i);
      end
    end else begin : gen_iterate
      always_ff @(posedge clk_i) begin
        if (en_i && fp_pkg::stage_active(valid_q[s-1])) state_q[s] <= iterate(state_q[s-1], iters_in_stage(s-1));
      end
    end
  end

  logic [31:0] div_res;
  // An if, not a ?: , so that a simulator evaluates the function only when the stage is valid.
  always_comb begin
    div_res = '0;
    if (fp_pkg::stage_active(valid_q[IterStages])) div_res = round_quotient(last_state);
  end

  fp_pipe #(
    .Width(32),
    .Depth(fp_pkg::DivLatency - IterStages - 1)
  ) u_round (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q[IterStages]),
    .data_i (div_res),
    .valid_o,
    .data_o (res_o)
  );

`ifndef SYNTHESIS
  if ($bits(div_state_t) != StateWidth) begin : gen_state_width_check
    $fatal(1, "fp_div: StateWidth %0d is not the width of div_state_t", StateWidth);
  end
`endif

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, and
  // the rounding decision on round_quotient's own normalization. Halfway
  // quotients exist only below the normal range (a normal one would need 25 significant bits).
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q[IterStages] && !last_state.special) begin
      round_kind = fp_pkg::fp_round_kind(div_normalize(last_state));
    end
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover u_cover_b (.clk_i, .valid_i(en_i && valid_i), .bits_i(b_i));
  fp_class_cover u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover u_cover_round (.clk_i, .en_i, .kind_i(round_kind));
`endif

endmodule
