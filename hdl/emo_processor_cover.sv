// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// Cover points of emo_processor that look inside its replicas, bound into every emo_processor by
// the bind statement below: simulation reads this file, synthesis does not (docs/design.md §11,
// "Assertions in synthesis"). Here, not in emo_operator: Verilator counts a non-inlined module's
// cover points once for all its instances, so each replica's lanes are covered from outside.
// A replica's lane is the processor's phase (both count the replicas' enabled cycles).
module emo_processor_cover #(
  parameter int unsigned Replicas  = 8,
  parameter int unsigned LaneWidth = $clog2(emo_pkg::Lanes)
) (
  input logic                 clk_i,
  input logic                 replicas_en_i,
  input logic [LaneWidth-1:0] phase_i
);

  // Every lane of every replica takes a bubble while the replica's emotion in that lane is open
  // (a gap between two of its contributions): the replica's input valid and its open lanes are
  // read through hierarchical references to its emo_operator.
  for (genvar r = 0; r < Replicas; r++) begin : gen_replica_cover
    `EMO_COVER(BubbleInOpenLane, replicas_en_i && !gen_replica[r].u_operator.valid_i &&
                                 gen_replica[r].u_operator.lane_open_q[phase_i])
  end

endmodule

bind emo_processor emo_processor_cover #(.Replicas(Replicas)) u_cover (
  .clk_i,
  .replicas_en_i(replicas_en),
  .phase_i      (phase_q)
);
