// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// The parameter table of the compact stream (docs/design.md §4): Depth entries of a contribution
// type's five parameters, written one entry an edge through the platform's port and read by every
// replica's slot at once, as block RAM is read: the address is registered with the read enable
// and the entry is out one edge later (TableReadLatency). A read in the edge of a write to the same
// entry returns the old entry; the platform writes the table only while no compact stream runs.
//
// On the FPGA each pair of read ports is one true dual-port copy of the RAM (docs/design.md §4
// gives the block RAM cost per replica); the model keeps one array with ReadPorts read ports,
// which reads the same bits.
module emo_param_table #(
  parameter int unsigned Depth     = emo_pkg::DefaultTableDepth,
  parameter int unsigned ReadPorts = 8,
  parameter int unsigned IndexW    = $clog2(Depth)
) (
  input  logic                              clk_i,
  input  logic                              we_i,
  input  logic [IndexW-1:0]                 waddr_i,
  input  emo_pkg::param_entry_t                      wdata_i,
  input  logic                              re_i,
  input  logic [ReadPorts-1:0][IndexW-1:0]  raddr_i,
  output emo_pkg::param_entry_t [ReadPorts-1:0]      rdata_o
);

  emo_pkg::param_entry_t                 mem_q [Depth];
  emo_pkg::param_entry_t [ReadPorts-1:0] rdata_q;

  // Block RAM has no reset: neither the array nor its output registers are reset.
  always_ff @(posedge clk_i) begin
    if (we_i) mem_q[waddr_i] <= wdata_i;
  end

  always_ff @(posedge clk_i) begin
    if (re_i) begin
      for (int unsigned p = 0; p < ReadPorts; p++) rdata_q[p] <= mem_q[raddr_i[p]];
    end
  end

  assign rdata_o = rdata_q;

  if (Depth < 2 || (1 << IndexW) < Depth) begin : gen_depth_check
    $fatal(1, "emo_param_table: Depth %0d needs an index of %0d bits or more, got %0d", Depth,
           $clog2(Depth), IndexW);
  end

  // An index beyond the table reads nothing the platform loaded; the stream engine refuses such a
  // stream before its beats reach FIFO-in.
  `EMO_ASSERT_NO_RESET(WriteInTable, we_i |-> 32'(waddr_i) < Depth)

endmodule
