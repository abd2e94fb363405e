// SPDX-License-Identifier: Apache-2.0
// A delay line of Depth register stages carrying a valid bit and a payload; en_i low holds every
// stage. Balances a unit's logic stages up to its named latency, and aligns the emotion
// operator's parameters with the units' results (the paper's "FIFO queues to adjust the
// latencies").
//
// Short lines are shift registers. Long ones keep the payload in a ring of Depth-1 entries
// read into an output register, as an FPGA would in block RAM: the same timing, and a
// simulation cost that does not grow with Depth. Valid bits shift and are reset; a data-only
// line (CarryValid 0: the operator's parameter and mark delay lines, whose valid nothing reads)
// has no valid chain, and its valid_o is low.
module fp_pipe #(
  parameter int unsigned Width      = 32,
  parameter int unsigned Depth      = 1,
  parameter bit          CarryValid = 1'b1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             en_i,
  input  logic             valid_i,
  input  logic [Width-1:0] data_i,
  output logic             valid_o,
  output logic [Width-1:0] data_o
);

  localparam int unsigned RingMinDepth = 4;

  if (Depth == 0) begin : gen_wire
    assign valid_o = valid_i;
    assign data_o  = data_i;
  end else begin : gen_regs
    if (CarryValid) begin : gen_valid
      // Packed: Verilator cannot unroll non-blocking assignments to long unpacked arrays.
      logic [Depth-1:0] valid_q;

      always_ff @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          valid_q <= '0;
        end else if (en_i) begin
          // One shift of the whole vector: a simulator then moves every bit at once.
          valid_q <= (valid_q << 1) | Depth'(valid_i);
        end
      end
      assign valid_o = valid_q[Depth-1];
    end else begin : gen_data_only
      logic unused_valid;
      assign unused_valid = valid_i;
      assign valid_o      = 1'b0;
    end

    // Payload registers need no reset: a stage's data means something only where valid is set.
    if (Depth < RingMinDepth) begin : gen_shift
      // Stage i in bits [i*Width +: Width]; one shift of the whole vector moves every stage.
      logic [Depth*Width-1:0] data_q;

      always_ff @(posedge clk_i) begin
        if (en_i) data_q <= (data_q << Width) | (Depth * Width)'(data_i);
      end
      assign data_o = data_q[(Depth-1)*Width +: Width];
    end else begin : gen_ring
      localparam int unsigned RingSize = Depth - 1;
      localparam int unsigned PtrWidth = $clog2(RingSize);

      logic [Width-1:0]    ring_q [RingSize];
      logic [PtrWidth-1:0] ptr_q;
      logic [Width-1:0]    data_q;

      always_ff @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) begin
          ptr_q <= '0;
        end else if (en_i) begin
          ptr_q <= (ptr_q == PtrWidth'(RingSize - 1)) ? '0 : ptr_q + 1'b1;
        end
      end

      // A value written at ring slot p is read back RingSize enabled edges later, into data_q.
      always_ff @(posedge clk_i) begin
        if (en_i) begin
          data_q        <= ring_q[ptr_q];
          ring_q[ptr_q] <= data_i;
        end
      end
      assign data_o = data_q;
    end
  end

endmodule
