// SPDX-License-Identifier: Apache-2.0
#include "tb/contribution_classes.hpp"

#include "golden/fp_bits.hpp"

namespace emo::tb {

namespace {

std::uint32_t uniform_float(std::mt19937_64& rng, float lo, float hi) {
  return golden::bits_of(std::uniform_real_distribution<float>(lo, hi)(rng));
}

std::uint32_t pick(std::mt19937_64& rng, std::initializer_list<std::uint32_t> choices) {
  const auto i = std::uniform_int_distribution<std::size_t>(0, choices.size() - 1)(rng);
  return *(choices.begin() + i);
}

constexpr std::uint32_t NegZero = 0x80000000u;
constexpr std::uint32_t MinSubnormal = 0x00000001u;
constexpr std::uint32_t MaxSubnormal = 0x007FFFFFu;
constexpr std::uint32_t MinNormal = 0x00800000u;
constexpr std::uint32_t MaxFinite = 0x7F7FFFFFu;
constexpr std::uint32_t NegInf = 0xFF800000u;
constexpr std::uint32_t QuietNan = 0x7FC00000u;
constexpr std::uint32_t OtherNan = 0xFFA12345u;

}  // namespace

Contribution random_contribution(std::mt19937_64& rng, const ContributionMix& mix) {
  Contribution c;
  // A character as the agent would have it: appraisals in [0, 1] around a threshold x0.
  c.a = uniform_float(rng, 0.0f, 1.0f);
  c.x0 = uniform_float(rng, 0.0f, 1.0f);
  c.dx = uniform_float(rng, 0.5f, 25.0f);
  c.y0 = uniform_float(rng, -1.0f, 1.0f);
  c.dy = uniform_float(rng, 0.25f, 2.0f);
  c.w = uniform_float(rng, -1.0f, 1.0f);
  std::bernoulli_distribution edge(mix.edge_probability), non_finite(mix.non_finite_probability);
  if (!edge(rng)) return c;

  switch (std::uniform_int_distribution<int>(0, 7)(rng)) {
    case 0:
      c.dx = pick(rng, {0u, NegZero});
      break;  // dx = 0
    case 1:
      c.dx = pick(rng, {0x7E967699u, MaxFinite, 0x501502F9u, 0xD01502F9u});
      break;  // huge
    case 2:
      c.dx = pick(rng, {MinSubnormal, MaxSubnormal, MinNormal, 0x0DA24260u});
      break;  // tiny
    case 3:   // appraisal far from x0: tanh saturates at +1 or -1
      c.a = pick(rng, {0x49742400u, 0xC9742400u, 0x42C80000u, 0xC2C80000u});
      break;
    case 4:  // subnormal or underflowing results
      c.w = pick(rng, {MinSubnormal, MaxSubnormal, 0x00012345u, 0x80000101u});
      c.dy = pick(rng, {c.dy, 0x00400000u, MinNormal});
      break;
    case 5:  // y0 = th(...) exactly gives +-0 contributions; large dy overflows
      c.y0 = pick(rng, {0x3F800000u, 0xBF800000u});
      c.dy = pick(rng, {c.dy, MaxFinite});
      break;
    case 6:  // every field drawn from all bit patterns that are finite
      for (std::uint32_t* f : {&c.a, &c.x0, &c.dx, &c.y0, &c.dy, &c.w}) {
        do {
          *f = static_cast<std::uint32_t>(rng());
        } while ((*f & 0x7F800000u) == 0x7F800000u);
      }
      break;
    default:  // random exponents near 1 for the arguments: the tanh block's whole range
      c.dx = golden::bits_of(std::uniform_real_distribution<float>(-60.0f, 60.0f)(rng));
      break;
  }
  if (non_finite(rng)) {
    std::uint32_t* fields[] = {&c.a, &c.x0, &c.dx, &c.y0, &c.dy, &c.w};
    *fields[std::uniform_int_distribution<int>(0, 5)(rng)] =
        pick(rng, {golden::PosInf, NegInf, QuietNan, OtherNan});
  }
  return c;
}

}  // namespace emo::tb
