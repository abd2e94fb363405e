// SPDX-License-Identifier: Apache-2.0
`include "emo_assert.svh"
// The parameter table of the compact stream (docs/design.md §6): Depth entries of a contribution
// type's five parameters, written one entry an edge through the platform's port and read by every
// replica's slot at once, as block RAM is read: the address is registered with the read enable
// and the entry is out one edge later (TableReadLatency).
//
// Built as block RAM is: Copies = ReadPorts/2 (rounded up) true dual-port copies of the table
// (emo_param_ram), written together through their port A, each read by two replicas' slots
// (slot 2c on copy c's port A, slot 2c+1 on its port B). A write takes port A, so the table is
// never read in the edge of a write: the platform writes the table only while no compact stream
// runs (NoReadWhileWriting; emo_processor's NoTableWriteUnderCompactBeat).
module emo_param_table #(
  parameter int unsigned Depth     = emo_pkg::DefaultTableDepth,
  parameter int unsigned ReadPorts = 8,
  parameter int unsigned IndexW    = $clog2(Depth)
) (
  input  logic                                              clk_i,
  input  logic                                              we_i,
  input  logic [IndexW-1:0]                                 waddr_i,
  input  emo_pkg::param_entry_t                             wdata_i,
  input  logic                                              re_i,
  input  logic [ReadPorts-1:0][IndexW-1:0]                  raddr_i,
  // Entries as plain vectors: Yosys drops the dimension of an array of a struct type.
  output logic [ReadPorts-1:0][emo_pkg::ParamEntryWidth-1:0] rdata_o
);

  localparam int unsigned PortsPerCopy = 2;
  localparam int unsigned Copies       = (ReadPorts + PortsPerCopy - 1) / PortsPerCopy;
  localparam int unsigned EntryWidth   = emo_pkg::ParamEntryWidth;

  for (genvar c = 0; c < Copies; c++) begin : gen_copy
    localparam int unsigned PortA = PortsPerCopy * c;
    localparam int unsigned PortB = PortA + 1;

    // An odd ReadPorts leaves the last copy's port B without a slot: it never reads.
    localparam bit HasPortB = PortB < ReadPorts;
    localparam int unsigned PortBSlot = HasPortB ? PortB : PortA;

    logic [EntryWidth-1:0] a_rdata, b_rdata;

    emo_param_ram #(.Width(EntryWidth), .Depth(Depth), .AddrW(IndexW)) u_ram (
      .clk_i,
      .a_we_i   (we_i),
      .a_re_i   (re_i),
      .a_addr_i (we_i ? waddr_i : raddr_i[PortA]),
      .a_wdata_i(wdata_i),
      .a_rdata_o(a_rdata),
      .b_re_i   (HasPortB && re_i),
      .b_addr_i (raddr_i[PortBSlot]),
      .b_rdata_o(b_rdata)
    );
    assign rdata_o[PortA] = a_rdata;

    if (HasPortB) begin : gen_port_b
      assign rdata_o[PortB] = b_rdata;
    end else begin : gen_port_a_only
      logic unused_b_rdata;
      assign unused_b_rdata = ^b_rdata;
    end
  end

  if (Depth < 2 || (1 << IndexW) < Depth) begin : gen_depth_check
    $fatal(1, "emo_param_table: Depth %0d needs an index of %0d bits or more, got %0d", Depth,
           $clog2(Depth), IndexW);
  end

  // An index beyond the table reads nothing the platform loaded; the stream engine refuses such a
  // stream before its beats reach FIFO-in.
  `EMO_ASSERT_NO_RESET(WriteInTable, we_i |-> 32'(waddr_i) < Depth)
  // A write takes every copy's port A: no slot is read in its edge.
  `EMO_ASSERT_NO_RESET(NoReadWhileWriting, !(we_i && re_i))

endmodule
