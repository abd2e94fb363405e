// SPDX-License-Identifier: Apache-2.0
// The diagnosis of a wrong result (docs/design.md §6, "When a result is wrong"): a replay reads
// every stage tap of the RTL back from its dump, equal to the golden model's on the unmutated RTL;
// a wrong value injected at any tap is named by its unit; the scoreboard puts the diagnosis under
// a wrong result's line. (The mutants of tests/rtl_diagnosis_mutation.sh show it on real bugs.)
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "golden/emotion_model.hpp"
#include "tb/contribution_classes.hpp"
#include "tb/emotion_replay.hpp"
#include "tb/mismatch_diagnosis.hpp"
#include "tb/scoreboard.hpp"
#include "tests/test_seed.hpp"

namespace emo::tb {
namespace {

std::vector<Contribution> random_emotion(std::mt19937_64& rng, std::size_t n) {
  std::vector<Contribution> e;
  for (std::size_t k = 0; k < n; ++k) e.push_back(random_contribution(rng));
  return e;
}

// Every tap the replay reads back is the golden model's, in every lane, for emotions of 1 to 6
// contributions: the taps are the right signals at the right cycles.
TEST(EmotionReplay, EveryTapEqualsTheGoldenModelInEveryLane) {
  const std::uint64_t seed = test::test_seed("replay taps");
  std::mt19937_64 rng(seed);
  for (int lane = 0; lane < static_cast<int>(Lanes); ++lane) {
    const std::size_t n = 1 + static_cast<std::size_t>(lane) % MaxContributionsPerEmotion;
    const std::vector<Contribution> e = random_emotion(rng, n);
    const EmotionReplay replay = replay_emotion(e, lane, static_cast<std::uint16_t>(lane));
    ASSERT_TRUE(replay.result_seen) << "lane " << lane;
    EXPECT_EQ(replay.lane, lane);
    EXPECT_EQ(replay.es, golden::emotion_value(e)) << "lane " << lane;
    const std::vector<StageValues> golden = golden_stage_values(e);
    ASSERT_EQ(replay.taps.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t s = 0; s < StageCount; ++s) {
        EXPECT_EQ(replay.taps[k][s], golden[k][s])
            << "lane " << lane << ", contribution " << k + 1 << ", tap " << stage_tap_name(Stage(s))
            << " (seed " << seed << ")";
      }
    }
    EXPECT_FALSE(first_divergence(replay.taps, golden)) << "lane " << lane;
  }
}

// A wrong value at any one tap of any contribution is the first difference, named by its unit
// (and the lane, for the accumulator's stages) on the diagnosis's first line.
TEST(MismatchDiagnosis, NamesTheUnitOfAnInjectedWrongTap) {
  std::mt19937_64 rng(test::test_seed("injected taps"));
  const std::vector<Contribution> e = random_emotion(rng, 3);
  const std::vector<StageValues> golden = golden_stage_values(e);
  const char* const units[StageCount] = {"fp_addsub u_offset in emo_tanh_param",
                                         "fp_mul u_scale in emo_tanh_param",
                                         "fp_mul u_double in emo_tanh",
                                         "fp_exp u_exp in emo_tanh",
                                         "fp_addsub u_minus_one in emo_tanh",
                                         "fp_addsub u_plus_one in emo_tanh",
                                         "fp_div u_quotient in emo_tanh",
                                         "fp_addsub u_shift in emo_tanh_param",
                                         "fp_mul u_gain in emo_tanh_param",
                                         "fp_mul u_weight in emo_contribution",
                                         "the accumulator's lane 5",
                                         "fp_addsub u_accumulator in emo_operator, lane 5"};
  for (std::size_t k = 0; k < e.size(); ++k) {
    for (std::size_t s = 0; s < StageCount; ++s) {
      std::vector<StageValues> rtl = golden;
      rtl[k][s] ^= 1u;  // one ulp off
      const std::optional<StageDivergence> d = first_divergence(rtl, golden);
      ASSERT_TRUE(d);
      EXPECT_EQ(d->contribution, k);
      EXPECT_EQ(d->stage, Stage(s));
      MismatchDiagnosis diagnosis;
      diagnosis.mismatch.lane = 5;
      diagnosis.mismatch.contributions = e;
      diagnosis.replayed = true;
      diagnosis.replay_lane = 5;
      diagnosis.divergence = d;
      const std::string first = diagnosis_lines(diagnosis).front();
      EXPECT_NE(first.find(std::string(units[s])), std::string::npos) << first;
      EXPECT_NE(first.find("of contribution " + std::to_string(k + 1)), std::string::npos) << first;
    }
  }
}

TEST(MismatchDiagnosis, UlpDistance) {
  EXPECT_EQ(ulp_distance(0x3F800000u, 0x3F800000u), 0u);
  EXPECT_EQ(ulp_distance(0x3F800000u, 0x3F800001u), 1u);
  EXPECT_EQ(ulp_distance(0x3F800001u, 0x3F7FFFFFu), 2u);
  EXPECT_EQ(ulp_distance(0x00000000u, 0x80000000u), 0u);  // +0 and -0
  EXPECT_EQ(ulp_distance(0x00000001u, 0x80000001u), 2u);  // the two smallest subnormals
  EXPECT_FALSE(ulp_distance(0x7FC00000u, 0x3F800000u));
}

// The RTL tests' scoreboard explains the first wrong results and only those; every one is counted.
// Here the hardware's "wrong" result is made up, so the replay (on the unmutated RTL) finds the
// emotion right alone and says that the failure needs its neighbours.
TEST(MismatchDiagnosis, TheScoreboardExplainsTheFirstWrongResults) {
  std::mt19937_64 rng(test::test_seed("scoreboard diagnosis"));
  std::vector<std::vector<Contribution>> emotions;
  std::vector<std::uint32_t> expected;
  for (int i = 0; i < 5; ++i) {
    emotions.push_back(random_emotion(rng, 2));
    expected.push_back(golden::emotion_value(emotions.back()));
  }
  EmotionScoreboard board(expected, {0, 0, 0, 0, 0}, {0, 1, 2, 3, 4});
  board.explain_mismatches(replay_explainer(emotions, {0, 1, 2, 3, 4}), 2);
  // Result t left at cycle 1000 + 14 t: the diagnosis says so, and at the tests' dump time.
  for (std::uint16_t t = 0; t < 5; ++t) board.check(0, t, expected[t] ^ 4u, 1000u + 14u * t);
  EXPECT_EQ(board.mismatched(), 5u);
  ASSERT_EQ(board.problems().size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const std::string& p = board.problems()[i];
    const bool explained = i < 2;
    EXPECT_EQ(p.find("diagnosis: emotion " + std::to_string(i)) != std::string::npos, explained)
        << p;
    if (explained) {
      EXPECT_NE(p.find("4 ulps apart"), std::string::npos) << p;
      EXPECT_NE(p.find("it gives the golden result"), std::string::npos) << p;
      EXPECT_NE(p.find("contribution 2: a 0x"), std::string::npos) << p;
      const std::string cycle = std::to_string(1000 + 14 * i);
      const std::string us = std::to_string((1000 + 14 * i) / 1000.0);  // 1 ns a cycle
      EXPECT_NE(p.find("left the processor at clock cycle " + cycle + ", t = " + us + " us"),
                std::string::npos)
          << p;
      EXPECT_EQ(board.mismatches()[i].cycle, 1000u + 14u * i);
    }
  }
}

}  // namespace
}  // namespace emo::tb
