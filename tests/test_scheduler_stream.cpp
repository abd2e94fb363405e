// SPDX-License-Identifier: Apache-2.0
// The host stream scheduler: the stream's timing and completeness, results mapping back, the
// chunked emitter, and slot utilization on full-size and smaller cycles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "host/stream_scheduler.hpp"
#include "tests/scheduler_checks.hpp"
#include "tests/test_seed.hpp"
#include "workload/agent/agent_simulator.hpp"

namespace emo {
namespace {

AttentionCycle random_cycle(std::size_t emotions, std::uint64_t seed) {
  workload::SeededRandom random(seed);
  AttentionCycle cycle;
  std::vector<Contribution> cs;
  for (std::size_t e = 0; e < emotions; ++e) {
    cs.assign(1 + random.below(6), Contribution{});
    for (Contribution& c : cs) {
      c.a = static_cast<std::uint32_t>(random.next()) & 0xBF7FFFFFu;  // finite, |x| < 2
      c.x0 = 0x3f000000u;
      c.dx = 0x40400000u;
      c.y0 = 0xbf800000u;
      c.dy = 0x3f000000u;
      c.w = 0x3e99999au;
    }
    cycle.add_emotion(e * 2 + 1, cs);
  }
  return cycle;
}

TEST(SchedulerStream, RandomCycleTimingCompletenessAndFlagsForEveryReplicaCount) {
  const AttentionCycle cycle = random_cycle(3000, test::test_seed("scheduler random cycle"));
  for (int r = 1; r <= 8; ++r) {
    SCOPED_TRACE("R=" + std::to_string(r));
    const host::Schedule schedule = host::make_schedule(cycle, r);
    const std::vector<Beat> beats = host::emit_all_beats(cycle, schedule);
    ASSERT_EQ(beats.size(), schedule.beat_count());
    const test::StreamCheck check = test::check_stream(cycle, beats, r);
    EXPECT_EQ(check.emotions_seen, cycle.emotion_count());
    test::check_results_map_back(cycle, schedule, beats);
  }
}

TEST(SchedulerStream, ScheduleAgreesWithTheBeats) {
  const AttentionCycle cycle = random_cycle(500, test::test_seed("scheduler cycle"));
  const host::Schedule schedule = host::make_schedule(cycle, 3);
  const std::vector<Beat> beats = host::emit_all_beats(cycle, schedule);
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
    const std::uint64_t first = schedule.first_beat_of(cycle, e);
    const Slot& s = beats.at(first).slots[schedule.replica_of(e)];
    EXPECT_TRUE(s.valid && s.first && s.tag == e) << "emotion " << e;
    EXPECT_EQ(static_cast<int>(first % Lanes), schedule.lane_of(e));
    const Slot& l = beats.at(schedule.last_beat_of(cycle, e)).slots[schedule.replica_of(e)];
    EXPECT_TRUE(l.valid && l.last && l.tag == e) << "emotion " << e;
  }
}

TEST(SchedulerStream, ChunkedEmissionEqualsEmittingAllAtOnce) {
  const AttentionCycle cycle = random_cycle(2000, test::test_seed("scheduler cycle"));
  const host::Schedule schedule = host::make_schedule(cycle, 5);
  const std::vector<Beat> all = host::emit_all_beats(cycle, schedule);
  host::BeatEmitter emitter(cycle, schedule);
  std::vector<Beat> buffer(37);  // not a multiple of 14
  std::size_t n = 0;
  while (std::size_t k = emitter.emit(buffer.data(), buffer.size())) {
    for (std::size_t i = 0; i < k; ++i, ++n)
      for (int r = 0; r < 5; ++r) {
        const Slot& a = all.at(n).slots[r];
        const Slot& b = buffer[i].slots[r];
        ASSERT_TRUE(a.valid == b.valid && a.first == b.first && a.last == b.last &&
                    a.tag == b.tag && a.c == b.c)
            << "beat " << n << " slot " << r;
      }
  }
  EXPECT_EQ(n, all.size());
  EXPECT_TRUE(emitter.done());
}

TEST(SchedulerStream, TagsWrapAt65536AndStillMapBack) {
  // 70000 one-contribution emotions on one replica: tags repeat, the mapper uses completion order.
  AttentionCycle cycle;
  Contribution c{0x3f000000u, 0x3f000000u, 0x40400000u, 0xbf800000u, 0x3f000000u, 0x3e99999au};
  for (std::uint32_t e = 0; e < 70000; ++e) {
    c.a = 0x3e000000u + e;
    cycle.add_emotion(e, &c, 1);
  }
  const host::Schedule schedule = host::make_schedule(cycle, 1);
  const std::vector<Beat> beats = host::emit_all_beats(cycle, schedule);
  host::ResultMapper mapper(cycle, schedule);
  std::size_t n_results = 0;
  for (std::size_t n = 0; n < beats.size(); ++n) {
    const Slot& s = beats[n].slots[0];
    if (!s.valid) continue;
    const std::uint32_t e = mapper.resolve(0, s.tag);
    ASSERT_EQ(e & 0xFFFFu, s.tag);
    ASSERT_TRUE(cycle.contributions_of(e)[0] == s.c) << "beat " << n;
    ++n_results;
  }
  EXPECT_EQ(n_results, 70000u);
  EXPECT_THROW(mapper.resolve(0, 5), std::out_of_range);
}

TEST(SchedulerStream, EdgeCases) {
  AttentionCycle empty;
  const host::Schedule s = host::make_schedule(empty, 4);
  EXPECT_EQ(s.beat_count(), 0u);
  EXPECT_TRUE(host::emit_all_beats(empty, s).empty());
  EXPECT_THROW(host::make_schedule(empty, 0), std::invalid_argument);
  EXPECT_THROW(host::make_schedule(empty, MaxReplicas + 1), std::invalid_argument);
  AttentionCycle bad;
  bad.add_emotion(1, std::vector<Contribution>(7));
  EXPECT_THROW(host::make_schedule(bad, 1), std::invalid_argument);
  AttentionCycle one;
  one.add_emotion(9, std::vector<Contribution>(3));
  const host::Schedule s1 = host::make_schedule(one, 8);
  EXPECT_EQ(s1.beat_count(), 29u);  // beats 0, 14, 28 of lane 0
  test::check_stream(one, host::emit_all_beats(one, s1), 8);
}

// The largest queue is at most one emotion above the ideal share.
TEST(SchedulerStream, BalanceBound) {
  const AttentionCycle cycle = random_cycle(20000, test::test_seed("scheduler cycle"));
  for (int r = 1; r <= 16; ++r) {
    const host::Schedule s = host::make_schedule(cycle, r);
    const std::uint64_t queues = static_cast<std::uint64_t>(r) * Lanes;
    const std::uint64_t share = (cycle.contribution_count() + queues - 1) / queues;
    EXPECT_LE(s.largest_queue(), share + MaxContributionsPerEmotion - 1) << "R=" << r;
    EXPECT_EQ(s.contribution_count(), cycle.contribution_count());
  }
}

// Returns the worst utilization over R = 1..8.
double expect_utilization(const AttentionCycle& cycle, double bound, const std::string& what) {
  double worst = 1.0;
  for (int r = 1; r <= 8; ++r) {
    const host::Schedule s = host::make_schedule(cycle, r);
    // Independent of the schedule's own figure: contributions / (beats x R).
    const double u =
        static_cast<double>(cycle.contribution_count()) / (static_cast<double>(s.beat_count()) * r);
    EXPECT_DOUBLE_EQ(u, s.utilization());
    EXPECT_GE(u, bound) << what << " R=" << r;
    worst = std::min(worst, u);
  }
  return worst;
}

// README and docs/results.md: 99.938 % at worst over cycle 0 of the 27 scenarios, full size, R = 1
// to 8, on seed 1; other seeds give 99.937 to 99.938 %, so a seed's sample is held to 99.93 %.
constexpr double FullSizeWorstUtilization = 0.9993;

TEST(SchedulerUtilization, FullSizeComplexRelaxedFastCycle) {
  const std::uint64_t seed = test::test_seed("utilization complex/relaxed/2.0");
  workload::AgentSimulator agent(paper::parse_scenario("complex/relaxed/2.0"),
                                 workload::default_character(), seed);
  expect_utilization(agent.cycle(), FullSizeWorstUtilization, "complex/relaxed/2.0 cycle 0");
  agent.advance();
  expect_utilization(agent.cycle(), FullSizeWorstUtilization, "complex/relaxed/2.0 cycle 1");
}

// Cycle 0 of every scenario of one complexity, as `make traces` and `emosched utilization
// --scenario all` measure them; one test per complexity keeps each within a few seconds.
class SchedulerUtilizationEveryScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(SchedulerUtilizationEveryScenario, FullSizeCycleZeroForOneToEightReplicas) {
  const std::uint64_t seed = test::test_seed("utilization of every " + GetParam() + " scenario");
  double worst = 1.0;
  int scenarios = 0;
  for (const paper::Scenario& scenario : paper::all_scenarios()) {
    if (scenario.name().rfind(GetParam() + "/", 0) != 0) continue;
    ++scenarios;
    workload::AgentSimulator agent(scenario, workload::default_character(), seed);
    worst = std::min(worst, expect_utilization(agent.cycle(), FullSizeWorstUtilization,
                                               scenario.name() + " cycle 0"));
  }
  EXPECT_EQ(scenarios, 9);
  std::printf("%s scenarios, cycle 0, R = 1..8: worst slot utilization %.4f %%\n",
              GetParam().c_str(), 100 * worst);
}

INSTANTIATE_TEST_SUITE_P(Complexities, SchedulerUtilizationEveryScenario,
                         ::testing::Values("simple", "normal", "complex"),
                         [](const auto& info) { return info.param; });

TEST(SchedulerUtilization, SmallerCyclesForEveryReplicaCount) {
  // 100 k contributions, a twentieth of a complex cycle: still at least 99 % for R = 1..8.
  workload::AgentSimulator agent(paper::parse_scenario("normal/normal/1.0"),
                                 workload::default_character(),
                                 test::test_seed("utilization normal/normal/1.0 at 100 k"), 100000);
  expect_utilization(agent.cycle(), 0.99, "normal/normal/1.0 at 100k");
  expect_utilization(random_cycle(40000, test::test_seed("utilization random cycle")), 0.99,
                     "random 40000 emotions");
}

}  // namespace
}  // namespace emo

// EMOCOSIM_SEED's text: a whole unsigned 64-bit number, decimal or 0x hex; anything else refused.
TEST(TestSeed, EmocosimSeedIsAWholeNumberOrRefused) {
  EXPECT_EQ(emo::test::parse_seed("42"), 42u);
  EXPECT_EQ(emo::test::parse_seed("0x10"), 16u);
  EXPECT_EQ(emo::test::parse_seed("18446744073709551615"), 18446744073709551615ull);
  for (const char* bad : {"", "-1", "+3", "12abc", "abc", "18446744073709551616", " 7"}) {
    EXPECT_THROW(emo::test::parse_seed(bad), std::invalid_argument) << "'" << bad << "'";
  }
}
