// SPDX-License-Identifier: Apache-2.0
// Bit-exact golden model of the emotion operator (docs/design.md §2): the exact sequence of rounded
// binary32 operations that hdl/emo_tanh, emo_tanh_param, emo_contribution and emo_operator
// perform, built from the bit-exact unit models.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/contribution.hpp"

namespace emo::golden {

// The accumulator's start value: -0.0 is the exact additive identity, so an emotion of one
// contribution returns that contribution bit for bit.
inline constexpr std::uint32_t AccumulatorStart = 0x80000000u;
// The tanh block clamps v = 2u into [-TanhClamp, +TanhClamp] before exp, so that e^v never
// overflows into inf/inf = NaN; for |v| >= 17.4 the quotient already rounds to exactly +-1.
inline constexpr std::uint32_t TanhClampBits = 0x42000000u;  // 32.0f

// Steps C-F: th(u) = (e^(2u) - 1) / (e^(2u) + 1).
std::uint32_t tanh_block(std::uint32_t u);
// Steps A-H: th*(a) = (th((a - x0) dx) - y0) dy.
std::uint32_t tanh_param(const Contribution& c);
// Step I: w th*(a).
std::uint32_t contribution_value(const Contribution& c);
// Step J over an emotion's contributions, in order, from AccumulatorStart.
std::uint32_t emotion_value(const Contribution* contributions, std::size_t count);

inline std::uint32_t emotion_value(const std::vector<Contribution>& contributions) {
  return emotion_value(contributions.data(), contributions.size());
}

// The bit-exact emotional state of every emotion of a cycle, in order.
std::vector<std::uint32_t> golden_results(const AttentionCycle& cycle);

}  // namespace emo::golden
