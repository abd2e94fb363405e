// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// The emotion operator: contributions in, emotions out (docs/design.md §3). es_o leaves with
// valid_o (the paper's new_es) and the emotion's tag emo_pkg::OperatorLatency (131) enabled cycles
// after the contribution marked last_i.
//
// The interleaved accumulator keeps its 14 lane sums inside the adder's own pipeline: the adder
// runs every enabled cycle, and what leaves it re-enters at once, AddSubLatency cycles after it
// entered, to meet the next contribution of the same lane (lane = enabled cycle mod 14). A
// contribution marked first_i is added to -0.0 instead of its lane's old sum; a cycle with no
// contribution adds -0.0, which leaves every sum bit for bit unchanged.
module emo_operator #(
  parameter int unsigned TagW = 16
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic            en_i,
  input  logic            valid_i,
  input  logic            first_i,
  input  logic            last_i,
  input  logic [TagW-1:0] tag_i,
  input  logic [31:0]     a_i,
  input  logic [31:0]     x0_i,
  input  logic [31:0]     dx_i,
  input  logic [31:0]     y0_i,
  input  logic [31:0]     dy_i,
  input  logic [31:0]     w_i,
  output logic            valid_o,
  output logic [31:0]     es_o,
  output logic [TagW-1:0] tag_o
);
  /* verilator no_inline_module */

  typedef struct packed {
    logic            first;
    logic            last;
    logic [TagW-1:0] tag;
  } marks_t;

  logic        c_valid;
  logic [31:0] c;
  marks_t      marks_in, marks_at_j;

  emo_contribution u_contribution (
    .clk_i, .rst_ni, .en_i,
    .valid_i, .a_i, .x0_i, .dx_i, .y0_i, .dy_i, .w_i,
    .valid_o(c_valid),
    .c_o    (c)
  );

  always_comb begin
    marks_in.first = first_i;
    marks_in.last  = last_i;
    marks_in.tag   = tag_i;
  end

  fp_pipe #(
    .Width     ($bits(marks_in)),
    .Depth     (emo_pkg::ContributionLatency),
    .CarryValid(1'b0)
  ) u_marks_delay (
    .clk_i, .rst_ni, .en_i,
    .valid_i(1'b0),
    .data_i (marks_in),
    .valid_o(),
    .data_o (marks_at_j)
  );

  logic [31:0] lane_sum;      // the sum leaving the adder: this cycle's lane
  logic [31:0] acc_a, acc_b;

  always_comb begin
    acc_a = (c_valid && marks_at_j.first) ? emo_pkg::FpNegZero : lane_sum;
    acc_b = c_valid ? c : emo_pkg::FpNegZero;
  end

  fp_addsub u_accumulator (
    .clk_i, .rst_ni, .en_i,
    .valid_i(1'b1),
    .sub_i  (1'b0),
    .a_i    (acc_a),
    .b_i    (acc_b),
    .valid_o(),
    .res_o  (lane_sum)
  );

  // The tag rides beside the sum it names; valid marks the sum of a completed emotion.
  fp_pipe #(.Width(TagW), .Depth(fp_pkg::AddSubLatency)) u_result_marks (
    .clk_i, .rst_ni, .en_i,
    .valid_i(c_valid && marks_at_j.last),
    .data_i (marks_at_j.tag),
    .valid_o,
    .data_o (tag_o)
  );

  assign es_o = lane_sum;

  // Observation only, for waveforms: the input lane whose sum leaves the adder this cycle, and
  // the latest sum of every lane. Nothing reads them, so synthesis removes them. A contribution
  // sampled at enabled edge k (lane k mod 14) has its sum on lane_sum right after edge k + 130,
  // so the counter starts OperatorLatency mod Lanes behind.
  localparam int unsigned LaneWidth = $clog2(emo_pkg::Lanes);
  localparam int unsigned LaneAtReset = (emo_pkg::Lanes - emo_pkg::OperatorLatency % emo_pkg::Lanes) % emo_pkg::Lanes;

  logic [LaneWidth-1:0] lane_q;
  logic [31:0]          lane_sums_q [emo_pkg::Lanes];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      lane_q <= LaneWidth'(LaneAtReset);
    end else if (en_i) begin
      lane_q <= (lane_q == LaneWidth'(emo_pkg::Lanes - 1)) ? '0 : lane_q + 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) lane_sums_q[lane_q] <= lane_sum;
  end

  // The contract the interleaved accumulator relies on (the lane placement, docs/design.md §5):
  // each lane holds one emotion at a time. A first contribution finds its lane free (otherwise
  // the unfinished emotion's sum would be dropped), and any other continues the emotion open in
  // its lane (otherwise it would be added to a stale sum). in_lane_q is the input's lane, the
  // enabled-cycle count mod Lanes; lane_open_q marks the lanes with an emotion begun and not
  // ended. Only the assertions and emo_processor's bound cover points read them: a synthesis
  // read (SYNTHESIS) does not see them.
`ifndef SYNTHESIS
  logic [LaneWidth-1:0]      in_lane_q;
  logic [emo_pkg::Lanes-1:0] lane_open_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      in_lane_q   <= '0;
      lane_open_q <= '0;
    end else if (en_i) begin
      in_lane_q <= (in_lane_q == LaneWidth'(emo_pkg::Lanes - 1)) ? '0 : in_lane_q + 1'b1;
      if (valid_i) lane_open_q[in_lane_q] <= !last_i;
    end
  end
`endif

  `EMO_ASSERT(FirstFindsItsLaneFree, en_i && valid_i && first_i |-> !lane_open_q[in_lane_q])
  `EMO_ASSERT(ContinuesTheOpenEmotion, en_i && valid_i && !first_i |-> lane_open_q[in_lane_q])
  // en_i low holds the operator: its outputs change only at enabled edges, which emo_processor
  // relies on to push each result exactly once.
  `EMO_ASSERT(HeldWhileDisabled, !en_i |=> $stable({valid_o, es_o, tag_o}))

  // Every lane takes a first and a last, an emotion of one contribution, a bubble in a lane whose
  // emotion is open (a gap between two of its contributions), and a stall while an emotion is
  // open. Verilator counts these once for all of a processor's replicas (the module is not
  // inlined), so emo_processor covers each replica's lanes itself.
  for (genvar l = 0; l < emo_pkg::Lanes; l++) begin : gen_lane_cover
    `EMO_COVER(FirstInLane, en_i && valid_i && first_i &&
                            in_lane_q == LaneWidth'(l))
    `EMO_COVER(LastInLane, en_i && valid_i && last_i &&
                           in_lane_q == LaneWidth'(l))
  end
  `EMO_COVER(SingleContribution, en_i && valid_i && first_i && last_i)
  `EMO_COVER(BubbleInOpenLane, en_i && !valid_i && lane_open_q[in_lane_q])
  `EMO_COVER(HeldWithEmotionOpen, !en_i && (lane_open_q != '0))

endmodule
