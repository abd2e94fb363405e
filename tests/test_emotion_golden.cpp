// SPDX-License-Identifier: Apache-2.0
// The golden emotion model: the tanh block's special rules, the accumulator's identity, the
// batch path (the vectorised kernel) against the scalar path, and the distance to the
// double-precision reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "golden/emotion_batch.hpp"
#include "golden/emotion_model.hpp"
#include "golden/emotion_reference.hpp"
#include "golden/fp_bits.hpp"
#include "tb/contribution_classes.hpp"
#include "tests/hex_text.hpp"
#include "tests/test_seed.hpp"

namespace emo {
namespace {

using emo::test::hex;

TEST(EmotionGolden, TanhSaturatesToExactlyOneInsteadOfNan) {
  EXPECT_EQ(hex(golden::tanh_block(golden::bits_of(100.0f))), "0x3F800000");
  EXPECT_EQ(hex(golden::tanh_block(golden::bits_of(-100.0f))), "0xBF800000");
  EXPECT_EQ(hex(golden::tanh_block(golden::PosInf)), "0x3F800000");
  EXPECT_EQ(hex(golden::tanh_block(0xFF800000u)), "0xBF800000");
  EXPECT_EQ(hex(golden::tanh_block(0x7FA00000u)), "0x7FC00000");
  EXPECT_EQ(hex(golden::tanh_block(0u)), "0x00000000");
  // Below the clamp the plain formula already rounds to +-1.
  EXPECT_EQ(hex(golden::tanh_block(golden::bits_of(9.0f))), "0x3F800000");
  EXPECT_EQ(hex(golden::tanh_block(golden::bits_of(-9.0f))), "0xBF800000");
}

TEST(EmotionGolden, AppraisalAtThresholdGivesMinusY0TimesDy) {
  const Contribution c{golden::bits_of(0.5f),  golden::bits_of(0.5f), golden::bits_of(7.0f),
                       golden::bits_of(0.25f), golden::bits_of(2.0f), golden::bits_of(0.75f)};
  EXPECT_EQ(golden::float_of(golden::tanh_param(c)), -0.5f);
  EXPECT_EQ(golden::float_of(golden::contribution_value(c)), -0.375f);
}

TEST(EmotionGolden, OneContributionEmotionIsItsContributionBitForBit) {
  std::mt19937_64 rng(test::test_seed("single-contribution emotions"));
  int checked_negative_zero = 0;
  for (int i = 0; i < 100000; ++i) {
    Contribution c = tb::random_contribution(rng);
    if (i % 100 == 0) c.w = 0x80000000u;  // a -0 contribution must stay -0
    const std::uint32_t value = golden::contribution_value(c);
    if (value == 0x80000000u) ++checked_negative_zero;
    ASSERT_EQ(hex(golden::emotion_value(&c, 1)), hex(value));
  }
  EXPECT_GT(checked_negative_zero, 0);
}

TEST(EmotionGolden, BatchPathEqualsScalarModel) {
  std::mt19937_64 rng(test::test_seed("batch emotions"));
  std::uniform_int_distribution<int> size(1, 6);
  golden::ContributionBatch batch;
  std::vector<std::uint32_t> scalar;
  std::vector<Contribution> e;
  while (batch.contributions() < 1'000'000) {
    e.resize(static_cast<std::size_t>(size(rng)));
    for (auto& c : e) c = tb::random_contribution(rng, {0.3, 0.05});
    batch.add_emotion(e.data(), e.size());
    scalar.push_back(golden::emotion_value(e));
  }
  const auto batched = golden::batch_emotion_values(batch);
  ASSERT_EQ(batched.size(), scalar.size());
  int mismatches = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    if (batched[i] != scalar[i] && ++mismatches <= 10) {
      ADD_FAILURE() << "emotion " << i << ": batch " << hex(batched[i]) << ", scalar "
                    << hex(scalar[i]);
    }
  }
  EXPECT_EQ(mismatches, 0);
}

// The binary32 tanh block is within a few ulps of 1 of the true tanh everywhere (absolute): a
// wrong operation order or a broken exp would be far off.
TEST(EmotionGolden, TanhBlockIsCloseToTanhInAbsoluteTerms) {
  double worst = 0.0;
  for (int i = -200000; i <= 200000; ++i) {
    const float u = static_cast<float>(i) / 20000.0f;
    worst = std::max(
        worst,
        std::fabs(static_cast<double>(golden::float_of(golden::tanh_block(golden::bits_of(u)))) -
                  std::tanh(static_cast<double>(u))));
  }
  EXPECT_LT(worst, 3 * 0x1p-24);
  EXPECT_GT(worst, 0.0) << "binary32 evaluation cannot be exact everywhere";
}

}  // namespace
}  // namespace emo
