// SPDX-License-Identifier: Apache-2.0
// Pipelined binary32 multiplier: res_o = a_i * b_i.
//
// Each stage holds no more logic than the depth budget (docs/design.md §11, "The depth budget"):
//   stage 1  unpack both operands
//   stage 2  the exact 48-bit product of the significands (a DSP block between two registers),
//            the result the operand classes fix, the product's exponent
//   stage 3  the product's leading zeros (subnormal operands may leave some)
//   stage 4  the normalizing shift's multiple of 8
//   stage 5  the rest of it, and the bits below the guard bit into the sticky bit: what fp_round
//            rounds
// then fp_round's stages, and registers that balance the unit to Latency (fp_pkg::MulLatency
// unless an instance takes some of the balance stages for logic of its own).
module fp_mul #(
  parameter int unsigned Latency = fp_pkg::MulLatency
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  input  logic [31:0] b_i,
  output logic        valid_o,
  output logic [31:0] res_o
);

  localparam int unsigned ProdWidth   = 2 * (fp_pkg::ManWidth + 1);
  localparam int unsigned OwnStages   = 5;
  localparam int unsigned BalanceRegs = Latency - OwnStages - fp_pkg::RoundLatency;

  typedef struct packed {
    fp_pkg::fp_unpacked_t a;
    fp_pkg::fp_unpacked_t b;
  } operands_t;

  typedef struct packed {
    logic                 special;
    logic [31:0]          special_res;
    logic                 sign;
    fp_pkg::wide_exp_t    exp;        // biased exponent of product bit ProdWidth-2
    logic [ProdWidth-1:0] prod;
  } product_t;

  typedef struct packed {
    product_t   p;
    logic [6:0] lz;
  } counted_t;

  typedef struct packed {
    logic                 special;
    logic [31:0]          special_res;
    logic                 sign;
    fp_pkg::wide_exp_t    exp;        // biased exponent of norm's leading bit, once shifted
    logic [ProdWidth-1:0] norm;       // shifted by the multiple of 8 ...
    logic [2:0]           shift_rest; // ... and this still to shift
  } normalized_t;

  typedef struct packed {
    logic              special;
    logic [31:0]       special_res;
    fp_pkg::round_in_t r;
  } to_round_t;

  operands_t   operands_q;
  product_t    product_q;
  counted_t    counted_q;
  normalized_t normalized_q;
  to_round_t   to_round_q;
  logic [OwnStages-1:0] valid_q;

  // Each stage is a function of the stage before it, computed only where its register loads or
  // its valid is set, so an idle stage costs a simulator one test of its valid bit.
  function automatic operands_t unpack(input logic [31:0] a_bits, input logic [31:0] b_bits);
    operands_t o;
    o.a    = fp_pkg::fp_unpack(a_bits);
    o.b    = fp_pkg::fp_unpack(b_bits);
    unpack = o;
  endfunction

  function automatic product_t multiply(input operands_t o);
    product_t p;
    p.sign    = o.a.sign ^ o.b.sign;
    p.special = 1'b1;
    if (o.a.is_nan || o.b.is_nan || (o.a.is_inf && o.b.is_zero) || (o.a.is_zero && o.b.is_inf)) begin
      p.special_res = fp_pkg::CanonicalNan;
    end else if (o.a.is_inf || o.b.is_inf) begin
      p.special_res = {p.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else if (o.a.is_zero || o.b.is_zero) begin
      p.special_res = {p.sign, 31'b0};
    end else begin
      p.special     = 1'b0;
      p.special_res = fp_pkg::PosZero;
    end
    p.exp = fp_pkg::wide_exp_t'(o.a.exp) + fp_pkg::wide_exp_t'(o.b.exp)
          - fp_pkg::wide_exp_t'(fp_pkg::Bias);
    p.prod   = ProdWidth'(o.a.sig) * ProdWidth'(o.b.sig);
    multiply = p;
  endfunction

  function automatic counted_t count(input product_t p);
    counted_t cnt;
    cnt.p   = p;
    cnt.lz  = fp_pkg::fp_lzc64_tree({p.prod, {(64-ProdWidth){1'b0}}});
    count = cnt;
  endfunction

  function automatic normalized_t normalize(input counted_t cnt);
    normalized_t n;
    n.special     = cnt.p.special;
    n.special_res = cnt.p.special_res;
    n.sign        = cnt.p.sign;
    // Bit ProdWidth-2 of the raw product has the weight 2^(exp - Bias); after the shift the
    // leading one sits at ProdWidth-1.
    n.exp         = cnt.p.exp + 1 - fp_pkg::wide_exp_t'(cnt.lz);
    n.norm        = cnt.p.prod << {cnt.lz[5:3], 3'b000};
    n.shift_rest  = cnt.lz[2:0];
    normalize     = n;
  endfunction

  function automatic to_round_t to_round(input normalized_t n);
    to_round_t            t;
    logic [ProdWidth-1:0] norm;
    norm           = n.norm << n.shift_rest;
    t.special      = n.special;
    t.special_res  = n.special_res;
    t.r.sign       = n.sign;
    t.r.mag.exp    = n.exp;
    t.r.mag.sig    = norm[ProdWidth-1 -: fp_pkg::RoundSigWidth];
    t.r.mag.sticky = |norm[ProdWidth-fp_pkg::RoundSigWidth-1:0];
    to_round       = t;
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (en_i) begin
      valid_q <= {valid_q[OwnStages-2:0], valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(valid_i)) operands_q <= unpack(a_i, b_i);
    if (en_i && fp_pkg::stage_active(valid_q[0])) product_q <= multiply(operands_q);
    if (en_i && fp_pkg::stage_active(valid_q[1])) counted_q <= count(product_q);
    if (en_i && fp_pkg::stage_active(valid_q[2])) normalized_q <= normalize(counted_q);
    if (en_i && fp_pkg::stage_active(valid_q[3])) to_round_q <= to_round(normalized_q);
  end

  logic        rounded_valid;
  logic [31:0] rounded;

  fp_round u_round (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i      (valid_q[OwnStages-1]),
    .special_i    (to_round_q.special),
    .special_res_i(to_round_q.special_res),
    .round_in_i   (to_round_q.r),
    .valid_o      (rounded_valid),
    .res_o        (rounded)
  );

  fp_pipe #(
    .Width(32),
    .Depth(BalanceRegs)
  ) u_balance (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i(rounded_valid),
    .data_i (rounded),
    .valid_o,
    .data_o (res_o)
  );

`ifndef SYNTHESIS
  if (Latency < OwnStages + fp_pkg::RoundLatency) begin : gen_latency_check
    $fatal(1, "fp_mul: Latency %0d is shorter than its logic stages", Latency);
  end
`endif

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, and the rounding
  // decision on what fp_round rounds.
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q[OwnStages-1] && !to_round_q.special) round_kind = fp_pkg::fp_round_kind(to_round_q.r);
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover u_cover_b (.clk_i, .valid_i(en_i && valid_i), .bits_i(b_i));
  fp_class_cover u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover u_cover_round (.clk_i, .en_i, .kind_i(round_kind));
`endif

endmodule
