// SPDX-License-Identifier: Apache-2.0
// c = w th*(a), steps A-I of docs/design.md §2, emo_pkg::ContributionLatency (117) stages.
module emo_contribution (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  input  logic [31:0] x0_i,
  input  logic [31:0] dx_i,
  input  logic [31:0] y0_i,
  input  logic [31:0] dy_i,
  input  logic [31:0] w_i,
  output logic        valid_o,
  output logic [31:0] c_o
);

  logic        th_valid;
  logic [31:0] th, w_at_i;

  emo_tanh_param u_tanh_param (
    .clk_i, .rst_ni, .en_i,
    .valid_i, .a_i, .x0_i, .dx_i, .y0_i, .dy_i,
    .valid_o(th_valid),
    .th_o   (th)
  );

  fp_pipe #(.Width(32), .Depth(emo_pkg::TanhParamLatency), .CarryValid(1'b0)) u_w_delay (
    .clk_i, .rst_ni, .en_i,
    .valid_i(1'b0), .data_i(w_i), .valid_o(), .data_o(w_at_i)
  );

  fp_mul u_weight (
    .clk_i, .rst_ni, .en_i,
    .valid_i(th_valid),
    .a_i    (th),
    .b_i    (w_at_i),
    .valid_o,
    .res_o  (c_o)
  );

endmodule
