// SPDX-License-Identifier: Apache-2.0
#include "golden/emotion_reference.hpp"

#include <cmath>

#include "golden/fp_bits.hpp"

namespace emo::golden {

namespace {
double value(std::uint32_t bits) { return static_cast<double>(float_of(bits)); }
}  // namespace

double reference_tanh_param(const Contribution& c) {
  return (std::tanh((value(c.a) - value(c.x0)) * value(c.dx)) - value(c.y0)) * value(c.dy);
}

double reference_contribution(const Contribution& c) {
  return reference_tanh_param(c) * value(c.w);
}

double reference_emotion(const Contribution* contributions, std::size_t count) {
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) sum += reference_contribution(contributions[i]);
  return sum;
}

}  // namespace emo::golden
