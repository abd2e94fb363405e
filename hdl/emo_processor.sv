// SPDX-License-Identifier: Apache-2.0
// The emotion processor (docs/design.md §4, paper Fig. 14): Replicas emotion operators side by side
// behind FIFO-in and FIFO-out. One input beat carries up to Replicas contribution slots (slot r
// goes to replica r); one output beat carries the results that left the replicas in the same cycle.
//
// Lane alignment: the host scheduler (docs/design.md §5) places consecutive contributions of an
// emotion 14 beats apart, and beat n belongs to lane n mod 14. The replicas' lane is their
// enabled-cycle count mod 14 (phase_q). A beat is taken from FIFO-in only in a cycle whose phase
// equals its lane (beat_lane_q); when FIFO-in runs dry the replicas go on with bubbles, so results
// drain, and the next beat waits for its phase. Beat spacing is thereby kept whatever the link
// does. While no emotion is open (first taken, last not yet) in any lane, lane numbering is free,
// so the next beat is taken at once and its lane becomes the current phase: an idle processor
// answers a new stream in exactly ProcessorLatency cycles.
//
// Backpressure: all replicas advance together (en of every unit) only when FIFO-out has room for
// the beat that may leave them this cycle, so no result is lost, duplicated or altered.
//
// Two beat forms, chosen per beat (in_compact_i; the CC uses one form per attention cycle): the
// paper's, whose slots carry all six operands, and the compact one, whose slots carry the
// appraisal and an index into the parameter table (emo_param_table), written through the table
// port. A compact beat spends TableReadLatency cycles in the table stage (stage_q) while its
// slots' entries are read, then enters the replicas; a paper beat enters them at once. Each form
// keeps the beat spacing, so the lane alignment holds within a stream of either form; the form may
// change only while no emotion is open (between streams: FormChangesBetweenEmotions), and a paper
// beat that follows a compact one waits while the stage still holds it, so the two never meet at
// the replicas.
module emo_processor
  import emo_pkg::*;
#(
  parameter int unsigned Replicas     = 8,
  parameter int unsigned TagW         = 16,
  parameter int unsigned InFifoDepth  = 4,
  parameter int unsigned OutFifoDepth = 4,
  parameter int unsigned TableDepth   = emo_pkg::DefaultTableDepth,
  parameter int unsigned IndexW       = $clog2(TableDepth)
) (
  input  logic                           clk_i,
  input  logic                           rst_ni,
  input  logic                           en_i,
  // FIFO-in: one beat of contribution slots.
  input  logic                           in_valid_i,
  output logic                           in_ready_o,
  input  logic [Replicas-1:0]            in_slot_valid_i,
  input  logic [Replicas-1:0]            in_first_i,
  input  logic [Replicas-1:0]            in_last_i,
  input  logic [Replicas-1:0][TagW-1:0]  in_tag_i,
  input  logic [Replicas-1:0][31:0]      in_a_i,
  input  logic [Replicas-1:0][31:0]      in_x0_i,
  input  logic [Replicas-1:0][31:0]      in_dx_i,
  input  logic [Replicas-1:0][31:0]      in_y0_i,
  input  logic [Replicas-1:0][31:0]      in_dy_i,
  input  logic [Replicas-1:0][31:0]      in_w_i,
  // The compact form: in_a_i and an index per slot; the other operands are not read.
  input  logic                           in_compact_i,
  input  logic [Replicas-1:0][IndexW-1:0] in_index_i,
  // The parameter table's write port: one entry at each edge with table_we_i.
  input  logic                           table_we_i,
  input  logic [IndexW-1:0]              table_addr_i,
  input  param_entry_t                   table_entry_i,
  // FIFO-out: one beat of emotion results.
  output logic                           out_valid_o,
  input  logic                           out_ready_i,
  output logic [Replicas-1:0]            out_slot_valid_o,
  output logic [Replicas-1:0][31:0]      out_es_o,
  output logic [Replicas-1:0][TagW-1:0]  out_tag_o,
  // Observation: the replicas held this cycle (FIFO-out full), the FIFO levels, the lane.
  output logic                           stall_o,
  output logic [$clog2(InFifoDepth+1)-1:0]  in_level_o,
  output logic [$clog2(OutFifoDepth+1)-1:0] out_level_o,
  output logic [$clog2(Lanes)-1:0]       phase_o
);

  localparam int unsigned LaneWidth = $clog2(Lanes);

  typedef struct packed {
    logic            valid;
    logic            first;
    logic            last;
    logic [TagW-1:0] tag;
    logic [31:0]     a, x0, dx, y0, dy, w;
  } in_slot_t;

  typedef struct packed {
    logic              valid;
    logic              first;
    logic              last;
    logic [TagW-1:0]   tag;
    logic [31:0]       a;
    logic [IndexW-1:0] index;
  } compact_slot_t;

  typedef struct packed {
    logic            valid;
    logic [TagW-1:0] tag;
    logic [31:0]     es;
  } out_slot_t;

  typedef in_slot_t  [Replicas-1:0] replica_beat_t;
  typedef out_slot_t [Replicas-1:0] out_beat_t;

  // FIFO-in holds either form: a compact beat's slots in the low bits of the paper's.
  typedef struct packed {
    logic          compact;
    replica_beat_t slots;
  } in_beat_t;

  in_beat_t      in_beat, head_beat;
  replica_beat_t taken, replica_in;
  out_beat_t     replica_out;

  // The table stage: the compact beat whose entries are being read (compact: the stage is full).
  typedef struct packed {
    logic                         compact;
    compact_slot_t [Replicas-1:0] slots;
  } stage_beat_t;

  stage_beat_t                 stage_q, stage_d, head_compact;
  param_entry_t [Replicas-1:0] stage_entry;
  logic [Replicas-1:0][IndexW-1:0] head_index;
  logic                        head_fits;
  logic      head_valid, take_beat, out_push, out_fifo_ready, replicas_en;
  logic [LaneWidth-1:0] phase_q, beat_lane_q;
  logic                 form_q;  // the form of the last beat taken: 1 compact

  // Emotions open across the replicas: at most one per (replica, lane).
  localparam int unsigned OpenWidth = $clog2(Replicas * Lanes + 1);
  logic [OpenWidth-1:0] open_q, open_d;
  logic                 lanes_free;

  // A compact beat travels FIFO-in in the paper beat's layout, its index where x0 would be.
  always_comb begin
    in_beat.compact = in_compact_i;
    for (int unsigned r = 0; r < Replicas; r++) begin
      in_beat.slots[r] = '{valid: in_slot_valid_i[r], first: in_first_i[r], last: in_last_i[r],
                           tag: in_tag_i[r], a: in_a_i[r],
                           x0: in_compact_i ? 32'(in_index_i[r]) : in_x0_i[r], dx: in_dx_i[r],
                           y0: in_y0_i[r], dy: in_dy_i[r], w: in_w_i[r]};
    end
  end

  emo_fifo #(.Width($bits(in_beat_t)), .Depth(InFifoDepth)) u_fifo_in (
    .clk_i, .rst_ni, .en_i,
    .valid_i(in_valid_i),
    .ready_o(in_ready_o),
    .data_i (in_beat),
    .valid_o(head_valid),
    .ready_i(take_beat),
    .data_o (head_beat),
    .level_o(in_level_o)
  );

  function automatic logic [LaneWidth-1:0] next_lane(input logic [LaneWidth-1:0] lane);
    return (lane == LaneWidth'(Lanes - 1)) ? '0 : lane + 1'b1;
  endfunction

  // FIFO-out's ready is judged on its registered level, so the replicas' enable does not depend
  // on out_ready_i combinationally.
  assign replicas_en = out_fifo_ready;
  assign stall_o     = en_i && !out_fifo_ready;
  assign lanes_free  = open_q == '0;
  // A paper beat may not enter the replicas beside the compact beat leaving the table stage.
  assign head_fits   = head_beat.compact || !stage_q.compact;
  assign take_beat   = replicas_en && head_valid && head_fits &&
                       (lanes_free || beat_lane_q == phase_q);
  assign taken       = take_beat ? head_beat.slots : '0;
  assign phase_o     = phase_q;

  always_comb begin
    head_compact.compact = 1'b1;
    for (int unsigned r = 0; r < Replicas; r++) begin
      head_index[r] = head_beat.slots[r].x0[IndexW-1:0];
      head_compact.slots[r] = '{valid: head_beat.slots[r].valid, first: head_beat.slots[r].first,
                                last: head_beat.slots[r].last, tag: head_beat.slots[r].tag,
                                a: head_beat.slots[r].a, index: head_index[r]};
    end
    stage_d = (take_beat && head_beat.compact) ? head_compact : '0;
  end

  emo_param_table #(.Depth(TableDepth), .ReadPorts(Replicas), .IndexW(IndexW)) u_table (
    .clk_i,
    .we_i   (table_we_i),
    .waddr_i(table_addr_i),
    .wdata_i(table_entry_i),
    .re_i   (take_beat && head_beat.compact),
    .raddr_i(head_index),
    .rdata_o(stage_entry)
  );

  // The replicas take the table stage's beat with its entries, or else a paper beat taken now.
  always_comb begin
    for (int unsigned r = 0; r < Replicas; r++) begin
      if (stage_q.compact) begin
        replica_in[r] = '{valid: stage_q.slots[r].valid, first: stage_q.slots[r].first,
                          last: stage_q.slots[r].last, tag: stage_q.slots[r].tag,
                          a: stage_q.slots[r].a, x0: stage_entry[r].x0, dx: stage_entry[r].dx,
                          y0: stage_entry[r].y0, dy: stage_entry[r].dy, w: stage_entry[r].w};
      end else if (!head_beat.compact) begin
        replica_in[r] = taken[r];
      end else begin
        replica_in[r] = '0;
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      phase_q     <= '0;
      beat_lane_q <= '0;
      open_q      <= '0;
      stage_q     <= '0;
      form_q      <= 1'b0;
    end else begin
      if (take_beat) form_q <= head_beat.compact;
      if (replicas_en) phase_q <= next_lane(phase_q);
      if (replicas_en) stage_q <= stage_d;
      if (take_beat) beat_lane_q <= next_lane(phase_q);
      open_q <= open_d;
    end
  end

  always_comb begin
    open_d = open_q;
    for (int unsigned r = 0; r < Replicas; r++) begin
      if (taken[r].valid && taken[r].first && !taken[r].last) open_d = open_d + 1'b1;
      if (taken[r].valid && taken[r].last && !taken[r].first) open_d = open_d - 1'b1;
    end
  end

  for (genvar r = 0; r < Replicas; r++) begin : gen_replica
    emo_operator #(.TagW(TagW)) u_operator (
      .clk_i, .rst_ni,
      .en_i   (replicas_en),
      .valid_i(replica_in[r].valid),
      .first_i(replica_in[r].first),
      .last_i (replica_in[r].last),
      .tag_i  (replica_in[r].tag),
      .a_i    (replica_in[r].a),
      .x0_i   (replica_in[r].x0),
      .dx_i   (replica_in[r].dx),
      .y0_i   (replica_in[r].y0),
      .dy_i   (replica_in[r].dy),
      .w_i    (replica_in[r].w),
      .valid_o(replica_out[r].valid),
      .es_o   (replica_out[r].es),
      .tag_o  (replica_out[r].tag)
    );
  end

  // The replicas' outputs change only at enabled edges, so each result is pushed exactly once:
  // in the enabled cycle right after it appeared.
  always_comb begin
    out_push = 1'b0;
    for (int unsigned r = 0; r < Replicas; r++) out_push |= replica_out[r].valid;
    out_push = out_push && replicas_en;
  end

  out_beat_t out_beat;

  emo_fifo #(.Width($bits(out_beat_t)), .Depth(OutFifoDepth)) u_fifo_out (
    .clk_i, .rst_ni, .en_i,
    .valid_i(out_push),
    .ready_o(out_fifo_ready),
    .data_i (replica_out),
    .valid_o(out_valid_o),
    .ready_i(out_ready_i),
    .data_o (out_beat),
    .level_o(out_level_o)
  );

  always_comb begin
    for (int unsigned r = 0; r < Replicas; r++) begin
      out_slot_valid_o[r] = out_beat[r].valid;
      out_es_o[r]         = out_beat[r].es;
      out_tag_o[r]        = out_beat[r].tag;
    end
  end

  // Elaboration: the replica counts the package, the stream format and the platform are sized for.
  if (Replicas < 1 || Replicas > MaxReplicas) begin : gen_replicas_check
    $fatal(1, "emo_processor: Replicas is %0d, must be 1 to %0d", Replicas, MaxReplicas);
  end

  // The lane lock (see the top): a beat is taken out of its lane's phase only while no emotion
  // is open, and the count that says so stays within one open emotion per (replica, lane), so
  // lanes_free never reads true while one is open. The lanes stay within 0..Lanes-1.
  LockedBeatTakenInPhase: assert property (@(posedge clk_i) disable iff (!rst_ni)
    take_beat && beat_lane_q != phase_q |-> lanes_free);
  OpenWithinLanes: assert property (@(posedge clk_i) disable iff (!rst_ni)
    open_q <= OpenWidth'(Replicas * Lanes));
  LanesInRange: assert property (@(posedge clk_i) disable iff (!rst_ni)
    phase_q < LaneWidth'(Lanes) && beat_lane_q < LaneWidth'(Lanes));
  // The form changes only with no emotion open: a compact beat enters its lane an edge later than a
  // paper beat taken in the same phase, so an emotion must not mix them.
  FormChangesBetweenEmotions: assert property (@(posedge clk_i) disable iff (!rst_ni)
    take_beat && head_beat.compact != form_q |-> lanes_free);
  // The two forms never meet at the replicas, and the table is not written under a compact beat.
  FormsApart: assert property (@(posedge clk_i) disable iff (!rst_ni)
    stage_q.compact |-> !(take_beat && !head_beat.compact));
  NoTableWriteUnderCompactBeat: assert property (@(posedge clk_i) disable iff (!rst_ni)
    table_we_i |-> !stage_q.compact && !(take_beat && head_beat.compact));
  // Backpressure: a result leaves the replicas only into a FIFO-out that takes it.
  ResultsTaken: assert property (@(posedge clk_i) disable iff (!rst_ni)
    out_push |-> out_fifo_ready);

  // Where the processor's scheduling would go wrong: replicas held by a full FIFO-out (for one
  // cycle and for a run), held with an emotion open, a beat kept waiting for its lane's phase, a
  // beat taken out of phase on free lanes, and FIFO-in running dry inside an open emotion.
  Stall: cover property (@(posedge clk_i) stall_o);
  StallRun: cover property (@(posedge clk_i) stall_o && $past(stall_o));
  StallWithEmotionOpen: cover property (@(posedge clk_i) stall_o && !lanes_free);
  BeatWaitsForItsPhase: cover property (@(posedge clk_i) replicas_en && head_valid && !take_beat);
  BeatTakenOutOfPhase: cover property (@(posedge clk_i) take_beat && lanes_free &&
                                       beat_lane_q != phase_q);
  FifoInDryWithEmotionOpen: cover property (@(posedge clk_i) replicas_en && !head_valid &&
                                            !lanes_free);
  // The compact form: a compact beat taken, one right behind another (the table stage full as the
  // next read starts), and an entry written through the table port.
  CompactBeatTaken: cover property (@(posedge clk_i) take_beat && head_beat.compact);
  CompactBeatsBackToBack: cover property (@(posedge clk_i) take_beat && head_beat.compact && stage_q.compact);
  TableWritten: cover property (@(posedge clk_i) table_we_i);
  // FIFO-in refusing the link while full, and full while a beat leaves with the link offering the
  // next. (FIFO-out never refuses a push: the replicas stall instead.)
  FifoInRefusesWhileFull: cover property (@(posedge clk_i) en_i && in_valid_i && !in_ready_o);
  FifoInFullPushAndPop: cover property (@(posedge clk_i) !in_ready_o && en_i && take_beat &&
                                        in_valid_i);

  // Every lane of every replica takes a first and a last, and a bubble while the replica's
  // emotion in that lane is open (a gap between two of its contributions). Here, not in
  // emo_operator: Verilator counts a non-inlined module's cover points once for all its
  // instances. A replica's lane is the processor's phase (both count the replicas' enabled cycles).
  for (genvar r = 0; r < Replicas; r++) begin : gen_replica_cover
    for (genvar l = 0; l < Lanes; l++) begin : gen_lane
      FirstInLane: cover property (@(posedge clk_i) replicas_en && replica_in[r].valid &&
                                   replica_in[r].first && phase_q == LaneWidth'(l));
      LastInLane: cover property (@(posedge clk_i) replicas_en && replica_in[r].valid &&
                                  replica_in[r].last && phase_q == LaneWidth'(l));
    end
    BubbleInOpenLane: cover property (@(posedge clk_i) replicas_en && !replica_in[r].valid &&
                                      gen_replica[r].u_operator.lane_open_q[phase_q]);
  end

endmodule
