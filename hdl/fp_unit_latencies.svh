// SPDX-License-Identifier: Apache-2.0
// The latencies of the binary32 units, in register stages: those of the paper's Table 5 (Stratix
// III megafunctions). Included into both fp_pkg and emo_pkg, which derives the operator's
// latencies from them: Yosys resolves no package-qualified name inside a package, so emo_pkg cannot
// read fp_pkg's (docs/design.md §11, "The subset both tools read").
localparam int unsigned AddSubLatency = 14;
localparam int unsigned MulLatency    = 11;
localparam int unsigned DivLatency    = 14;
localparam int unsigned ExpLatency    = 17;
