// The processor as the platform and the testbenches simulate it: emo_processor unchanged, plus
// input ports that carry the platform's activity (link, mailboxes, firmware, attention cycles)
// into the same waveform dump, so a verification engineer sees both on one time axis. The
// probe inputs drive nothing.
module emo_processor_probe
  import emo_pkg::*;
#(
  parameter int unsigned Replicas     = 8,
  parameter int unsigned TagW         = 16,
  parameter int unsigned InFifoDepth  = 4,
  parameter int unsigned OutFifoDepth = 4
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
  output logic                           out_valid_o,
  input  logic                           out_ready_i,
  output logic [Replicas-1:0]            out_slot_valid_o,
  output logic [Replicas-1:0][31:0]      out_es_o,
  output logic [Replicas-1:0][TagW-1:0]  out_tag_o,
  output logic                           stall_o,
  output logic [$clog2(InFifoDepth+1)-1:0]  in_level_o,
  output logic [$clog2(OutFifoDepth+1)-1:0] out_level_o,
  output logic [$clog2(Lanes)-1:0]       phase_o,
  /* verilator lint_off UNUSEDSIGNAL */
  // Platform activity, for the dump only.
  input  logic [31:0]                    platform_attention_cycle_i,  // index of the cycle in flight
  input  logic                           platform_cycle_active_i,     // between first byte and last result
  input  logic                           platform_link_busy_i,        // downstream wire carrying bits
  input  logic [31:0]                    platform_link_in_flight_i,   // bytes sent, not yet arrived
  input  logic [31:0]                    platform_rx_level_i,         // stream engine buffer, bytes
  input  logic [31:0]                    platform_beats_delivered_i,
  input  logic [31:0]                    platform_results_written_i,
  input  logic [1:0]                     platform_mbox_cmd_status_i,
  input  logic [31:0]                    platform_mbox_cmd_command_i,
  input  logic [1:0]                     platform_mbox_resp_status_i,
  input  logic [31:0]                    platform_mbox_resp_command_i,
  input  logic [7:0]                     platform_fw_state_i,
  input  logic [31:0]                    platform_fw_command_i
  /* verilator lint_on UNUSEDSIGNAL */
);

  emo_processor #(
    .Replicas    (Replicas),
    .TagW        (TagW),
    .InFifoDepth (InFifoDepth),
    .OutFifoDepth(OutFifoDepth)
  ) u_processor (
    .clk_i, .rst_ni, .en_i,
    .in_valid_i, .in_ready_o, .in_slot_valid_i, .in_first_i, .in_last_i, .in_tag_i,
    .in_a_i, .in_x0_i, .in_dx_i, .in_y0_i, .in_dy_i, .in_w_i,
    .out_valid_o, .out_ready_i, .out_slot_valid_o, .out_es_o, .out_tag_o,
    .stall_o, .in_level_o, .out_level_o, .phase_o
  );

endmodule
