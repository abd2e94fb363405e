// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// A synchronous FIFO with a ready/valid interface on both sides. The head is visible on data_o
// whenever valid_o is high; a push and a pop may happen at the same edge. en_i low holds it.
module emo_fifo #(
  parameter int unsigned Width = 32,
  parameter int unsigned Depth = 4
) (
  input  logic                     clk_i,
  input  logic                     rst_ni,
  input  logic                     en_i,
  input  logic                     valid_i,
  output logic                     ready_o,
  input  logic [Width-1:0]         data_i,
  output logic                     valid_o,
  input  logic                     ready_i,
  output logic [Width-1:0]         data_o,
  output logic [$clog2(Depth+1)-1:0] level_o
);

  localparam int unsigned PtrWidth   = (Depth > 1) ? $clog2(Depth) : 1;
  localparam int unsigned LevelWidth = $clog2(Depth + 1);

  logic [Width-1:0]      mem_q [Depth];
  logic [PtrWidth-1:0]   rd_ptr_q, wr_ptr_q;
  logic [LevelWidth-1:0] level_q;
  logic                  push, pop;

  assign ready_o = en_i && (level_q != LevelWidth'(Depth));
  assign valid_o = en_i && (level_q != '0);
  assign push    = valid_i && ready_o;
  assign pop     = valid_o && ready_i;
  assign data_o  = mem_q[rd_ptr_q];
  assign level_o = level_q;

  function automatic logic [PtrWidth-1:0] next_ptr(input logic [PtrWidth-1:0] ptr);
    next_ptr = (ptr == PtrWidth'(Depth - 1)) ? '0 : ptr + 1'b1;
  endfunction

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rd_ptr_q <= '0;
      wr_ptr_q <= '0;
      level_q  <= '0;
    end else begin
      if (push) wr_ptr_q <= next_ptr(wr_ptr_q);
      if (pop) rd_ptr_q <= next_ptr(rd_ptr_q);
      if (push && !pop) level_q <= level_q + 1'b1;
      if (pop && !push) level_q <= level_q - 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (push) mem_q[wr_ptr_q] <= data_i;
  end

  // The handshakes never overflow or underflow the FIFO: a push that no pop matches finds a
  // free entry, a pop finds a stored one, the level stays within Depth, and it agrees with the
  // pointers (so the head on data_o is the oldest entry).
  `EMO_ASSERT(PushNotFull, push && !pop |-> level_q < LevelWidth'(Depth))
  `EMO_ASSERT(PopNotEmpty, pop |-> level_q != '0)
  `EMO_ASSERT(LevelInRange, level_q <= LevelWidth'(Depth))
  `EMO_ASSERT(LevelMatchesPointers, (int'(wr_ptr_q) - int'(rd_ptr_q) + int'(Depth)) % int'(Depth) == int'(level_q) % int'(Depth))

  // Both ends of the range, where an off-by-one in the level or the pointers would show: full,
  // empty, and a push and a pop at one edge.
  `EMO_COVER(Full, en_i && level_q == LevelWidth'(Depth))
  `EMO_COVER(Empty, en_i && level_q == '0)
  `EMO_COVER(PushAndPopAtOneEdge, push && pop)

endmodule
