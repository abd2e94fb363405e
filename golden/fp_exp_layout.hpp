// SPDX-License-Identifier: Apache-2.0
// Shape of the exp unit's tables (see fp_exp_model.hpp for the algorithm).
#pragma once

namespace emo::exp_tables {

// Table 1: e^((i - T1Offset) / 2^T1StepLog2) in Q63, rounded to nearest.
inline constexpr int T1Offset = 48;
inline constexpr int T1Size = 96;
inline constexpr int T1StepLog2 = 7;
// Table 2: e^(j / 2^T2StepLog2) in Q63, rounded to nearest.
inline constexpr int T2Size = 128;
inline constexpr int T2StepLog2 = 14;

}  // namespace emo::exp_tables
