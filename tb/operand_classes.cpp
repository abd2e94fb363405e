// SPDX-License-Identifier: Apache-2.0
#include "tb/operand_classes.hpp"

#include <algorithm>
#include <cmath>

#include "golden/fp_bits.hpp"

namespace emo::tb {

namespace {

std::uint32_t pack(std::uint32_t sign, std::uint32_t exp_field, std::uint32_t frac) {
  return sign << 31 | (exp_field & 0xFFu) << 23 | (frac & 0x7FFFFFu);
}

std::uint32_t uniform(std::mt19937_64& rng, std::uint32_t lo, std::uint32_t hi) {
  return std::uniform_int_distribution<std::uint32_t>(lo, hi)(rng);
}

std::uint32_t few_bit_fraction(std::mt19937_64& rng) {
  const std::uint32_t bits = uniform(rng, 1, 12);
  return (static_cast<std::uint32_t>(rng()) & ((1u << bits) - 1u)) << (23 - bits);
}

// A normal number whose exponent field is `exp_field` clamped to the normal range, or a
// subnormal when the requested exponent lies below it.
std::uint32_t with_exponent(std::uint32_t sign, int exp_field, std::uint32_t frac) {
  if (exp_field >= 255) exp_field = 254;
  if (exp_field < 1) return pack(sign, 0, (frac | 0x800000u) >> std::min(24, 1 - exp_field));
  return pack(sign, static_cast<std::uint32_t>(exp_field), frac);
}

}  // namespace

std::uint32_t random_operand(OperandClass c, std::mt19937_64& rng) {
  const std::uint32_t sign = rng() & 1u;
  const std::uint32_t frac = static_cast<std::uint32_t>(rng()) & 0x7FFFFFu;
  switch (c) {
    case OperandClass::AnyBits:
      return static_cast<std::uint32_t>(rng());
    case OperandClass::Normal:
      return pack(sign, uniform(rng, 1, 254), frac);
    case OperandClass::Subnormal:
      return pack(sign, 0, frac == 0 ? 1 : frac);
    case OperandClass::Zero:
      return pack(sign, 0, 0);
    case OperandClass::Infinity:
      return pack(sign, 255, 0);
    case OperandClass::Nan:
      return pack(sign, 255, frac == 0 ? 1 : frac);
    case OperandClass::FewBits:
      return pack(sign, uniform(rng, 1, 254), few_bit_fraction(rng));
    case OperandClass::Count:
      break;
  }
  return 0;
}

std::pair<std::uint32_t, std::uint32_t> random_operand_pair(UnitKind unit, std::mt19937_64& rng) {
  auto any_class = [&rng] {
    // Normals dominate, as they do in use; every other class still appears often.
    const std::uint32_t roll = uniform(rng, 0, 15);
    if (roll < 6) return random_operand(OperandClass::Normal, rng);
    if (roll < 8) return random_operand(OperandClass::AnyBits, rng);
    if (roll < 10) return random_operand(OperandClass::FewBits, rng);
    if (roll < 12) return random_operand(OperandClass::Subnormal, rng);
    if (roll < 13) return random_operand(OperandClass::Zero, rng);
    if (roll < 14) return random_operand(OperandClass::Infinity, rng);
    return random_operand(OperandClass::Nan, rng);
  };
  if (rng() & 1u) return {any_class(), any_class()};

  const std::uint32_t a = (rng() & 1u) ? random_operand(OperandClass::Normal, rng)
                                       : random_operand(OperandClass::FewBits, rng);
  const std::uint32_t sign = rng() & 1u;
  const std::uint32_t frac =
      (rng() & 1u) ? static_cast<std::uint32_t>(rng()) & 0x7FFFFFu : few_bit_fraction(rng);
  const int ea = static_cast<int>((a >> 23) & 0xFFu);
  switch (unit) {
    case UnitKind::AddSub: {
      switch (uniform(rng, 0, 4)) {
        case 0:
          return {a, a ^ 0x80000000u};  // exact cancellation
        case 1:
          return {a, (a ^ 0x80000000u) + uniform(rng, 0, 7) - 3};  // near cancellation
        case 2:
          return {a, with_exponent(sign, ea - static_cast<int>(uniform(rng, 0, 27)), frac)};
        case 3: {  // both small: sums and differences in and around the subnormal range
          return {with_exponent(rng() & 1u, static_cast<int>(uniform(rng, 0, 3)), frac),
                  with_exponent(sign, static_cast<int>(uniform(rng, 0, 3)),
                                static_cast<std::uint32_t>(rng()))};
        }
        default:  // both near the top: overflow
          return {pack(rng() & 1u, uniform(rng, 252, 254), frac),
                  pack(sign, uniform(rng, 252, 254), static_cast<std::uint32_t>(rng()))};
      }
    }
    case UnitKind::Mul: {
      // Exponent of the product near the subnormal boundary, deep underflow, or overflow.
      const int target = (rng() & 1u) ? static_cast<int>(uniform(rng, 0, 30)) - 25
                                      : static_cast<int>(uniform(rng, 250, 258));
      const int eb = target - ea + 127;
      return {a, with_exponent(sign, eb, frac)};
    }
    case UnitKind::Div: {
      if (uniform(rng, 0, 3) == 0) {  // exact quotient: a = b * q with a short q
        const std::uint32_t q = pack(0, uniform(rng, 120, 134), few_bit_fraction(rng));
        const std::uint32_t b = random_operand(OperandClass::FewBits, rng);
        return {golden::bits_of(golden::float_of(b) * golden::float_of(q)), b};
      }
      const int target = (rng() & 1u) ? static_cast<int>(uniform(rng, 0, 30)) - 25
                                      : static_cast<int>(uniform(rng, 250, 258));
      const int eb = ea - target + 127;
      return {a, with_exponent(sign, eb, frac)};
    }
  }
  return {a, a};
}

std::uint32_t random_exp_input(std::mt19937_64& rng) {
  const std::uint32_t sign = rng() & 1u;
  const std::uint32_t frac = static_cast<std::uint32_t>(rng()) & 0x7FFFFFu;
  switch (uniform(rng, 0, 5)) {
    case 0:
      return static_cast<std::uint32_t>(rng());
    case 1:  // every exponent that gives a result other than 1, 0 or inf
      return pack(sign, uniform(rng, 127 - 27, 127 + 7), frac);
    case 2: {  // the overflow (88.72), subnormal (-87.34) and underflow (-103.97) thresholds
      static constexpr float Thresholds[] = {88.72283935546875f, -87.33654022216797f,
                                             -103.27892303466797f, -103.97207641601562f};
      const std::uint32_t t = golden::bits_of(Thresholds[uniform(rng, 0, 3)]);
      return t + uniform(rng, 0, 2048) - 1024;
    }
    case 3: {  // around +-2^-24 and +-2^-25, where the result leaves 1
      return pack(sign, uniform(rng, 127 - 26, 127 - 23), frac);
    }
    case 4:
      return random_operand(OperandClass::Subnormal, rng);
    default:
      return pack(sign, uniform(rng, 0, 255), frac);
  }
}

}  // namespace emo::tb
