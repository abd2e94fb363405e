// SPDX-License-Identifier: Apache-2.0
// Shared constants, types and the final rounding step of the binary32 operator library.
//
// Latencies are those of the paper's Table 5 (hdl/fp_unit_latencies.svh). Every unit spreads its
// logic over its stages within the depth budget (docs/design.md §11, "The depth budget"), ends
// with the rounding step of hdl/fp_round.sv and balances what is left with registers (fp_pipe),
// so that the number of register stages is exactly the named latency.
package fp_pkg;

`include "fp_unit_latencies.svh"

  // Register stages of the rounding step every unit ends with (hdl/fp_round.sv): the shift that
  // denormalizes, its sticky bits, the increment, the pack.
  localparam int unsigned RoundLatency = 4;

  // A unit's stage computes and loads only while the operation in it is valid (as power-aware RTL
  // gates its registers), so that a simulator skips its logic on bubbles; what a stage holds
  // while invalid is never read. Verilated with +define+EMO_UNGATED_STAGES every stage computes
  // and loads on every enabled cycle instead: the suite checks that both give the same results on
  // the same cycles (docs/design.md §3).
`ifdef EMO_UNGATED_STAGES
  localparam bit GateIdleStages = 1'b0;
`else
  localparam bit GateIdleStages = 1'b1;
`endif

  localparam int unsigned ExpWidth = 8;
  localparam int unsigned ManWidth = 23;
  localparam int unsigned Bias     = 127;
  localparam logic [ExpWidth-1:0] ExpAllOnes = {ExpWidth{1'b1}};  // not '1: Yosys reads that as 1

  localparam logic [31:0] CanonicalNan = 32'h7FC0_0000;
  localparam logic [31:0] PosInf       = 32'h7F80_0000;
  localparam logic [31:0] PosOne       = 32'h3F80_0000;
  localparam logic [31:0] PosZero      = 32'h0000_0000;

  // Exponents of intermediate results before rounding are carried signed and wide enough for the
  // product or quotient of two subnormals (down to about -300) and of two large normals (~ +400).
  localparam int unsigned WideExpWidth = 12;
  typedef logic signed [WideExpWidth-1:0] wide_exp_t;

  // Significand handed to the rounding step: {integer bit, 23 fraction bits, guard bit}.
  localparam int unsigned RoundSigWidth = ManWidth + 2;
  typedef logic [RoundSigWidth-1:0] round_sig_t;

  typedef struct packed {
    logic                sign;
    logic [ExpWidth-1:0] exponent;
    logic [ManWidth-1:0] mantissa;
  } fp32_t;

  // Classification of one operand, with subnormals given exponent 1 and no hidden bit, so that
  // value = sig * 2^(exp - Bias - ManWidth) holds for every finite operand.
  typedef struct packed {
    logic                is_nan;
    logic                is_inf;
    logic                is_zero;
    logic                sign;
    logic [ExpWidth-1:0] exp;
    logic [ManWidth:0]   sig;
  } fp_unpacked_t;

  function automatic fp_unpacked_t fp_unpack(input logic [31:0] bits);
    fp32_t        x;
    fp_unpacked_t u;
    x         = fp32_t'(bits);
    u.sign    = x.sign;
    u.is_nan  = (x.exponent == ExpAllOnes) && (x.mantissa != '0);
    u.is_inf  = (x.exponent == ExpAllOnes) && (x.mantissa == '0);
    u.is_zero = (x.exponent == '0) && (x.mantissa == '0);
    u.exp     = (x.exponent == '0) ? ExpWidth'(1) : x.exponent;
    u.sig     = {x.exponent != '0, x.mantissa};
    fp_unpack = u;
  endfunction

  // What a unit's last stage hands the rounding: the value
  //   (-1)^sign * 2^(exp - Bias) * (sig / 2^(RoundSigWidth-2) + sticky epsilon)
  // i.e. sig[RoundSigWidth-1] has weight 2^(exp - Bias), sig[0] is the guard bit and `sticky`
  // tells whether anything nonzero lies below it. Units hand in a normalized sig (integer bit
  // set) or exp == 1 for a subnormal. hdl/fp_round.sv rounds it; fp_round_kind classifies the
  // same bits for the rounding cover points, so both see one normalization.
  typedef struct packed {
    wide_exp_t  exp;
    round_sig_t sig;
    logic       sticky;
  } round_mag_t;

  typedef struct packed {
    logic       sign;
    round_mag_t mag;
  } round_in_t;

  // An exponent below 1 denormalizes: the bits shifted out join the sticky bit, exp becomes 1.
  function automatic round_mag_t fp_denormalize(input round_mag_t r);
    round_mag_t  d;
    int unsigned shift;
    d = r;
    if (d.exp < 1) begin
      shift    = (1 - int'(d.exp) > int'(RoundSigWidth)) ? RoundSigWidth : int'(1 - int'(d.exp));
      d.sticky = d.sticky | (|(d.sig & ~({RoundSigWidth{1'b1}} << shift)));
      d.sig    = d.sig >> shift;
      d.exp    = 1;
    end
    fp_denormalize = d;
  endfunction

  // What fp_round decides, for the units' rounding cover points (hdl/fp_round_cover.sv).
  typedef struct packed {
    logic valid;     // the rounding step ran (the result was not fixed by the operand classes)
    logic inexact;   // something nonzero lay below the kept bits
    logic tie;       // exactly halfway between two neighbours
    logic up;        // the magnitude was rounded up
    logic overflow;  // rounded past the largest finite, to +-inf
    logic tiny;      // below the normal range before rounding: a subnormal or zero result
  } round_kind_t;

  // What fp_round decides for `in`, as the cover points see it. The sign does not enter the
  // decision: only the magnitude is read.
  function automatic round_kind_t fp_round_kind(input round_in_t in);
    round_mag_t          r;
    round_mag_t          d;
    wide_exp_t           e;
    logic [ManWidth+1:0] rounded;
    round_kind_t         k;
    logic                unused_sign;
    unused_sign = in.sign;
    r          = in.mag;
    k.tiny     = (r.exp < 1) || !r.sig[RoundSigWidth-1];
    d          = fp_denormalize(r);
    e          = d.exp;
    k.valid    = 1'b1;
    k.inexact  = d.sig[0] | d.sticky;
    k.tie      = d.sig[0] & ~d.sticky;
    k.up       = d.sig[0] & (d.sticky | d.sig[1]);
    rounded    = {1'b0, d.sig[RoundSigWidth-1:1]} + (ManWidth+2)'(k.up);
    if (rounded[ManWidth+1]) e = e + 1;
    k.overflow = e >= wide_exp_t'(ExpAllOnes);
    fp_round_kind = k;
  endfunction

  // Number of leading zeros of a 64-bit vector (64 for zero), as a tree: pairs of bits, then
  // pairs of pairs, each node a zero flag and the count of its upper half or, where that is all
  // zero, of its lower half; six levels of two-input nodes (shallow logic, for the stages held
  // to the depth budget). Each level is computed for all its nodes at once: node i of a level of
  // blocks of B bits keeps its zero flag at bit B*i of `z` and its count in the bits from B*i up
  // of `c`, so a level is a few whole-vector operations (a simulator's few instructions, where a
  // node at a time is hundreds), while the gates are those of the tree node by node: the masks
  // and constant shifts are wiring.
  function automatic logic [6:0] fp_lzc64_tree(input logic [63:0] v);
    logic [63:0] z, c, zu, s;
    // Pairs: both bits zero; one leading zero where the upper bit is zero.
    z  = ~v & (~v >> 1) & 64'h5555_5555_5555_5555;
    c  = (~v >> 1) & 64'h5555_5555_5555_5555;
    // Blocks of 4: the upper pair's flag and count (2 bits up) against the lower pair's.
    zu = (z >> 2) & 64'h1111_1111_1111_1111;
    s  = zu | (zu << 1);
    c  = ((zu << 1) | (c & 64'h1111_1111_1111_1111)) & s | ((c >> 2) & 64'h1111_1111_1111_1111) & ~s;
    z  = zu & z;
    // Blocks of 8.
    zu = (z >> 4) & 64'h0101_0101_0101_0101;
    s  = zu | (zu << 1) | (zu << 2);
    c  = ((zu << 2) | (c & 64'h0303_0303_0303_0303)) & s | ((c >> 4) & 64'h0303_0303_0303_0303) & ~s;
    z  = zu & z;
    // Blocks of 16.
    zu = (z >> 8) & 64'h0001_0001_0001_0001;
    s  = zu | (zu << 1) | (zu << 2) | (zu << 3);
    c  = ((zu << 3) | (c & 64'h0007_0007_0007_0007)) & s | ((c >> 8) & 64'h0007_0007_0007_0007) & ~s;
    z  = zu & z;
    // Blocks of 32.
    zu = (z >> 16) & 64'h0000_0001_0000_0001;
    s  = zu | (zu << 1) | (zu << 2) | (zu << 3) | (zu << 4);
    c  = ((zu << 4) | (c & 64'h0000_000F_0000_000F)) & s | ((c >> 16) & 64'h0000_000F_0000_000F) & ~s;
    z  = zu & z;
    // The whole vector.
    zu = (z >> 32) & 64'h1;
    s  = zu | (zu << 1) | (zu << 2) | (zu << 3) | (zu << 4) | (zu << 5);
    c  = ((zu << 5) | (c & 64'h1F)) & s | ((c >> 32) & 64'h1F) & ~s;
    z  = zu & z;
    fp_lzc64_tree = z[0] ? 7'd64 : {1'b0, c[5:0]};
  endfunction

  // Whether a stage whose operation is `valid` computes and loads this cycle.
  function automatic logic stage_active(logic valid);
    stage_active = valid || !GateIdleStages;
  endfunction

endpackage
