// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// Pipelined binary32 adder/subtracter: res_o = a_i + b_i, or a_i - b_i when sub_i.
//
// The smaller operand is aligned keeping guard, round and a jammed sticky bit (three bits below
// the significand are enough for a correctly rounded sum, as in HardFloat and cvfpu). Each stage
// holds no more logic than the depth budget (docs/design.md §11, "The depth budget"):
//   stage 1  unpack both operands (the subtrahend's sign flipped)
//   stage 2  the result the operand classes fix, which operand is larger, both exponent differences
//   stage 3  the operands ordered by magnitude, the alignment distance
//   stage 4  the alignment shift and the bits it drops
//   stage 5  the sum or difference
//   stage 6  its leading zeros, whether it is zero
//   stage 7  the normalizing shift, no further than the subnormal exponent, and the exponent
//   stage 8  the shift
//   stage 9  the bits below the guard bit into the sticky bit, an exact zero's sign
// then fp_round's stages, and a register that balances the unit to fp_pkg::AddSubLatency.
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

  localparam int unsigned ExtraBits   = 3;                   // guard, round, sticky
  localparam int unsigned AlignWidth  = fp_pkg::ManWidth + 1 + ExtraBits;
  localparam int unsigned DistWidth   = $clog2(AlignWidth);
  localparam int unsigned OwnStages   = 9;
  localparam int unsigned BalanceRegs = fp_pkg::AddSubLatency - OwnStages - fp_pkg::RoundLatency;

  typedef struct packed {
    fp_pkg::fp_unpacked_t a;
    fp_pkg::fp_unpacked_t b;         // its sign flipped for a subtraction
  } operands_t;

  // What the stages after the classes carry: the fixed result, if any.
  typedef struct packed {
    logic        special;
    logic [31:0] special_res;
  } fixed_t;

  typedef struct packed {
    fixed_t                      f;
    operands_t                   o;
    logic                        a_larger;
    logic [fp_pkg::ExpWidth-1:0] dist_ab;      // a.exp - b.exp where a is the larger ...
    logic [fp_pkg::ExpWidth-1:0] dist_ba;      // ... b.exp - a.exp where b is
  } compared_t;

  typedef struct packed {
    fixed_t                      f;
    logic                        sign_big;
    logic                        eff_sub;
    logic [fp_pkg::ExpWidth-1:0] exp_big;
    logic [AlignWidth-1:0]       sig_big;
    logic [AlignWidth-1:0]       sig_small;    // not yet aligned
    logic [DistWidth-1:0]        distance;
    logic                        beyond;          // aligned past every kept bit
  } ordered_t;

  typedef struct packed {
    fixed_t                      f;
    logic                        sign_big;
    logic                        eff_sub;
    logic [fp_pkg::ExpWidth-1:0] exp_big;
    logic [AlignWidth-1:0]       sig_big;
    logic [AlignWidth-1:0]       sig_small;    // aligned, its dropped bits not yet jammed
    logic                        dropped;      // a nonzero bit was shifted out
  } aligned_t;

  typedef struct packed {
    fixed_t                      f;
    logic                        sign_big;
    logic                        eff_sub;
    logic [fp_pkg::ExpWidth-1:0] exp_big;
    logic [AlignWidth:0]         sum;          // one carry bit above the aligned width
  } summed_t;

  typedef struct packed {
    summed_t    s;
    logic [6:0] lz;
    logic       zero;
  } counted_t;

  typedef struct packed {
    summed_t              s;
    logic                 zero;
    logic [DistWidth-1:0] shift;               // left shift where the sum carries no bit out
    fp_pkg::wide_exp_t    exp;                 // the exponent after normalization
  } planned_t;

  typedef struct packed {
    fixed_t                f;
    logic                  sign_big;
    logic                  eff_sub;
    logic                  zero;
    fp_pkg::wide_exp_t     exp;
    logic [AlignWidth-1:0] norm;               // the carry bit is clear after normalization
  } normalized_t;

  typedef struct packed {
    fixed_t            f;
    fp_pkg::round_in_t r;
  } to_round_t;

  operands_t   operands_q;
  compared_t   compared_q;
  ordered_t    ordered_q;
  aligned_t    aligned_q;
  summed_t     summed_q;
  counted_t    counted_q;
  planned_t    planned_q;
  normalized_t normalized_q;
  to_round_t   to_round_q;
  logic [OwnStages-1:0] valid_q;

  // Each stage is a function of the stage before it, computed only where its register loads or
  // its valid is set, so an idle stage costs a simulator one test of its valid bit.
  function automatic operands_t unpack(input logic [31:0] a_bits, input logic [31:0] b_bits,
                                       input logic sub);
    operands_t o;
    o.a      = fp_pkg::fp_unpack(a_bits);
    o.b      = fp_pkg::fp_unpack(b_bits);
    o.b.sign = o.b.sign ^ sub;
    unpack   = o;
  endfunction

  function automatic compared_t compare(input operands_t o);
    compared_t cmp;
    cmp.o             = o;
    cmp.f.special     = 1'b0;
    cmp.f.special_res = fp_pkg::PosZero;
    if (o.a.is_nan || o.b.is_nan || (o.a.is_inf && o.b.is_inf && (o.a.sign != o.b.sign))) begin
      cmp.f.special     = 1'b1;
      cmp.f.special_res = fp_pkg::CanonicalNan;
    end else if (o.a.is_inf) begin
      cmp.f.special     = 1'b1;
      cmp.f.special_res = {o.a.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end else if (o.b.is_inf) begin
      cmp.f.special     = 1'b1;
      cmp.f.special_res = {o.b.sign, fp_pkg::ExpAllOnes, {fp_pkg::ManWidth{1'b0}}};
    end
    cmp.a_larger = {o.a.exp, o.a.sig} >= {o.b.exp, o.b.sig};
    cmp.dist_ab  = o.a.exp - o.b.exp;
    cmp.dist_ba  = o.b.exp - o.a.exp;
    compare    = cmp;
  endfunction

  function automatic ordered_t order(input compared_t cmp);
    ordered_t                    r;
    logic [fp_pkg::ExpWidth-1:0] distance;
    distance    = cmp.a_larger ? cmp.dist_ab : cmp.dist_ba;
    r.f         = cmp.f;
    r.sign_big  = cmp.a_larger ? cmp.o.a.sign : cmp.o.b.sign;
    r.eff_sub   = cmp.o.a.sign != cmp.o.b.sign;
    r.exp_big   = cmp.a_larger ? cmp.o.a.exp : cmp.o.b.exp;
    r.sig_big   = {cmp.a_larger ? cmp.o.a.sig : cmp.o.b.sig, {ExtraBits{1'b0}}};
    r.sig_small = {cmp.a_larger ? cmp.o.b.sig : cmp.o.a.sig, {ExtraBits{1'b0}}};
    r.beyond    = distance >= fp_pkg::ExpWidth'(AlignWidth);
    r.distance  = distance[DistWidth-1:0];
    order       = r;
  endfunction

  function automatic aligned_t align(input ordered_t r);
    aligned_t              al;
    logic [AlignWidth-1:0] dropped;
    al.f        = r.f;
    al.sign_big = r.sign_big;
    al.eff_sub  = r.eff_sub;
    al.exp_big  = r.exp_big;
    al.sig_big  = r.sig_big;
    al.sig_small = r.beyond ? '0 : r.sig_small >> r.distance;
    // Each bit below the distance is dropped: a mask of ones below it (as in fp_round's
    // dropped_bits), then one OR of them all (a reduction, which synthesis builds as a tree).
    dropped = r.sig_small & (r.beyond ? '1 : ~({AlignWidth{1'b1}} << r.distance));
    al.dropped = |dropped;
    align = al;
  endfunction

  // The smaller operand as the sum sees it: the dropped bits jammed into its lowest bit.
  function automatic logic [AlignWidth-1:0] jammed_small(input aligned_t al);
    jammed_small = al.sig_small | AlignWidth'(al.dropped);
  endfunction

  function automatic summed_t add(input aligned_t al);
    summed_t s;
    s.f        = al.f;
    s.sign_big = al.sign_big;
    s.eff_sub  = al.eff_sub;
    s.exp_big  = al.exp_big;
    s.sum      = al.eff_sub ? {1'b0, al.sig_big} - {1'b0, jammed_small(al)}
                            : {1'b0, al.sig_big} + {1'b0, jammed_small(al)};
    add        = s;
  endfunction

  function automatic counted_t count(input summed_t s);
    counted_t cnt;
    cnt.s    = s;
    cnt.lz   = fp_pkg::fp_lzc64_tree({s.sum[AlignWidth-1:0], {(64-AlignWidth){1'b0}}});
    cnt.zero = s.sum == '0;
    count  = cnt;
  endfunction

  function automatic planned_t plan(input counted_t cnt);
    planned_t                    p;
    logic [fp_pkg::ExpWidth-1:0] room;   // how beyond the exponent may fall: to the subnormal one
    room    = cnt.s.exp_big - 1'b1;
    p.s     = cnt.s;
    p.zero  = cnt.zero;
    // Normalize no further than the subnormal exponent: such a sum is exact. The leading-zero
    // count is at most AlignWidth, so the shift fits DistWidth bits.
    p.shift = (fp_pkg::ExpWidth'(cnt.lz) < room) ? DistWidth'(cnt.lz) : DistWidth'(room);
    p.exp   = cnt.s.sum[AlignWidth] ? fp_pkg::wide_exp_t'(cnt.s.exp_big) + 1
                                  : fp_pkg::wide_exp_t'(cnt.s.exp_big) - fp_pkg::wide_exp_t'(p.shift);
    plan    = p;
  endfunction

  function automatic normalized_t normalize(input planned_t p);
    normalized_t n;
    n.f        = p.s.f;
    n.sign_big = p.s.sign_big;
    n.eff_sub  = p.s.eff_sub;
    n.zero     = p.zero;
    n.exp      = p.exp;
    // A carry out shifts right, its lowest bit jammed; else the shift left loses no bit.
    n.norm     = p.s.sum[AlignWidth] ? p.s.sum[AlignWidth:1] | AlignWidth'(p.s.sum[0])
                                     : p.s.sum[AlignWidth-1:0] << p.shift;
    normalize  = n;
  endfunction

  function automatic to_round_t to_round(input normalized_t n);
    to_round_t t;
    t.f = n.f;
    if (!n.f.special && n.zero) begin
      // An exact zero is +0 in round-to-nearest, unless both operands were -0.
      t.f.special     = 1'b1;
      t.f.special_res = {n.sign_big & ~n.eff_sub, 31'b0};
    end
    t.r.sign       = n.sign_big;
    t.r.mag.exp    = n.exp;
    t.r.mag.sig    = n.norm[AlignWidth-1:ExtraBits-1];
    t.r.mag.sticky = |n.norm[ExtraBits-2:0];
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
    if (en_i && fp_pkg::stage_active(valid_i)) operands_q <= unpack(a_i, b_i, sub_i);
    if (en_i && fp_pkg::stage_active(valid_q[0])) compared_q <= compare(operands_q);
    if (en_i && fp_pkg::stage_active(valid_q[1])) ordered_q <= order(compared_q);
    if (en_i && fp_pkg::stage_active(valid_q[2])) aligned_q <= align(ordered_q);
    if (en_i && fp_pkg::stage_active(valid_q[3])) summed_q <= add(aligned_q);
    if (en_i && fp_pkg::stage_active(valid_q[4])) counted_q <= count(summed_q);
    if (en_i && fp_pkg::stage_active(valid_q[5])) planned_q <= plan(counted_q);
    if (en_i && fp_pkg::stage_active(valid_q[6])) normalized_q <= normalize(planned_q);
    if (en_i && fp_pkg::stage_active(valid_q[7])) to_round_q <= to_round(normalized_q);
  end

  logic        rounded_valid;
  logic [31:0] rounded;

  fp_round u_round (
    .clk_i,
    .rst_ni,
    .en_i,
    .valid_i      (valid_q[OwnStages-1]),
    .special_i    (to_round_q.f.special),
    .special_res_i(to_round_q.f.special_res),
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

`ifdef EMO_COVER_UNITS
  // Cover points only (verilated for coverage): the operand and result classes, and the rounding
  // decision on what fp_round rounds.
  fp_pkg::round_kind_t round_kind;
  always_comb begin
    round_kind = '0;
    if (valid_q[OwnStages-1] && !to_round_q.f.special) round_kind = fp_pkg::fp_round_kind(to_round_q.r);
  end

  fp_class_cover u_cover_a (.clk_i, .valid_i(en_i && valid_i), .bits_i(a_i));
  fp_class_cover u_cover_b (.clk_i, .valid_i(en_i && valid_i), .bits_i(b_i));
  fp_class_cover u_cover_res (.clk_i, .valid_i(en_i && valid_o), .bits_i(res_o));
  fp_round_cover #(.TinyInexact(1'b0)) u_cover_round (.clk_i, .en_i, .kind_i(round_kind));

  // Cancellation: an effective subtraction of close operands, whose sum normalizes beyond left.
  `EMO_COVER(EffectiveSubtraction, en_i && valid_q[3] && !aligned_q.f.special &&
                                   aligned_q.eff_sub)
  `EMO_COVER(ExactCancellation, en_i && valid_q[3] && !aligned_q.f.special &&
                                aligned_q.eff_sub && aligned_q.sig_big == jammed_small(aligned_q))
`endif

endmodule
