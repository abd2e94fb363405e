// SPDX-License-Identifier: Apache-2.0
// The processor as the platform and the testbenches simulate it: emo_processor unchanged, plus
// a vector of ProbeWords 32-bit words that the simulation around it fills with whatever it wants
// to see on the same time axis, so that it lands in the same waveform dump. The words drive
// nothing, and their meaning is the caller's: the platform's is cosim/platform_probe.hpp (index
// -> name), which waves/platform.gtkw follows. Unpacked, so that the dump has one signal a word
// (probe_i[7] and so on).
module emo_processor_probe
  import emo_pkg::*;
#(
  parameter int unsigned Replicas     = 8,
  parameter int unsigned TagW         = 16,
  parameter int unsigned InFifoDepth  = 4,
  parameter int unsigned OutFifoDepth = 4,
  parameter int unsigned TableDepth   = emo_pkg::DefaultTableDepth,
  parameter int unsigned IndexW       = $clog2(TableDepth),
  parameter int unsigned ProbeWords   = 13  // verilated::ProbeWords (verilated/processor_driver.hpp)
) (
  input  logic                           clk_i,
  input  logic                           rst_ni,
  input  logic                           en_i,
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
  input  logic                           in_compact_i,
  input  logic [Replicas-1:0][IndexW-1:0] in_index_i,
  input  logic                           table_we_i,
  input  logic [IndexW-1:0]              table_addr_i,
  input  param_entry_t                   table_entry_i,
  output logic                           out_valid_o,
  input  logic                           out_ready_i,
  output logic [Replicas-1:0]            out_slot_valid_o,
  output logic [Replicas-1:0][31:0]      out_es_o,
  output logic [Replicas-1:0][TagW-1:0]  out_tag_o,
  output logic                           stall_o,
  output logic [$clog2(InFifoDepth+1)-1:0]  in_level_o,
  output logic [$clog2(OutFifoDepth+1)-1:0] out_level_o,
  output logic [$clog2(Lanes)-1:0]       phase_o,
  // Observation only, for the dump (hdl/lint_waivers.vlt).
  input  logic [31:0]                    probe_i [ProbeWords]
);

  emo_processor #(
    .Replicas    (Replicas),
    .TagW        (TagW),
    .InFifoDepth (InFifoDepth),
    .OutFifoDepth(OutFifoDepth),
    .TableDepth  (TableDepth),
    .IndexW      (IndexW)
  ) u_processor (
    .clk_i, .rst_ni, .en_i,
    .in_valid_i, .in_ready_o, .in_slot_valid_i, .in_first_i, .in_last_i, .in_tag_i,
    .in_a_i, .in_x0_i, .in_dx_i, .in_y0_i, .in_dy_i, .in_w_i, .in_compact_i, .in_index_i,
    .table_we_i, .table_addr_i, .table_entry_i,
    .out_valid_o, .out_ready_i, .out_slot_valid_o, .out_es_o, .out_tag_o,
    .stall_o, .in_level_o, .out_level_o, .phase_o
  );

endmodule
