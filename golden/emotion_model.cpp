// SPDX-License-Identifier: Apache-2.0
#include "golden/emotion_model.hpp"

#include "golden/fp_bits.hpp"
#include "golden/fp_ops.hpp"

namespace emo::golden {

namespace {
constexpr std::uint32_t Two = 0x40000000u;
constexpr std::uint32_t NegativeClampBits = TanhClampBits | 0x80000000u;

// NaN passes through unchanged; comparisons with NaN are false.
std::uint32_t clamp_tanh_argument(std::uint32_t v) {
  const float f = float_of(v);
  if (f > float_of(TanhClampBits)) return TanhClampBits;
  if (f < float_of(NegativeClampBits)) return NegativeClampBits;
  return v;
}
}  // namespace

std::uint32_t tanh_block(std::uint32_t u) {
  const std::uint32_t v = clamp_tanh_argument(fp_mul(u, Two));
  const std::uint32_t e = fp_exp(v);
  return fp_div(fp_sub(e, PosOne), fp_add(e, PosOne));
}

std::uint32_t tanh_param(const Contribution& c) {
  const std::uint32_t u = fp_mul(fp_sub(c.a, c.x0), c.dx);
  return fp_mul(fp_sub(tanh_block(u), c.y0), c.dy);
}

std::uint32_t contribution_value(const Contribution& c) { return fp_mul(tanh_param(c), c.w); }

std::uint32_t emotion_value(const Contribution* contributions, std::size_t count) {
  std::uint32_t sum = AccumulatorStart;
  for (std::size_t i = 0; i < count; ++i) sum = fp_add(sum, contribution_value(contributions[i]));
  return sum;
}

std::vector<std::uint32_t> golden_results(const AttentionCycle& cycle) {
  std::vector<std::uint32_t> results(cycle.emotion_count());
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e)
    results[e] = emotion_value(cycle.contributions_of(e), cycle.contribution_count(e));
  return results;
}

}  // namespace emo::golden
