// SPDX-License-Identifier: Apache-2.0
// The Verilated units: latency counted in clock edges, one result per cycle, stalls that change
// nothing, and bit-exact agreement with the golden models on a million operands each.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "tb/operand_classes.hpp"
#include "tb/stall_pattern.hpp"
#include "tests/fp_directed_cases.hpp"
#include "tests/hex_text.hpp"
#include "tests/test_seed.hpp"
#include "verilated/unit_harness.hpp"

namespace emo::tb {
namespace {

constexpr int OperandsPerUnit = 1'000'000;

using emo::test::hex;

// Operand pairs for a binary unit; add/sub also draws the operation.
std::vector<verilated::FpOperands> random_pairs(UnitKind kind, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<verilated::FpOperands> ops(n);
  for (auto& op : ops) {
    std::tie(op.a, op.b) = random_operand_pair(kind, rng);
    if (kind == UnitKind::AddSub) op.sub = rng() & 1u;
  }
  return ops;
}

// The binary units draw operand pairs of their own kind.
template <class Unit>
constexpr UnitKind BinaryKind = UnitKind::AddSub;
template <>
constexpr UnitKind BinaryKind<verilated::MulUnit> = UnitKind::Mul;
template <>
constexpr UnitKind BinaryKind<verilated::DivUnit> = UnitKind::Div;

template <class Unit>
std::vector<verilated::FpOperands> random_operands(std::size_t n, std::uint64_t seed) {
  return random_pairs(BinaryKind<Unit>, n, seed);
}

template <>
std::vector<verilated::FpOperands> random_operands<verilated::ExpUnit>(std::size_t n,
                                                                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<verilated::FpOperands> ops(n);
  // A sweep over every exponent field first, then random inputs of every class.
  std::size_t i = 0;
  for (std::uint32_t e = 0; e < 256 && i < n; ++e) {
    for (std::uint32_t sign = 0; sign < 2 && i < n; ++sign) {
      ops[i++].a = sign << 31 | e << 23 | (static_cast<std::uint32_t>(rng()) & 0x7FFFFFu);
    }
  }
  for (; i < n; ++i) ops[i].a = random_exp_input(rng);
  return ops;
}

template <class Unit>
std::vector<verilated::FpOperands> directed_operands() {
  std::vector<verilated::FpOperands> ops;
  for (const auto& c : emo::test::directed_cases()) {
    const bool is_exp = c.op == emo::test::Op::Exp;
    const bool is_addsub = c.op == emo::test::Op::Add || c.op == emo::test::Op::Sub;
    const bool mine = (std::is_same_v<Unit, verilated::ExpUnit> && is_exp) ||
                      (std::is_same_v<Unit, verilated::AddSubUnit> && is_addsub) ||
                      (std::is_same_v<Unit, verilated::MulUnit> && c.op == emo::test::Op::Mul) ||
                      (std::is_same_v<Unit, verilated::DivUnit> && c.op == emo::test::Op::Div);
    if (mine) ops.push_back({c.a, c.b, c.op == emo::test::Op::Sub});
  }
  return ops;
}

template <class Unit>
class FpUnitRtl : public ::testing::Test {};

using Units = ::testing::Types<verilated::AddSubUnit, verilated::MulUnit, verilated::DivUnit,
                               verilated::ExpUnit>;
TYPED_TEST_SUITE(FpUnitRtl, Units);

template <class Unit, class EnableSource>
int measured_latency(EnableSource&& enable) {
  return verilated::measure_latency<typename Unit::Model>(
      [](typename Unit::Model& m) {
        Unit::drive(m, {0x3F800000, 0x40000000, false});
      },
      enable);
}

TYPED_TEST(FpUnitRtl, LatencyEqualsPaperTable5) {
  EXPECT_EQ(measured_latency<TypeParam>(always_enabled), TypeParam::PaperLatency);
}

TYPED_TEST(FpUnitRtl, LatencyCountsOnlyEnabledCycles) {
  RandomStalls stalls(test::test_seed(std::string(TypeParam::Name) + " latency stalls"), 3, 5);
  EXPECT_EQ(measured_latency<TypeParam>(stalls), TypeParam::PaperLatency);
}

TYPED_TEST(FpUnitRtl, OneResultPerCycle) {
  const auto ops = random_operands<TypeParam>(1000, 7);
  verilated::UnitHarness<TypeParam> h;
  const auto results = h.stream(ops, always_enabled);
  // The first result needs L-1 edges after the first sample edge; each further one, one edge.
  EXPECT_EQ(h.edges(), ops.size() + TypeParam::PaperLatency - 1);
  ASSERT_EQ(results.size(), ops.size());
}

TYPED_TEST(FpUnitRtl, DirectedCasesMatchGolden) {
  const auto ops = directed_operands<TypeParam>();
  ASSERT_FALSE(ops.empty());
  verilated::UnitHarness<TypeParam> h;
  const auto results = h.stream(ops, always_enabled);
  ASSERT_EQ(results.size(), ops.size());
  for (std::size_t i = 0; i < ops.size(); ++i) {
    EXPECT_EQ(hex(results[i]), hex(TypeParam::golden(ops[i])))
        << TypeParam::Name << "(" << hex(ops[i].a) << ", " << hex(ops[i].b) << ")";
  }
}

TYPED_TEST(FpUnitRtl, MillionOperandsBitExactWithGolden) {
  const auto ops = random_operands<TypeParam>(
      OperandsPerUnit, test::test_seed(std::string(TypeParam::Name) + " operands"));
  verilated::UnitHarness<TypeParam> h;
  const auto results = h.stream(ops, always_enabled);
  ASSERT_EQ(results.size(), ops.size());
  int mismatches = 0;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const std::uint32_t expected = TypeParam::golden(ops[i]);
    if (results[i] != expected && ++mismatches <= 10) {
      ADD_FAILURE() << TypeParam::Name << (ops[i].sub ? " sub" : "") << "(" << hex(ops[i].a) << ", "
                    << hex(ops[i].b) << "): RTL " << hex(results[i]) << ", golden "
                    << hex(expected);
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << ops.size();
}

TYPED_TEST(FpUnitRtl, RandomStallsChangeNoResult) {
  const auto ops = random_operands<TypeParam>(
      50'000, test::test_seed(std::string(TypeParam::Name) + " stalled operands"));
  verilated::UnitHarness<TypeParam> smooth;
  const auto expected = smooth.stream(ops, always_enabled);
  verilated::UnitHarness<TypeParam> stalled;
  RandomStalls stalls(test::test_seed(std::string(TypeParam::Name) + " stall pattern"), 40, 25);
  const auto results = stalled.stream(ops, stalls);
  EXPECT_GT(stalled.edges(), smooth.edges() + ops.size() / 4) << "stalls did happen";
  ASSERT_EQ(results.size(), expected.size());
  for (std::size_t i = 0; i < ops.size(); ++i) {
    ASSERT_EQ(hex(results[i]), hex(expected[i])) << "result " << i;
  }
}

}  // namespace
}  // namespace emo::tb
