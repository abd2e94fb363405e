// SPDX-License-Identifier: Apache-2.0
// The golden unit models against the correctly rounded MPFR reference, and against IEEE-754's
// directed cases.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "golden/fp_ops.hpp"
#include "golden/fp_reference.hpp"
#include "tb/operand_classes.hpp"
#include "tests/fp_directed_cases.hpp"
#include "tests/hex_text.hpp"
#include "tests/test_seed.hpp"

namespace emo {
namespace {

constexpr int OperandsPerUnit = 1'000'000;

using emo::test::hex;

std::uint32_t golden(test::Op op, std::uint32_t a, std::uint32_t b) {
  switch (op) {
    case test::Op::Add:
      return golden::fp_add(a, b);
    case test::Op::Sub:
      return golden::fp_sub(a, b);
    case test::Op::Mul:
      return golden::fp_mul(a, b);
    case test::Op::Div:
      return golden::fp_div(a, b);
    case test::Op::Exp:
      return golden::fp_exp(a);
  }
  return 0;
}

std::uint32_t reference(golden::Binary32Reference& ref, test::Op op, std::uint32_t a,
                        std::uint32_t b) {
  switch (op) {
    case test::Op::Add:
      return ref.add(a, b);
    case test::Op::Sub:
      return ref.sub(a, b);
    case test::Op::Mul:
      return ref.mul(a, b);
    case test::Op::Div:
      return ref.div(a, b);
    case test::Op::Exp:
      return ref.exp(a);
  }
  return 0;
}

TEST(FpGolden, DirectedCasesMatchIeee) {
  golden::Binary32Reference ref;
  for (const auto& c : test::directed_cases()) {
    EXPECT_EQ(hex(golden(c.op, c.a, c.b)), hex(c.expected)) << "golden: " << c.what;
    EXPECT_EQ(hex(reference(ref, c.op, c.a, c.b)), hex(c.expected)) << "MPFR: " << c.what;
  }
}

void expect_golden_equals_mpfr(test::Op op, tb::UnitKind kind, const char* name) {
  golden::Binary32Reference ref;
  std::mt19937_64 rng(test::test_seed(name));
  int mismatches = 0;
  for (int i = 0; i < OperandsPerUnit; ++i) {
    const auto [a, b] = tb::random_operand_pair(kind, rng);
    const std::uint32_t g = golden(op, a, b), r = reference(ref, op, a, b);
    if (g != r && ++mismatches <= 10) {
      ADD_FAILURE() << name << "(" << hex(a) << ", " << hex(b) << "): golden " << hex(g)
                    << ", MPFR " << hex(r);
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << OperandsPerUnit << " operand pairs";
}

TEST(FpGolden, AddEqualsMpfr) {
  expect_golden_equals_mpfr(test::Op::Add, tb::UnitKind::AddSub, "add");
}
TEST(FpGolden, SubEqualsMpfr) {
  expect_golden_equals_mpfr(test::Op::Sub, tb::UnitKind::AddSub, "sub");
}
TEST(FpGolden, MulEqualsMpfr) {
  expect_golden_equals_mpfr(test::Op::Mul, tb::UnitKind::Mul, "mul");
}
TEST(FpGolden, DivEqualsMpfr) {
  expect_golden_equals_mpfr(test::Op::Div, tb::UnitKind::Div, "div");
}

}  // namespace
}  // namespace emo
