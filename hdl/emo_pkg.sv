// SPDX-License-Identifier: Apache-2.0
// The figures marked public reach C++ through Verilator (V<model>_emo_pkg.h): the platform and the
// host's contract (core/beat.hpp) are checked against them at compile time, not copied by hand.
//
// Latencies and constants of the emotion operator (docs/design.md §2-§4), derived from the unit
// latencies in the order the datapath composes them.
package emo_pkg;

`include "fp_unit_latencies.svh"

  // Steps C-F: v = 2u, e = exp(v), n = e - 1 and m = e + 1 in parallel, t = n / m.
  localparam int unsigned TanhLatency = MulLatency + ExpLatency + AddSubLatency + DivLatency;
  // Steps A-H: d = a - x0, u = d dx, th(u), t' = t - y0, th* = t' dy.
  localparam int unsigned TanhParamLatency = AddSubLatency + MulLatency + TanhLatency
                                           + AddSubLatency + MulLatency;
  // Step I: c = th* w.
  localparam int unsigned ContributionLatency = TanhParamLatency + MulLatency;
  // Step J: the interleaved accumulator adds c to its lane's sum.
  localparam int unsigned OperatorLatency = ContributionLatency + AddSubLatency;

  // The adder's pipeline is the accumulator's storage: a sum re-enters it AddSubLatency cycles
  // after it left, so that many emotions interleave, one per lane.
  localparam int unsigned Lanes /* verilator public */ = AddSubLatency;

  // Where parameters must arrive, counted from the contribution's input.
  localparam int unsigned DxDelay = AddSubLatency;                               // step B
  localparam int unsigned Y0Delay = AddSubLatency + MulLatency + TanhLatency;    // step G
  localparam int unsigned DyDelay = Y0Delay + AddSubLatency;                     // step H

  localparam logic [31:0] FpOne      = 32'h3F80_0000;
  localparam logic [31:0] FpTwo      = 32'h4000_0000;
  localparam logic [31:0] FpNegZero  = 32'h8000_0000;  // the accumulator's start: exact identity
  // v is clamped to [-32, +32] before exp: e^v then never overflows into inf/inf = NaN, and every
  // other result is unchanged since |v| >= 17.4 already gives exactly +-1.
  localparam logic [30:0] TanhClampMagnitude = 31'h4200_0000;

  localparam int unsigned MaxReplicas /* verilator public */ = 16;
  // emo_processor, from the edge that takes a beat into FIFO-in to the edge after which its
  // results are at FIFO-out's head: one register stage in each FIFO around the operator.
  localparam int unsigned ProcessorLatency /* verilator public */ = OperatorLatency + 2;

  // The parameter table (docs/design.md §6, "The compact stream and the parameter table"): a
  // contribution type's five parameters, held on the chip so that a compact beat carries only the
  // appraisal and an index.
  typedef struct packed {
    logic [31:0] x0, dx, y0, dy, w;
  } param_entry_t;
  localparam int unsigned ParamEntryWidth = 5 * 32;  // $bits(param_entry_t), for Yosys
  // Entries of the table as emo_processor is built by default (its TableDepth).
  localparam int unsigned DefaultTableDepth /* verilator public */ = 256;
  // The table is read as block RAM is: the index registered at FIFO-in's output, the entry out
  // of the RAM's output register one edge later. A compact beat spends that edge in the
  // processor's table stage; a beat in the paper's form skips it.
  localparam int unsigned TableReadLatency = 1;
  localparam int unsigned CompactProcessorLatency /* verilator public */ =
      ProcessorLatency + TableReadLatency;
endpackage
