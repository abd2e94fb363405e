// SPDX-License-Identifier: Apache-2.0
// th*(a) = (th((a - x0) dx) - y0) dy, steps A-H of docs/design.md §2, emo_pkg::TanhParamLatency
// (106) stages. dx, y0 and dy travel in delay lines to meet the result of the step that uses them.
module emo_tanh_param (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] a_i,
  input  logic [31:0] x0_i,
  input  logic [31:0] dx_i,
  input  logic [31:0] y0_i,
  input  logic [31:0] dy_i,
  output logic        valid_o,
  output logic [31:0] th_o
);

  logic        d_valid, u_valid, t_valid, tp_valid;
  logic [31:0] d, u, t, tp, dx_at_b, y0_at_g, dy_at_h;

  fp_addsub u_offset (
    .clk_i, .rst_ni, .en_i,
    .valid_i,
    .sub_i  (1'b1),
    .a_i,
    .b_i    (x0_i),
    .valid_o(d_valid),
    .res_o  (d)
  );

  fp_pipe #(.Width(32), .Depth(emo_pkg::DxDelay), .CarryValid(1'b0)) u_dx_delay (
    .clk_i, .rst_ni, .en_i,
    .valid_i(1'b0), .data_i(dx_i), .valid_o(), .data_o(dx_at_b)
  );

  fp_mul u_scale (
    .clk_i, .rst_ni, .en_i,
    .valid_i(d_valid),
    .a_i    (d),
    .b_i    (dx_at_b),
    .valid_o(u_valid),
    .res_o  (u)
  );

  emo_tanh u_tanh (
    .clk_i, .rst_ni, .en_i,
    .valid_i(u_valid),
    .u_i    (u),
    .valid_o(t_valid),
    .t_o    (t)
  );

  fp_pipe #(.Width(32), .Depth(emo_pkg::Y0Delay), .CarryValid(1'b0)) u_y0_delay (
    .clk_i, .rst_ni, .en_i,
    .valid_i(1'b0), .data_i(y0_i), .valid_o(), .data_o(y0_at_g)
  );

  fp_addsub u_shift (
    .clk_i, .rst_ni, .en_i,
    .valid_i(t_valid),
    .sub_i  (1'b1),
    .a_i    (t),
    .b_i    (y0_at_g),
    .valid_o(tp_valid),
    .res_o  (tp)
  );

  fp_pipe #(.Width(32), .Depth(emo_pkg::DyDelay), .CarryValid(1'b0)) u_dy_delay (
    .clk_i, .rst_ni, .en_i,
    .valid_i(1'b0), .data_i(dy_i), .valid_o(), .data_o(dy_at_h)
  );

  fp_mul u_gain (
    .clk_i, .rst_ni, .en_i,
    .valid_i(tp_valid),
    .a_i    (tp),
    .b_i    (dy_at_h),
    .valid_o,
    .res_o  (th_o)
  );

endmodule
