// SPDX-License-Identifier: Apache-2.0
// Pipelined binary32 multiplier: res_o = a_i * b_i.
//
// Stage 1 unpacks and forms the exact 48-bit product of the significands. Stage 2 normalizes it
// (subnormal operands may leave leading zeros) and rounds; fp_round_pack denormalizes results below
// the normal range. The remaining stages balance the unit to fp_pkg::MulLatency.
module fp_mul (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  localparam int unsigned ProdWidth = 2 * (fp_pkg::ManWidth + 1);

  typedef struct packed {
    logic                 special;
    logic [31:0]          special_res;
    logic                 sign;
    fp_pkg::wide_exp_t            exp;        // biased exponent of product bit ProdWidth-2
    logic [ProdWidth-1:0] prod;
  } product_t;

  product_t prod_q;
  logic     valid_q;

  // Each stage is a function of the stage before it, computed only where its register loads or
  // its valid is set, so an idle stage costs a simulator one test of its valid bit.
  function automatic product_t multiply(input logic [31:0] a_bits, input logic [31:0] b_bits);
    fp_pkg::fp_unpacked_t a, b;
    product_t     p;
    a = fp_pkg::fp_unpack(a_bits);
    b = fp_pkg::fp_unpack(b_bits);
    p.sign    = a.sign ^ b.sign;
    p.special = 1'b1;
    if (a.is_nan || b.is_nan || (a.is_inf && b.is_zero) || (a.is_zero && b.is_inf)) begin
      p.special_res = fp_pkg::CanonicalNan;
    end else if (a.is_inf || b.is_inf) begin
      p.special_res = {p.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else if (a.is_zero || b.is_zero) begin
      p.special_res = {p.sign, 31'b0};
    end else begin
      p.special     = 1'b0;
      p.special_res = fp_pkg::PosZero;
    end
    p.exp  = fp_pkg::wide_exp_t'(a.exp) + fp_pkg::wide_exp_t'(b.exp) - fp_pkg::wide_exp_t'(fp_pkg::Bias);
    p.prod = ProdWidth'(a.sig) * ProdWidth'(b.sig);
    multiply = p;
  endfunction

  // The product, normalized into what fp_round_pack rounds.
  function automatic fp_pkg::round_in_t mul_normalize(input product_t p);
    logic [ProdWidth-1:0] norm;
    logic [6:0]           lz;
    fp_pkg::round_in_t n;
    lz   = fp_pkg::fp_lzc64({p.prod, {(64-ProdWidth){1'b0}}});
    norm = p.prod << lz;
    // Bit ProdWidth-2 of the raw product has the weight 2^(exp - Bias); after the shift the
    // leading one sits at ProdWidth-1.
    n.sign       = p.sign;
    n.mag.exp    = p.exp + 1 - fp_pkg::wide_exp_t'(lz);
    n.mag.sig    = norm[ProdWidth-1 -: fp_pkg::RoundSigWidth];
    n.mag.sticky = |norm[ProdWidth-fp_pkg::RoundSigWidth-1:0];
    mul_normalize = n;
  endfunction

  function automatic logic [31:0] normalize_round(input product_t p);
    normalize_round = p.special ? p.special_res : fp_pkg::fp_round_pack(mul_normalize(p));
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= 1'b0;
    end else if (en_i) begin
      valid_q <= valid_i;
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(valid_i)) prod_q <= multiply(a_i, b_i);
  end

  logic [31:0] mul_res;
  // An if, not a ?: , so that a simulator evaluates the function only when the stage is valid.
  always_comb begin
    mul_res = '0;
    if (fp_pkg::stage_active(valid_q)) mul_res = normalize_round(prod_q);
  end

  fp_pipe #(
    .Width(32),
    .Depth(fp_pkg::MulLatency - 1)
  ) u_balance (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(valid_q),
    .data_i (mul_res),
    .valid_o,
    .data_o (res_o)
  );

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, and the rounding
  // decision on normalize_round's own normalization.
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q && !prod_q.special) round_kind = fp_pkg::fp_round_kind(mul_normalize(prod_q));
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover u_cover_b (.clk_i, .valid_i(en_i && valid_i), .bits_i(b_i));
  fp_class_cover u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover u_cover_round (.clk_i, .en_i, .kind_i(round_kind));
`endif

endmodule
