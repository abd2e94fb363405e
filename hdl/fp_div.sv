// SPDX-License-Identifier: Apache-2.0
// Pipelined binary32 divider: res_o = a_i / b_i.
//
// Radix-2 digit recurrence after normalizing subnormal operands to significands in [1, 2):
// QuoBits quotient bits (the quotient lies in (1/2, 2), so one integer bit, 23 fraction bits, a
// guard bit and one spare for the (1/2, 1) case), the final remainder exact, so "remainder != 0"
// is the sticky bit. The recurrence is the restoring one (HardFloat's) computed in non-restoring
// form: where the restoring divider keeps rem and tests rem - d, this one keeps n = rem - d,
// whose sign is the quotient bit and whose next value is 2n - d or 2n + d, one add or subtract a
// bit, where the restoring step needs a subtract and a select (docs/design.md §11, "The depth
// budget"). Each stage holds no more logic than the budget:
//   stage 1  unpack both operands
//   stage 2  the result the operand classes fix, both significands' leading zeros, the exponent
//   stage 3  both significands normalized, the exponent corrected for them, the first trial
//            difference (the normalized dividend less the divisor)
//   stages 4 to 3+IterStages  the recurrence, 4 or 5 quotient bits a stage
//   next     the last remainder into the sticky bit, the quotient normalized: what fp_round rounds
// then fp_round's stages, which end the unit at fp_pkg::DivLatency.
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

  localparam int unsigned SigWidth    = fp_pkg::ManWidth + 1;
  localparam int unsigned QuoBits     = SigWidth + 2;
  localparam int unsigned LzWidth     = $clog2(SigWidth);
  localparam int unsigned PreStages   = 3;                    // unpack, count, normalize
  localparam int unsigned IterStages  = fp_pkg::DivLatency - PreStages - 1 - fp_pkg::RoundLatency;
  localparam int unsigned BaseSteps   = QuoBits / IterStages;
  localparam int unsigned ExtraSteps  = QuoBits % IterStages;  // the last stages do one more
  // n = rem - d lies in [-d, d) with d < 2^SigWidth; 2n one bit more, and a sign bit.
  localparam int unsigned RemWidth    = SigWidth + 3;

  typedef struct packed {
    fp_pkg::fp_unpacked_t a;
    fp_pkg::fp_unpacked_t b;
  } operands_t;

  typedef struct packed {
    logic                special;
    logic [31:0]         special_res;
    logic                sign;
    fp_pkg::wide_exp_t   exp;        // a.exp - b.exp + Bias, before normalization
    logic [SigWidth-1:0] sig_a;
    logic [SigWidth-1:0] sig_b;
    logic [LzWidth-1:0]  lz_a;
    logic [LzWidth-1:0]  lz_b;
  } counted_t;

  typedef struct packed {
    logic                special;
    logic [31:0]         special_res;
    logic                sign;
    fp_pkg::wide_exp_t   exp;        // biased exponent of quotient bit QuoBits-1
    logic [SigWidth-1:0] divisor;
    logic [RemWidth-1:0] n;          // rem - divisor (signed)
    logic [QuoBits-1:0]  quo;
  } div_state_t;

  typedef struct packed {
    logic              special;
    logic [31:0]       special_res;
    fp_pkg::round_in_t r;
  } to_round_t;

  function automatic int unsigned steps_in_stage(int unsigned stage);
    steps_in_stage = BaseSteps + ((stage >= IterStages - ExtraSteps) ? 1 : 0);
  endfunction

  // One state per stage, as a packed array of plain vectors: Yosys drops the dimension of an
  // array of a struct type (docs/design.md §11).
  localparam int unsigned StateWidth = 1 + 32 + 1 + fp_pkg::WideExpWidth + SigWidth + RemWidth
                                     + QuoBits;
  operands_t                           operands_q;
  counted_t                            counted_q;
  logic [IterStages:0][StateWidth-1:0] state_q;     // [0]: normalized, [s]: after stage s
  to_round_t                           to_round_q;
  logic [PreStages+IterStages:0]       valid_q;

  // Each stage is a function of the stage before it, computed only where its register loads or
  // its valid is set, so an idle stage costs a simulator one test of its valid bit.
  function automatic operands_t unpack(input logic [31:0] a_bits, input logic [31:0] b_bits);
    operands_t o;
    o.a    = fp_pkg::fp_unpack(a_bits);
    o.b    = fp_pkg::fp_unpack(b_bits);
    unpack = o;
  endfunction

  function automatic counted_t count(input operands_t o);
    counted_t   cnt;
    logic [6:0] lz_a, lz_b;
    cnt.sign    = o.a.sign ^ o.b.sign;
    cnt.special = 1'b1;
    if (o.a.is_nan || o.b.is_nan || (o.a.is_zero && o.b.is_zero) || (o.a.is_inf && o.b.is_inf)) begin
      cnt.special_res = fp_pkg::CanonicalNan;
    end else if (o.a.is_inf || o.b.is_zero) begin
      cnt.special_res = {cnt.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else if (o.a.is_zero || o.b.is_inf) begin
      cnt.special_res = {cnt.sign, 31'b0};
    end else begin
      cnt.special     = 1'b0;
      cnt.special_res = fp_pkg::PosZero;
    end
    // A nonzero significand has fewer than SigWidth leading zeros; a zero one is special.
    lz_a    = fp_pkg::fp_lzc64_tree({o.a.sig, {(64-SigWidth){1'b0}}});
    lz_b    = fp_pkg::fp_lzc64_tree({o.b.sig, {(64-SigWidth){1'b0}}});
    cnt.lz_a  = lz_a[LzWidth-1:0];
    cnt.lz_b  = lz_b[LzWidth-1:0];
    cnt.exp   = fp_pkg::wide_exp_t'(o.a.exp) - fp_pkg::wide_exp_t'(o.b.exp)
            + fp_pkg::wide_exp_t'(fp_pkg::Bias);
    cnt.sig_a = o.a.sig;
    cnt.sig_b = o.b.sig;
    count     = cnt;
  endfunction

  function automatic div_state_t normalize(input counted_t cnt);
    div_state_t          st;
    logic [SigWidth-1:0] sig_a, sig_b;
    sig_a          = cnt.sig_a << cnt.lz_a;
    sig_b          = cnt.sig_b << cnt.lz_b;
    st.special     = cnt.special;
    st.special_res = cnt.special_res;
    st.sign        = cnt.sign;
    st.exp         = cnt.exp - fp_pkg::wide_exp_t'(cnt.lz_a) + fp_pkg::wide_exp_t'(cnt.lz_b);
    st.divisor     = sig_b;
    st.n           = RemWidth'(sig_a) - RemWidth'(sig_b);
    st.quo         = '0;
    normalize      = st;
  endfunction

  function automatic div_state_t iterate(input div_state_t prev, input int unsigned steps);
    div_state_t          st;
    logic [RemWidth-1:0] d;
    logic                q;
    st = prev;
    d  = RemWidth'(st.divisor);
    for (int unsigned i = 0; i < steps; i++) begin
      q      = !st.n[RemWidth-1];
      st.quo = {st.quo[QuoBits-2:0], q};
      // 2n - d where the bit is 1, 2n + d where it is 0: one adder, d inverted by the bit.
      st.n   = {st.n[RemWidth-2:0], 1'b0} + (d ^ {RemWidth{q}}) + RemWidth'(q);
    end
    iterate = st;
  endfunction

  // The quotient, normalized into what fp_round rounds: the remainder after the last bit is
  // n + divisor, exact, so "it is not zero" is the sticky bit.
  function automatic to_round_t to_round(input div_state_t last);
    to_round_t t;
    logic      sticky;
    sticky        = (last.n + RemWidth'(last.divisor)) != '0;
    t.special     = last.special;
    t.special_res = last.special_res;
    t.r.sign      = last.sign;
    if (last.quo[QuoBits-1]) begin
      t.r.mag.exp    = last.exp;
      t.r.mag.sig    = last.quo[QuoBits-1:1];
      t.r.mag.sticky = last.quo[0] | sticky;
    end else begin
      t.r.mag.exp    = last.exp - 1;
      t.r.mag.sig    = last.quo[QuoBits-2:0];
      t.r.mag.sticky = sticky;
    end
    to_round = t;
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      valid_q <= '0;
    end else if (en_i) begin
      valid_q <= {valid_q[PreStages+IterStages-1:0], valid_i};
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(valid_i)) operands_q <= unpack(a_i, b_i);
    if (en_i && fp_pkg::stage_active(valid_q[0])) counted_q <= count(operands_q);
    if (en_i && fp_pkg::stage_active(valid_q[1])) state_q[0] <= normalize(counted_q);
  end

  for (genvar s = 1; s <= IterStages; s++) begin : gen_iterate
    always_ff @(posedge clk_i) begin
      if (en_i && fp_pkg::stage_active(valid_q[PreStages+s-2])) begin
        state_q[s] <= iterate(state_q[s-1], steps_in_stage(s-1));
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(valid_q[PreStages+IterStages-1])) begin
      to_round_q <= to_round(state_q[IterStages]);
    end
  end

  fp_round u_round (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i      (valid_q[PreStages+IterStages]),
    .special_i    (to_round_q.special),
    .special_res_i(to_round_q.special_res),
    .round_in_i   (to_round_q.r),
    .valid_o,
    .res_o
  );

`ifndef SYNTHESIS
  if ($bits(div_state_t) != StateWidth) begin : gen_state_width_check
    $fatal(1, "fp_div: StateWidth %0d is not the width of div_state_t", StateWidth);
  end
  if (fp_pkg::DivLatency != PreStages + IterStages + 1 + fp_pkg::RoundLatency) begin : gen_latency_check
    $fatal(1, "fp_div: its stages do not add up to fp_pkg::DivLatency");
  end
`endif

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, and
  // the rounding decision on what fp_round rounds. Halfway
  // quotients exist only below the normal range (a normal one would need 25 significant bits).
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q[PreStages+IterStages] && !to_round_q.special) begin
      round_kind = fp_pkg::fp_round_kind(to_round_q.r);
    end
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover u_cover_b (.clk_i, .valid_i(en_i && valid_i), .bits_i(b_i));
  fp_class_cover u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover u_cover_round (.clk_i, .en_i, .kind_i(round_kind));
`endif

endmodule
