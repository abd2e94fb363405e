// SPDX-License-Identifier: Apache-2.0
// The paper's latencies (Table 5 and §4.2.1, docs/design.md §2): what the RTL is held to cycle by
// cycle. Written out here, not taken from emo_pkg, since the RTL's constants are what is checked.
#pragma once

namespace emo::paper {

// Table 5: the floating-point units' pipeline depths, in cycles.
inline constexpr int PaperAddSubLatency = 14;  // ADD_SUB
inline constexpr int PaperMulLatency = 11;     // MULT
inline constexpr int PaperExpLatency = 17;     // EXP
inline constexpr int PaperDivLatency = 14;     // DIV

// §4.2.1: the tanh block (steps C-F), the parameterised tanh (A-H), the contribution (A-I) and the
// emotion operator with its accumulator (A-J).
inline constexpr int PaperTanhLatency = 56;
inline constexpr int PaperTanhParamLatency = 106;
inline constexpr int PaperContributionLatency = 117;
inline constexpr int PaperOperatorLatency = 131;

}  // namespace emo::paper
