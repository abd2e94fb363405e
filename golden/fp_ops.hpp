// SPDX-License-Identifier: Apache-2.0
// Bit-exact models of the four binary32 units (hdl/fp_addsub, fp_mul, fp_div, fp_exp).
//
// add/sub/mul/div are the host's IEEE-754 binary32 arithmetic (the project is built with
// -ffp-contract=off and without fast-math; SSE honours subnormals), with NaNs made canonical.
// exp models the RTL's own fixed-point algorithm step for step (fp_exp.cpp).
#pragma once

#include <cstdint>

#include "golden/fp_bits.hpp"

namespace emo::golden {

inline std::uint32_t fp_add(std::uint32_t a, std::uint32_t b) {
  return canonical(float_of(a) + float_of(b));
}

inline std::uint32_t fp_sub(std::uint32_t a, std::uint32_t b) {
  return canonical(float_of(a) - float_of(b));
}

inline std::uint32_t fp_mul(std::uint32_t a, std::uint32_t b) {
  return canonical(float_of(a) * float_of(b));
}

inline std::uint32_t fp_div(std::uint32_t a, std::uint32_t b) {
  return canonical(float_of(a) / float_of(b));
}

// e^a, correctly rounded for every input (checked exhaustively against MPFR by the suite).
std::uint32_t fp_exp(std::uint32_t a);

}  // namespace emo::golden
