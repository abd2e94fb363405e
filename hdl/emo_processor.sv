// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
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
// port. A compact beat spends TableReadLatency cycles in the table stage (stage_compact_q) while
// its slots' entries are read, then enters the replicas; a paper beat enters them at once. Each form
// keeps the beat spacing, so the lane alignment holds within a stream of either form; the form may
// change only while no emotion is open (between streams: FormChangesBetweenEmotions), and a paper
// beat that follows a compact one waits while the stage still holds it, so the two never meet at
// the replicas.
module emo_processor #(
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
  input  emo_pkg::param_entry_t                   table_entry_i,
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
  output logic [$clog2(emo_pkg::Lanes)-1:0]       phase_o
);

  localparam int unsigned LaneWidth = $clog2(emo_pkg::Lanes);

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

  // A beat is one slot per replica. Beats are packed arrays of plain vectors, a slot read or
  // built through a variable of its struct type: Yosys drops the dimension of an array of a struct
  // type (or of a typedef'd packed array) and reads no member of an array element (docs/design.md
  // §11). The widths are those of the structs (checked below).
  localparam int unsigned InSlotWidth      = 3 + TagW + 6 * 32;
  localparam int unsigned CompactSlotWidth = 3 + TagW + 32 + IndexW;
  localparam int unsigned OutSlotWidth     = 1 + TagW + 32;
  localparam int unsigned EntryWidth       = emo_pkg::ParamEntryWidth;

  // Emotions open across the replicas: at most one per (replica, lane).
  localparam int unsigned OpenWidth = $clog2(Replicas * emo_pkg::Lanes + 1);

  // FIFO-in holds either form, {open_delta, compact, slots}: a compact beat's slots in the low
  // bits of the paper's, and the emotions the beat opens less those it closes (two's complement),
  // counted as it enters so that taking it costs one adder (docs/design.md §11).
  logic [OpenWidth+InSlotWidth*Replicas:0]   in_beat, head_beat;
  logic [OpenWidth-1:0]                      in_open_delta, head_open_delta;
  logic                                      head_compact;
  logic [Replicas-1:0][InSlotWidth-1:0]      head_slots, taken, replica_in, in_slots;
  logic [Replicas-1:0][OutSlotWidth-1:0]     replica_out;

  // The table stage: the compact beat whose entries are being read (stage_compact_q: the stage
  // is full).
  logic                                      stage_compact_q, stage_compact_d;
  logic [Replicas-1:0][CompactSlotWidth-1:0] stage_slots_q, stage_slots_d, head_compact_slots;
  logic [Replicas-1:0][EntryWidth-1:0]       stage_entry;
  logic [Replicas-1:0][IndexW-1:0]           head_index;
  logic                        head_fits;
  logic      head_valid, take_beat, out_push, out_fifo_ready, replicas_en;
  logic [LaneWidth-1:0] phase_q, beat_lane_q;

  logic [OpenWidth-1:0] open_q, open_d;
  logic                 lanes_free;

  // A compact beat travels FIFO-in in the paper beat's layout, its index where x0 would be.
  // (A slot is built in a variable of its own and stored whole: Yosys reads no member of an
  // element of a packed array, docs/design.md §11.)
  always_comb begin : build_in_beat
    in_slot_t slot;
    for (int unsigned r = 0; r < Replicas; r++) begin
      slot.valid       = in_slot_valid_i[r];
      slot.first       = in_first_i[r];
      slot.last        = in_last_i[r];
      slot.tag         = in_tag_i[r];
      slot.a           = in_a_i[r];
      slot.x0          = in_compact_i ? 32'(in_index_i[r]) : in_x0_i[r];
      slot.dx          = in_dx_i[r];
      slot.y0          = in_y0_i[r];
      slot.dy          = in_dy_i[r];
      slot.w           = in_w_i[r];
      in_slots[r]      = slot;
    end
  end
  // The beat's opened less closed emotions, for the count of open ones (count_open).
  always_comb begin : count_in_beat
    logic [OpenWidth-1:0] opened, closed;
    opened = '0;
    closed = '0;
    for (int unsigned r = 0; r < Replicas; r++) begin
      opened = opened + OpenWidth'(in_slot_valid_i[r] && in_first_i[r] && !in_last_i[r]);
      closed = closed + OpenWidth'(in_slot_valid_i[r] && in_last_i[r] && !in_first_i[r]);
    end
    in_open_delta = opened - closed;
  end
  assign in_beat = {in_open_delta, in_compact_i, in_slots};

  emo_fifo #(.Width($bits(in_beat)), .Depth(InFifoDepth)) u_fifo_in (
    .clk_i, .rst_ni, .en_i,
    .valid_i(in_valid_i),
    .ready_o(in_ready_o),
    .data_i (in_beat),
    .valid_o(head_valid),
    .ready_i(take_beat),
    .data_o (head_beat),
    .level_o(in_level_o)
  );
  assign {head_open_delta, head_compact, head_slots} = head_beat;

  function automatic logic [LaneWidth-1:0] next_lane(input logic [LaneWidth-1:0] lane);
    next_lane = (lane == LaneWidth'(emo_pkg::Lanes - 1)) ? '0 : lane + 1'b1;
  endfunction

  // FIFO-out's ready is judged on its registered level, so the replicas' enable does not depend
  // on out_ready_i combinationally.
  assign replicas_en = out_fifo_ready;
  assign stall_o     = en_i && !out_fifo_ready;
  assign lanes_free  = open_q == '0;
  // A paper beat may not enter the replicas beside the compact beat leaving the table stage.
  assign head_fits   = head_compact || !stage_compact_q;
  assign take_beat   = replicas_en && head_valid && head_fits &&
                       (lanes_free || beat_lane_q == phase_q);
  // The head's slots as the replicas take them now: valid only for a paper beat taken (a compact
  // one goes to the table stage first). Only a slot's valid bit and marks are gated; its operands
  // are not (what a stage holds while invalid is never read), which keeps take_beat out of the
  // operands' path into the replicas (docs/design.md §11, "The depth budget").
  always_comb begin : take_slots
    in_slot_t slot;
    for (int unsigned r = 0; r < Replicas; r++) begin
      slot = head_slots[r];
      if (!take_beat || head_compact) begin
        slot.valid = 1'b0;
        slot.first = 1'b0;
        slot.last  = 1'b0;
        slot.tag   = '0;
      end
      taken[r] = slot;
    end
  end
  assign phase_o     = phase_q;

  always_comb begin : build_head_compact
    in_slot_t      slot;
    compact_slot_t compact_slot;
    for (int unsigned r = 0; r < Replicas; r++) begin
      slot                  = head_slots[r];
      head_index[r]         = slot.x0[IndexW-1:0];
      compact_slot.valid    = slot.valid;
      compact_slot.first    = slot.first;
      compact_slot.last     = slot.last;
      compact_slot.tag      = slot.tag;
      compact_slot.a        = slot.a;
      compact_slot.index    = head_index[r];
      head_compact_slots[r] = compact_slot;
    end
    stage_compact_d = take_beat && head_compact;
    stage_slots_d   = stage_compact_d ? head_compact_slots : '0;
  end

  emo_param_table #(.Depth(TableDepth), .ReadPorts(Replicas), .IndexW(IndexW)) u_table (
    .clk_i,
    .we_i   (table_we_i),
    .waddr_i(table_addr_i),
    .wdata_i(table_entry_i),
    .re_i   (take_beat && head_compact),
    .raddr_i(head_index),
    .rdata_o(stage_entry)
  );

  // The replicas take the table stage's beat with its entries, or else a paper beat taken now.
  always_comb begin : build_replica_in
    compact_slot_t         compact_slot;
    emo_pkg::param_entry_t entry;
    in_slot_t              slot;
    for (int unsigned r = 0; r < Replicas; r++) begin
      compact_slot = stage_slots_q[r];
      entry        = stage_entry[r];
      slot.valid   = compact_slot.valid;
      slot.first   = compact_slot.first;
      slot.last    = compact_slot.last;
      slot.tag     = compact_slot.tag;
      slot.a       = compact_slot.a;
      slot.x0      = entry.x0;
      slot.dx      = entry.dx;
      slot.y0      = entry.y0;
      slot.dy      = entry.dy;
      slot.w       = entry.w;
      // One select, on stage_compact_q alone: the replicas' first stage stays within the depth
      // budget (docs/design.md §11).
      replica_in[r] = stage_compact_q ? slot : taken[r];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      phase_q     <= '0;
      beat_lane_q <= '0;
      open_q          <= '0;
      stage_compact_q <= 1'b0;
      stage_slots_q   <= '0;
    end else begin
      if (replicas_en) phase_q <= next_lane(phase_q);
      if (replicas_en) begin
        stage_compact_q <= stage_compact_d;
        stage_slots_q   <= stage_slots_d;
      end
      if (take_beat) beat_lane_q <= next_lane(phase_q);
      open_q <= open_d;
    end
  end

  // The head beat's opened less closed emotions (counted as it entered FIFO-in), added where it
  // is taken: one adder after take_beat, not one a slot in a chain (the depth budget of
  // docs/design.md §11).
  always_comb begin : count_open
    open_d = open_q + (take_beat ? head_open_delta : '0);
  end

  for (genvar r = 0; r < Replicas; r++) begin : gen_replica
    in_slot_t  slot_in;
    out_slot_t slot_out;
    assign slot_in        = replica_in[r];
    assign replica_out[r] = slot_out;

    emo_operator #(.TagW(TagW)) u_operator (
      .clk_i, .rst_ni,
      .en_i   (replicas_en),
      .valid_i(slot_in.valid),
      .first_i(slot_in.first),
      .last_i (slot_in.last),
      .tag_i  (slot_in.tag),
      .a_i    (slot_in.a),
      .x0_i   (slot_in.x0),
      .dx_i   (slot_in.dx),
      .y0_i   (slot_in.y0),
      .dy_i   (slot_in.dy),
      .w_i    (slot_in.w),
      .valid_o(slot_out.valid),
      .es_o   (slot_out.es),
      .tag_o  (slot_out.tag)
    );
  end

  // The replicas' outputs change only at enabled edges, so each result is pushed exactly once:
  // in the enabled cycle right after it appeared.
  always_comb begin : any_result
    out_slot_t slot;
    out_push = 1'b0;
    for (int unsigned r = 0; r < Replicas; r++) begin
      slot     = replica_out[r];
      out_push = out_push | slot.valid;
    end
    out_push = out_push && replicas_en;
  end

  logic [Replicas-1:0][OutSlotWidth-1:0] out_beat;

  emo_fifo #(.Width($bits(replica_out)), .Depth(OutFifoDepth)) u_fifo_out (
    .clk_i, .rst_ni, .en_i,
    .valid_i(out_push),
    .ready_o(out_fifo_ready),
    .data_i (replica_out),
    .valid_o(out_valid_o),
    .ready_i(out_ready_i),
    .data_o (out_beat),
    .level_o(out_level_o)
  );

  always_comb begin : split_out_beat
    out_slot_t slot;
    for (int unsigned r = 0; r < Replicas; r++) begin
      slot                = out_beat[r];
      out_slot_valid_o[r] = slot.valid;
      out_es_o[r]         = slot.es;
      out_tag_o[r]        = slot.tag;
    end
  end

`ifndef SYNTHESIS
  // The slot widths above are the structs' ($bits of a type is not read by Yosys).
  if ($bits(in_slot_t) != InSlotWidth || $bits(compact_slot_t) != CompactSlotWidth ||
      $bits(out_slot_t) != OutSlotWidth || $bits(emo_pkg::param_entry_t) != EntryWidth)
  begin : gen_slot_width_check
    $fatal(1, "emo_processor: a slot width does not match its struct");
  end
`endif

  // Elaboration: the replica counts the package, the stream format and the platform are sized for.
  if (Replicas < 1 || Replicas > emo_pkg::MaxReplicas) begin : gen_replicas_check
    $fatal(1, "emo_processor: Replicas is %0d, must be 1 to %0d", Replicas, emo_pkg::MaxReplicas);
  end

  // The lane lock (see the top): a beat is taken out of its lane's phase only while no emotion
  // is open, and the count that says so stays within one open emotion per (replica, lane), so
  // lanes_free never reads true while one is open. The lanes stay within 0..Lanes-1.
  `EMO_ASSERT(LockedBeatTakenInPhase, take_beat && beat_lane_q != phase_q |-> lanes_free)
  `EMO_ASSERT(OpenWithinLanes, open_q <= OpenWidth'(Replicas * emo_pkg::Lanes))
  `EMO_ASSERT(LanesInRange, phase_q < LaneWidth'(emo_pkg::Lanes) && beat_lane_q < LaneWidth'(emo_pkg::Lanes))
`ifndef SYNTHESIS
  // The form of the last beat taken (1 compact), for the assertion below only.
  logic form_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      form_q <= 1'b0;
    end else if (take_beat) begin
      form_q <= head_compact;
    end
  end
`endif

  // The form changes only with no emotion open: a compact beat enters its lane an edge later than a
  // paper beat taken in the same phase, so an emotion must not mix them.
  `EMO_ASSERT(FormChangesBetweenEmotions, take_beat && head_compact != form_q |-> lanes_free)
  // The two forms never meet at the replicas, and the table is not written under a compact beat.
  `EMO_ASSERT(FormsApart, stage_compact_q |-> !(take_beat && !head_compact))
  `EMO_ASSERT(NoTableWriteUnderCompactBeat, table_we_i |-> !stage_compact_q && !(take_beat && head_compact))
  // Backpressure: a result leaves the replicas only into a FIFO-out that takes it.
  `EMO_ASSERT(ResultsTaken, out_push |-> out_fifo_ready)

  // Where the processor's scheduling would go wrong: replicas held by a full FIFO-out (for one
  // cycle and for a run), held with an emotion open, a beat kept waiting for its lane's phase, a
  // beat taken out of phase on free lanes, and FIFO-in running dry inside an open emotion.
  `EMO_COVER(Stall, stall_o)
  `EMO_COVER(StallRun, stall_o && $past(stall_o))
  `EMO_COVER(StallWithEmotionOpen, stall_o && !lanes_free)
  `EMO_COVER(BeatWaitsForItsPhase, replicas_en && head_valid && !take_beat)
  `EMO_COVER(BeatTakenOutOfPhase, take_beat && lanes_free &&
                                  beat_lane_q != phase_q)
  `EMO_COVER(FifoInDryWithEmotionOpen, replicas_en && !head_valid &&
                                       !lanes_free)
  // The compact form: a compact beat taken, one right behind another (the table stage full as the
  // next read starts), and an entry written through the table port.
  `EMO_COVER(CompactBeatTaken, take_beat && head_compact)
  `EMO_COVER(CompactBeatsBackToBack, take_beat && head_compact && stage_compact_q)
  `EMO_COVER(TableWritten, table_we_i)
  // FIFO-in refusing the link while full, and full while a beat leaves with the link offering the
  // next. (FIFO-out never refuses a push: the replicas stall instead.)
  `EMO_COVER(FifoInRefusesWhileFull, en_i && in_valid_i && !in_ready_o)
  `EMO_COVER(FifoInFullPushAndPop, !in_ready_o && en_i && take_beat &&
                                   in_valid_i)

  // Every lane of every replica takes a first and a last. Here, not in emo_operator: Verilator
  // counts a non-inlined module's cover points once for all its instances. A replica's lane is the
  // processor's phase (both count the replicas' enabled cycles). The bubbles in a replica's open
  // lanes are covered from hdl/emo_processor_cover.sv, bound in, which looks inside the replicas.
`ifndef SYNTHESIS
  for (genvar r = 0; r < Replicas; r++) begin : gen_replica_cover
    in_slot_t slot;
    assign slot = replica_in[r];
    for (genvar l = 0; l < emo_pkg::Lanes; l++) begin : gen_lane
      `EMO_COVER(FirstInLane, replicas_en && slot.valid && slot.first && phase_q == LaneWidth'(l))
      `EMO_COVER(LastInLane, replicas_en && slot.valid && slot.last && phase_q == LaneWidth'(l))
    end
  end
`endif

endmodule
