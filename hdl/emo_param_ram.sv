// SPDX-License-Identifier: Apache-2.0
// One copy of the parameter table (docs/design.md §6, "The compact stream and the parameter
// table"): a true dual-port RAM of Depth words, a registered read on both ports, as block RAM is. Port A writes or
// reads, port B reads; a read loads its port's output register only when that port reads, so
// the register holds its word otherwise. A read by one port in the edge of a write by the other
// to the same word returns the old word. Neither the array nor the output registers are reset.
module emo_param_ram #(
  parameter int unsigned Width = 32,
  parameter int unsigned Depth = 256,
  parameter int unsigned AddrW = $clog2(Depth)
) (
  input  logic             clk_i,
  // Port A: a write when a_we_i, else a read when a_re_i.
  input  logic             a_we_i,
  input  logic             a_re_i,
  input  logic [AddrW-1:0] a_addr_i,
  input  logic [Width-1:0] a_wdata_i,
  output logic [Width-1:0] a_rdata_o,
  // Port B: a read when b_re_i.
  input  logic             b_re_i,
  input  logic [AddrW-1:0] b_addr_i,
  output logic [Width-1:0] b_rdata_o
);

  logic [Width-1:0] mem_q [Depth];
  logic [Width-1:0] a_rdata_q, b_rdata_q;

  always_ff @(posedge clk_i) begin
    if (a_we_i) begin
      mem_q[a_addr_i] <= a_wdata_i;
    end else if (a_re_i) begin
      a_rdata_q <= mem_q[a_addr_i];
    end
  end

  always_ff @(posedge clk_i) begin
    if (b_re_i) b_rdata_q <= mem_q[b_addr_i];
  end

  assign a_rdata_o = a_rdata_q;
  assign b_rdata_o = b_rdata_q;

endmodule
