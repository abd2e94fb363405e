// SPDX-License-Identifier: Apache-2.0
// th(u) = (e^(2u) - 1) / (e^(2u) + 1), steps C-F of docs/design.md §2, emo_pkg::TanhLatency (56)
// stages.
module emo_tanh (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        en_i,
  input  logic        valid_i,
  input  logic [31:0] u_i,
  output logic        valid_o,
  output logic [31:0] t_o
);

  // The clamp before the exponential has a register stage of its own, taken from the doubling's
  // balance stages: the doubling and the clamp together take fp_pkg::MulLatency, and the clamp's
  // logic does not join the exponential's first stage (docs/design.md §11, "The depth budget").
  localparam int unsigned ClampStages = 1;

  logic        v_valid, c_valid, e_valid, nm_valid;
  logic [31:0] v, v_clamped, v_clamped_q, e, n, m;

  fp_mul #(
    .Latency(fp_pkg::MulLatency - ClampStages)
  ) u_double (
    .clk_i, .rst_ni, .en_i,
    .valid_i,
    .a_i    (u_i),
    .b_i    (emo_pkg::FpTwo),
    .valid_o(v_valid),
    .res_o  (v)
  );

  // NaN (magnitude above infinity's) passes unchanged; +-inf and large values become +-32.
  always_comb begin
    v_clamped = v;
    if (v[30:0] > emo_pkg::TanhClampMagnitude && v[30:0] <= fp_pkg::PosInf[30:0]) begin
      v_clamped = {v[31], emo_pkg::TanhClampMagnitude};
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      c_valid <= 1'b0;
    end else if (en_i) begin
      c_valid <= v_valid;
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i && fp_pkg::stage_active(v_valid)) v_clamped_q <= v_clamped;
  end

  fp_exp u_exp (
    .clk_i, .rst_ni, .en_i,
    .valid_i(c_valid),
    .a_i    (v_clamped_q),
    .valid_o(e_valid),
    .res_o  (e)
  );

  fp_addsub u_minus_one (
    .clk_i, .rst_ni, .en_i,
    .valid_i(e_valid),
    .sub_i  (1'b1),
    .a_i    (e),
    .b_i    (emo_pkg::FpOne),
    .valid_o(nm_valid),
    .res_o  (n)
  );

  fp_addsub u_plus_one (
    .clk_i, .rst_ni, .en_i,
    .valid_i(e_valid),
    .sub_i  (1'b0),
    .a_i    (e),
    .b_i    (emo_pkg::FpOne),
    .valid_o(),
    .res_o  (m)
  );

  fp_div u_quotient (
    .clk_i, .rst_ni, .en_i,
    .valid_i(nm_valid),
    .a_i    (n),
    .b_i    (m),
    .valid_o,
    .res_o  (t_o)
  );

endmodule
