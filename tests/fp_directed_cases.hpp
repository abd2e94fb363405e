// SPDX-License-Identifier: Apache-2.0
// Directed cases whose results IEEE-754 fixes (round to nearest even, subnormals honoured,
// canonical NaN): signed zeros, infinities, invalid operations, ties, the subnormal boundary.
#pragma once

#include <cstdint>
#include <vector>

namespace emo::test {

enum class Op { Add, Sub, Mul, Div, Exp };

struct DirectedCase {
  Op op;
  std::uint32_t a, b, expected;
  const char* what;
};

inline const std::vector<DirectedCase>& directed_cases() {
  static const std::vector<DirectedCase> cases = {
      {Op::Sub, 0x3F800000, 0x3F800000, 0x00000000, "x - x = +0"},
      {Op::Add, 0x80000000, 0x80000000, 0x80000000, "-0 + -0 = -0"},
      {Op::Add, 0x00000000, 0x80000000, 0x00000000, "+0 + -0 = +0"},
      {Op::Sub, 0x80000000, 0x00000000, 0x80000000, "-0 - +0 = -0"},
      {Op::Add, 0xC0400000, 0x40400000, 0x00000000, "-3 + 3 = +0"},
      {Op::Sub, 0x7F800000, 0x7F800000, 0x7FC00000, "inf - inf = NaN"},
      {Op::Add, 0x7F800000, 0xFF800000, 0x7FC00000, "inf + -inf = NaN"},
      {Op::Add, 0x7F800000, 0x7F800000, 0x7F800000, "inf + inf = inf"},
      {Op::Add, 0xFF800000, 0x40A00000, 0xFF800000, "-inf + 5 = -inf"},
      {Op::Sub, 0x40A00000, 0x7F800000, 0xFF800000, "5 - inf = -inf"},
      {Op::Add, 0x7FA00000, 0x3F800000, 0x7FC00000, "sNaN + 1 = canonical NaN"},
      {Op::Add, 0x3F800000, 0xFFC12345, 0x7FC00000, "1 + -NaN = canonical NaN"},
      {Op::Add, 0x7F7FFFFF, 0x7F7FFFFF, 0x7F800000, "max + max overflows"},
      {Op::Add, 0x3F800000, 0x33800000, 0x3F800000, "1 + 2^-24: tie to even, down"},
      {Op::Add, 0x3F800000, 0x34400000, 0x3F800002, "1 + 3*2^-24: tie to even, up"},
      {Op::Add, 0x00000001, 0x00000001, 0x00000002, "subnormal + subnormal"},
      {Op::Sub, 0x00800000, 0x00000001, 0x007FFFFF, "min normal - min subnormal"},
      {Op::Add, 0x007FFFFF, 0x00000001, 0x00800000, "largest subnormal + ulp = min normal"},
      {Op::Mul, 0x00000000, 0x7F800000, 0x7FC00000, "0 * inf = NaN"},
      {Op::Mul, 0x80000000, 0x40A00000, 0x80000000, "-0 * 5 = -0"},
      {Op::Mul, 0xFF800000, 0xC0000000, 0x7F800000, "-inf * -2 = inf"},
      {Op::Mul, 0x00000001, 0x3F000000, 0x00000000, "min subnormal / 2: tie to even 0"},
      {Op::Mul, 0x00000003, 0x3F000000, 0x00000002, "3 min subnormal / 2: tie to even"},
      {Op::Mul, 0x7F7FFFFF, 0x40000000, 0x7F800000, "max * 2 overflows"},
      {Op::Mul, 0x00800000, 0x3F000000, 0x00400000, "min normal / 2 is subnormal"},
      {Op::Mul, 0x00400000, 0x7E800000, 0x3F000000, "2^-127 (subnormal) * 2^126 = 0.5"},
      {Op::Mul, 0x3F800001, 0x3F800001, 0x3F800002, "(1+u)^2 rounds to 1+2u"},
      {Op::Div, 0x3F800000, 0x00000000, 0x7F800000, "1 / +0 = +inf"},
      {Op::Div, 0xBF800000, 0x00000000, 0xFF800000, "-1 / +0 = -inf"},
      {Op::Div, 0x3F800000, 0x80000000, 0xFF800000, "1 / -0 = -inf"},
      {Op::Div, 0x00000000, 0x00000000, 0x7FC00000, "0 / 0 = NaN"},
      {Op::Div, 0x7F800000, 0xFF800000, 0x7FC00000, "inf / -inf = NaN"},
      {Op::Div, 0x3F800000, 0x40400000, 0x3EAAAAAB, "1 / 3"},
      {Op::Div, 0x3F800000, 0x7F800000, 0x00000000, "1 / inf = +0"},
      {Op::Div, 0xBF800000, 0x7F800000, 0x80000000, "-1 / inf = -0"},
      {Op::Div, 0x00800000, 0x40000000, 0x00400000, "min normal / 2 is subnormal"},
      {Op::Div, 0x7F7FFFFF, 0x3F000000, 0x7F800000, "max / 0.5 overflows"},
      {Op::Div, 0x00000001, 0x7F7FFFFF, 0x00000000, "min subnormal / max underflows"},
      {Op::Div, 0x00000001, 0x00000001, 0x3F800000, "subnormal / itself = 1"},
      {Op::Exp, 0x00000000, 0, 0x3F800000, "exp(+0) = 1"},
      {Op::Exp, 0x80000000, 0, 0x3F800000, "exp(-0) = 1"},
      {Op::Exp, 0xFF800000, 0, 0x00000000, "exp(-inf) = +0"},
      {Op::Exp, 0x7F800000, 0, 0x7F800000, "exp(+inf) = +inf"},
      {Op::Exp, 0x7FA00000, 0, 0x7FC00000, "exp(sNaN) = canonical NaN"},
      {Op::Exp, 0xFFC00001, 0, 0x7FC00000, "exp(-NaN) = canonical NaN"},
      {Op::Exp, 0x3F800000, 0, 0x402DF854, "exp(1) = e"},
      {Op::Exp, 0x42B20000, 0, 0x7F800000, "exp(89) overflows"},
      {Op::Exp, 0xC2D00000, 0, 0x00000000, "exp(-104) underflows to +0"},
      {Op::Exp, 0x00000001, 0, 0x3F800000, "exp(min subnormal) = 1"},
      {Op::Exp, 0x337FFFFF, 0, 0x3F800000, "exp(just under 2^-24) = 1"},
      {Op::Exp, 0x33800000, 0, 0x3F800001, "exp(2^-24) is just above the midpoint"},
      {Op::Exp, 0xB3000000, 0, 0x3F800000, "exp(-2^-25) is just above the midpoint"},
      {Op::Exp, 0xB3000001, 0, 0x3F7FFFFF, "exp(-2^-25 (1+u)) = 1 - 2^-24"},
  };
  return cases;
}

}  // namespace emo::test
