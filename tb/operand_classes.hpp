// SPDX-License-Identifier: Apache-2.0
// Random binary32 operands drawn from every class a unit must handle: normals across all
// exponents, subnormals, both zeros, infinities, NaNs of any payload, and pairs built to
// overflow, underflow, land on the subnormal boundary, cancel, or give exact rounding ties.
#pragma once

#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace emo::tb {

enum class OperandClass : int {
  AnyBits,  // uniform over all 2^32 patterns
  Normal,   // uniform exponent 1..254
  Subnormal,
  Zero,
  Infinity,
  Nan,
  FewBits,  // significand with only a few leading bits set: exact results and ties
  Count
};

std::uint32_t random_operand(OperandClass c, std::mt19937_64& rng);

enum class UnitKind { AddSub, Mul, Div };

// A pair of operands: half the time two independent classes, otherwise a relation chosen to
// stress `unit` (cancellation and alignment ties for add/sub, exponent sums at the overflow and
// subnormal boundaries for mul and div, exact quotients).
std::pair<std::uint32_t, std::uint32_t> random_operand_pair(UnitKind unit, std::mt19937_64& rng);

// An exp input: every exponent, plus the neighbourhoods of the overflow, subnormal and underflow
// thresholds and of the inputs whose result rounds to 1.
std::uint32_t random_exp_input(std::mt19937_64& rng);

}  // namespace emo::tb
