// A delay line of Depth register stages carrying a valid bit and a payload. en_i low holds every
// stage. Used to balance a unit's logic stages up to its named latency, and by the emotion
// operator to align parameters with the units' results.
module fp_pipe #(
  parameter int unsigned Width = 32,
  parameter int unsigned Depth = 1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             en_i,
  input  logic             valid_i,
  input  logic [Width-1:0] data_i,
  output logic             valid_o,
  output logic [Width-1:0] data_o
);

  if (Depth == 0) begin : gen_wire
    assign valid_o = valid_i;
    assign data_o  = data_i;
  end else begin : gen_regs
    // Packed arrays: Verilator cannot unroll non-blocking assignments to long unpacked arrays.
    logic [Depth-1:0]            valid_q;
    logic [Depth-1:0][Width-1:0] data_q;

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q <= '0;
      end else if (en_i) begin
        valid_q[0] <= valid_i;
        for (int unsigned i = 1; i < Depth; i++) begin
          valid_q[i] <= valid_q[i-1];
        end
      end
    end

    // Payload registers need no reset: a stage's data is meaningful only where its valid is set.
    always_ff @(posedge clk_i) begin
      if (en_i) begin
        data_q[0] <= data_i;
        for (int unsigned i = 1; i < Depth; i++) begin
          data_q[i] <= data_q[i-1];
        end
      end
    end

    assign valid_o = valid_q[Depth-1];
    assign data_o  = data_q[Depth-1];
  end

endmodule
