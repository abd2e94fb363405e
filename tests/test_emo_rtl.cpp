// SPDX-License-Identifier: Apache-2.0
// The emotion RTL (docs/design.md §2-§4): latencies counted on the modules themselves, bit-exact
// agreement with the golden emotion model, and the processor under backpressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "Vemo_contribution.h"
#include "Vemo_operator.h"
#include "Vemo_tanh.h"
#include "Vemo_tanh_param.h"
#include "core/parameter_table.hpp"
#include "golden/emotion_model.hpp"
#include "tb/contribution_classes.hpp"
#include "tb/emotion_replay.hpp"
#include "tb/emotion_stream.hpp"
#include "tb/latency_probe.hpp"
#include "tb/scoreboard.hpp"
#include "tb/stall_pattern.hpp"
#include "tests/hex_text.hpp"
#include "tests/test_seed.hpp"
#include "verilated/clocked_model.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"
#include "verilated/rtl_constants.hpp"

namespace emo::tb {
namespace {

using emo::test::hex;

// The module's latency with its enable always on and with random stalls (seeded by `what`).
template <class Model, class Present>
void expect_latency(Present present, int expected, const char* what) {
  EXPECT_EQ(verilated::measure_latency<Model>(present, always_enabled), expected) << what;
  RandomStalls stalls(test::test_seed(what), 4, 6);
  EXPECT_EQ(verilated::measure_latency<Model>(present, stalls), expected) << what << ", stalled";
}

TEST(EmoRtlLatency, TanhIs56) {
  expect_latency<Vemo_tanh>([](Vemo_tanh& m) { m.u_i = 0x3F000000u; }, PaperTanhLatency,
                            "tanh latency stalls");
}

TEST(EmoRtlLatency, TanhParamIs106) {
  expect_latency<Vemo_tanh_param>(
      [](Vemo_tanh_param& m) { drive_contribution(m, ProbeContribution); }, PaperTanhParamLatency,
      "tanh_param latency stalls");
}

TEST(EmoRtlLatency, ContributionIs117) {
  expect_latency<Vemo_contribution>(
      [](Vemo_contribution& m) { drive_contribution(m, ProbeContribution); },
      PaperContributionLatency, "contribution latency stalls");
}

TEST(EmoRtlLatency, OperatorIs131AfterLast) {
  expect_latency<Vemo_operator>(
      [](Vemo_operator& m) {
        drive_contribution(m, ProbeContribution);
        m.first_i = 1;
        m.last_i = 1;
        m.tag_i = 0x1234;
      },
      PaperOperatorLatency, "operator latency stalls");
}

// An emotion of three contributions 14 cycles apart: the result leaves 131 cycles after the last.
TEST(EmoRtlLatency, OperatorResultFollowsTheLastContribution) {
  verilated::ClockedModel<Vemo_operator> h("operator");
  auto& m = h.model();
  int first_result_edge = -1;
  for (int edge = 1; edge <= 250 && first_result_edge < 0; ++edge) {
    const int k = (edge - 1) / Lanes;
    const bool sends = (edge - 1) % Lanes == 0 && k < 3;
    m.valid_i = sends;
    m.first_i = sends && k == 0;
    m.last_i = sends && k == 2;
    m.tag_i = 7;
    drive_contribution(m, ProbeContribution);
    h.tick();
    if (m.valid_o) {
      first_result_edge = edge;
      EXPECT_EQ(m.tag_o, 7);
      const std::vector<Contribution> three(3, ProbeContribution);
      EXPECT_EQ(hex(m.es_o), hex(golden::emotion_value(three)));
    }
  }
  EXPECT_EQ(first_result_edge, 2 * Lanes + PaperOperatorLatency);
}

TEST(EmoRtlLatency, ProcessorEndToEndForEveryReplicaCount) {
  for (int replicas : verilated::runnable_replica_counts()) {
    const auto results = run_probe_beat(replicas, ProbeContribution);
    ASSERT_EQ(results.size(), static_cast<std::size_t>(replicas)) << replicas << " replicas";
    for (const auto& r : results) {
      // Accepted at edge 1; handed over at the L-th edge after it.
      EXPECT_EQ(r.cycle - 1, static_cast<std::uint64_t>(PaperOperatorLatency + ProcessorFifoStages))
          << replicas << " replicas, replica " << r.replica;
      EXPECT_EQ(r.tag, r.replica);
      EXPECT_EQ(hex(r.es), hex(golden::contribution_value(ProbeContribution)));
    }
  }
}

TEST(EmoRtlLatency, ACompactBeatAddsTheTableReadForEveryReplicaCount) {
  for (int replicas : verilated::runnable_replica_counts()) {
    const auto results = run_probe_beat(replicas, ProbeContribution, true);
    ASSERT_EQ(results.size(), static_cast<std::size_t>(replicas)) << replicas << " replicas";
    for (const auto& r : results) {
      EXPECT_EQ(r.cycle - 1,
                static_cast<std::uint64_t>(PaperOperatorLatency + ProcessorFifoStages + 1))
          << replicas << " replicas, replica " << r.replica;
      EXPECT_EQ(hex(r.es), hex(golden::contribution_value(ProbeContribution)));
    }
  }
  EXPECT_EQ(verilated::compact_processor_latency_cycles(),
            verilated::processor_latency_cycles() + 1);
}

TEST(EmoRtlBitExact, ContributionOnAMillionInputs) {
  constexpr int Count = 1'000'000;
  std::mt19937_64 rng(test::test_seed("contribution inputs"));
  std::vector<Contribution> inputs(Count);
  for (auto& c : inputs) c = random_contribution(rng);
  verilated::ClockedModel<Vemo_contribution> h("contribution");
  auto& m = h.model();
  std::size_t next = 0, got = 0;
  int mismatches = 0;
  while (got < inputs.size()) {
    m.valid_i = next < inputs.size();
    if (next < inputs.size()) drive_contribution(m, inputs[next++]);
    h.tick();
    if (!m.valid_o) continue;
    const Contribution& c = inputs[got++];
    const std::uint32_t expected = golden::contribution_value(c);
    if (m.c_o != expected && ++mismatches <= 10) {
      ADD_FAILURE() << "contribution a=" << hex(c.a) << " x0=" << hex(c.x0) << " dx=" << hex(c.dx)
                    << " y0=" << hex(c.y0) << " dy=" << hex(c.dy) << " w=" << hex(c.w) << ": RTL "
                    << hex(m.c_o) << ", golden " << hex(expected);
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << Count;
}

struct EmotionSet {
  EmotionList emotions;
  std::vector<std::uint32_t> golden;
};

// `single_share`: fraction of emotions with exactly one contribution; the rest have 1 to 6.
EmotionSet random_emotions(std::size_t count, double single_share, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution single(single_share);
  std::uniform_int_distribution<int> size(1, static_cast<int>(MaxContributionsPerEmotion));
  EmotionSet set;
  set.emotions.resize(count);
  set.golden.resize(count);
  for (std::size_t e = 0; e < count; ++e) {
    const int n = single(rng) ? 1 : size(rng);
    for (int i = 0; i < n; ++i) set.emotions[e].push_back(random_contribution(rng));
    set.golden[e] = golden::emotion_value(set.emotions[e]);
  }
  return set;
}

EmotionScoreboard scoreboard_for(const EmotionSet& set, const EmotionStream& stream) {
  std::vector<int> replica;
  std::vector<std::uint16_t> tag;
  for (const auto& p : stream.placement) {
    replica.push_back(p.replica);
    tag.push_back(p.tag);
  }
  std::vector<int> lanes;
  for (const auto& p : stream.placement) lanes.push_back(p.lane);
  EmotionScoreboard board(set.golden, replica, tag);
  // A wrong result comes with its diagnosis: the emotion replayed alone, its first stage that
  // parts from the golden model named (docs/design.md §6, "When a result is wrong").
  board.explain_mismatches(replay_explainer(set.emotions, std::move(lanes)));
  return board;
}

// ProcessorResult counts edges from 1; the scoreboard, as a dump does, from 0.
void check_result(EmotionScoreboard& board, const verilated::ProcessorResult& r) {
  board.check(r.replica, r.tag, r.es, r.cycle - 1);
}

void expect_all_matched(const EmotionScoreboard& board, const std::string& what) {
  EXPECT_TRUE(board.all_matched())
      << what << ": " << board.matched() << " matched, " << board.mismatched() << " mismatched, "
      << board.unexpected() << " unexpected, " << board.missing() << " missing";
  for (const auto& p : board.problems()) ADD_FAILURE() << what << ": " << p;
}

// The most consecutive emotions of the stream that share one (replica, lane).
std::size_t longest_same_lane_run(const EmotionStream& stream) {
  std::size_t longest = 0, run = 0;
  for (std::size_t e = 0; e < stream.placement.size(); ++e) {
    const bool same = e > 0 && stream.placement[e].replica == stream.placement[e - 1].replica &&
                      stream.placement[e].lane == stream.placement[e - 1].lane;
    run = same ? run + 1 : 1;
    longest = std::max(longest, run);
  }
  return longest;
}

// Drives emo_operator directly: beat n at enabled cycle n, en_i from `enable`. Returns the
// stream's longest same-lane run.
template <class EnableSource>
std::size_t run_operator(const EmotionSet& set, const StreamShape& shape, std::uint64_t seed,
                         EnableSource&& enable, const std::string& what) {
  const EmotionStream stream = build_emotion_stream(set.emotions, 1, shape, seed);
  EmotionScoreboard board = scoreboard_for(set, stream);
  verilated::ClockedModel<Vemo_operator> h("operator");
  auto& m = h.model();
  std::size_t next = 0;
  const std::uint64_t limit = (stream.beats.size() + 1000) * 40;
  while (board.matched() + board.mismatched() + board.unexpected() < set.emotions.size() &&
         h.edges() < limit) {
    const bool en = enable();
    m.en_i = en;
    const Slot* s = next < stream.beats.size() ? &stream.beats[next].slots[0] : nullptr;
    m.valid_i = s != nullptr && s->valid;
    m.first_i = s != nullptr && s->first;
    m.last_i = s != nullptr && s->last;
    m.tag_i = s != nullptr ? s->tag : 0;
    if (s != nullptr) drive_contribution(m, s->c);
    h.tick();
    if (!en) continue;
    ++next;
    if (m.valid_o) board.check(0, m.tag_o, m.es_o, h.edges() - 1);
  }
  expect_all_matched(board, what);
  return longest_same_lane_run(stream);
}

TEST(EmoRtlBitExact, OperatorAllLanesBusy) {
  const auto set = random_emotions(100'000, 0.0, test::test_seed("operator dense emotions"));
  run_operator(set, {}, test::test_seed("operator stream"), always_enabled, "dense");
}

TEST(EmoRtlBitExact, OperatorBubblesRunsAndSingles) {
  const auto set = random_emotions(100'000, 0.4, test::test_seed("operator shaped emotions"));
  RandomStalls stalls(test::test_seed("operator stalls"), 60, 9);
  run_operator(set, {0.15, 0.3}, test::test_seed("operator stream"), stalls,
               "bubbles, same-lane runs, singles, stalls");
}

// A 10^5-emotion stream like the others (docs/design.md §9), in runs of emotions on one lane, 20
// on average: the lane's accumulator starts each emotion one lane slot after the previous one's
// last contribution, run after run, while the other lanes mostly idle.
TEST(EmoRtlBitExact, OperatorLongRunsOnOneLane) {
  const auto set = random_emotions(100'000, 0.2, test::test_seed("operator one-lane emotions"));
  const std::size_t longest = run_operator(set, {0.05, 0.95}, test::test_seed("operator stream"),
                                           always_enabled, "long runs on one lane");
  std::printf("longest run on one lane: %zu emotions\n", longest);
  EXPECT_GE(longest, 100u);
}

std::vector<verilated::ProcessorResult> run_processor(
    int replicas, const EmotionSet& set, const EmotionStream& stream, double offer_probability,
    double ready_probability, std::uint64_t seed, verilated::ProcessorRunStats& stats,
    verilated::StageGating gating = verilated::StageGating::Gated, int model_replicas = 0) {
  auto dut = verilated::make_processor(replicas, gating, model_replicas);
  std::mt19937_64 rng(seed);
  // Bursts: the source offers for a random run of cycles, then pauses.
  std::bernoulli_distribution burst_on(offer_probability), ready(ready_probability);
  bool offering = true;
  int burst_left = 0;
  auto offer = [&](std::uint64_t) {
    if (offer_probability >= 1.0) return true;
    if (burst_left-- <= 0) {
      offering = burst_on(rng);
      burst_left = std::uniform_int_distribution<int>(1, 40)(rng);
    }
    return offering;
  };
  auto out_ready = [&](std::uint64_t) { return ready_probability >= 1.0 || ready(rng); };
  const std::uint64_t limit = (stream.beats.size() + 1000) * 20;
  return verilated::run_beats(*dut, stream.beats, set.emotions.size(), offer, out_ready, stats,
                              limit);
}

// Two runs' results, one by one: the same replica, tag and bits, and with `same_cycles` the same
// edge; the first difference named.
::testing::AssertionResult same_results(const std::vector<verilated::ProcessorResult>& a,
                                        const std::vector<verilated::ProcessorResult>& b,
                                        bool same_cycles) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << a.size() << " results against " << b.size();
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].replica != b[i].replica || a[i].tag != b[i].tag || a[i].es != b[i].es ||
        (same_cycles && a[i].cycle != b[i].cycle)) {
      return ::testing::AssertionFailure()
             << "result " << i << ": replica " << a[i].replica << " tag " << a[i].tag << " es "
             << hex(a[i].es) << " at edge " << a[i].cycle << " against replica " << b[i].replica
             << " tag " << b[i].tag << " es " << hex(b[i].es) << " at edge " << b[i].cycle;
    }
  }
  return ::testing::AssertionSuccess();
}

class EmoProcessorRtl : public ::testing::TestWithParam<int> {};

// A count with a model of its own gets the full streams; a count run on a larger model (its
// equality with the own model is proven by EmoProcessorSizeClass) a smaller one, to keep the
// suite's time.
bool has_own_model(int replicas) {
  const auto& built = verilated::built_replica_counts();
  return std::find(built.begin(), built.end(), replicas) != built.end();
}

// The edge that takes the stream's last beat holding a last contribution, counting from 1 when
// the processor takes a beat on every edge.
std::uint64_t edge_of_last_emotion_end(const std::vector<Beat>& beats) {
  std::uint64_t edge = 0;
  for (std::size_t b = 0; b < beats.size(); ++b) {
    for (const auto& slot : beats[b].slots) {
      if (slot.valid && slot.last) edge = b + 1;
    }
  }
  return edge;
}

TEST_P(EmoProcessorRtl, HundredThousandEmotionsBitExact) {
  const int replicas = GetParam();
  const std::size_t emotions = has_own_model(replicas) ? 100'000 : 20'000;
  const auto set = random_emotions(
      emotions, 0.15, test::test_seed("processor emotions R=" + std::to_string(replicas)));
  const auto stream = build_emotion_stream(set.emotions, replicas, {0.05, 0.1},
                                           test::test_seed("processor stream"));
  verilated::ProcessorRunStats stats;
  const auto results =
      run_processor(replicas, set, stream, 1.0, 1.0, test::test_seed("processor pattern"), stats);
  EXPECT_FALSE(stats.timed_out);
  EXPECT_EQ(stats.beats_taken, stream.beats.size());
  EXPECT_EQ(stats.stall_cycles, 0u);
  // Throughput, not only correctness: offered a beat on every edge, the processor takes one on
  // every edge (the scheduler put the beats in lane order), so the last emotion leaves exactly the
  // processor's latency after the edge that took its last contribution. A processor that took a
  // beat only every other phase, or paused between emotions, would take more edges.
  EXPECT_EQ(stats.cycles,
            edge_of_last_emotion_end(stream.beats) + verilated::processor_latency_cycles());
  EmotionScoreboard board = scoreboard_for(set, stream);
  for (const auto& r : results) check_result(board, r);
  expect_all_matched(board, std::to_string(replicas) + " replicas");
}

TEST_P(EmoProcessorRtl, BackpressureChangesNothing) {
  const int replicas = GetParam();
  const auto set =
      random_emotions(has_own_model(replicas) ? 20'000 : 5'000, 0.15,
                      test::test_seed("backpressure emotions R=" + std::to_string(replicas)));
  const auto stream = build_emotion_stream(set.emotions, replicas, {0.05, 0.1},
                                           test::test_seed("backpressure stream"));
  verilated::ProcessorRunStats smooth_stats, rough_stats;
  const auto smooth = run_processor(replicas, set, stream, 1.0, 1.0,
                                    test::test_seed("smooth pattern"), smooth_stats);
  // FIFO-out refuses 35 % of cycles; FIFO-in is fed in random bursts.
  const auto rough = run_processor(replicas, set, stream, 0.7, 0.65,
                                   test::test_seed("backpressure pattern"), rough_stats);
  EXPECT_FALSE(rough_stats.timed_out);
  EXPECT_GT(rough_stats.stall_cycles, 0u) << "FIFO-out did fill and stall the replicas";
  EXPECT_EQ(rough_stats.beats_taken, stream.beats.size()) << "every beat was taken once";
  ASSERT_TRUE(same_results(rough, smooth, false));
  EmotionScoreboard board = scoreboard_for(set, stream);
  for (const auto& r : rough) check_result(board, r);
  expect_all_matched(board, std::to_string(replicas) + " replicas under backpressure");
}

// The compact form: every contribution's parameters come from a table of 256 random tuples loaded
// through the table port, each slot carrying only its appraisal and index. Bit-exact against the
// golden model, a beat taken on every edge (the last emotion leaves the compact latency after its
// last beat), and one processor serving paper, compact and paper streams in turn.
TEST_P(EmoProcessorRtl, CompactBeatsReadTheTableBitExactAtFullRate) {
  const int replicas = GetParam();
  std::mt19937_64 rng(test::test_seed("compact table R=" + std::to_string(replicas)));
  ParameterTable table;
  while (table.size() < MaxTableDepth) table.add(parameters_of(random_contribution(rng)));
  const std::size_t count = has_own_model(replicas) ? 20'000 : 5'000;
  EmotionSet set = random_emotions(
      count, 0.15, test::test_seed("compact emotions R=" + std::to_string(replicas)));
  std::uniform_int_distribution<std::size_t> pick(0, MaxTableDepth - 1);
  for (std::size_t e = 0; e < count; ++e) {
    for (Contribution& c : set.emotions[e]) {
      const ParameterTuple& t = table.entries()[pick(rng)];
      c = {c.a, t.x0, t.dx, t.y0, t.dy, t.w};
    }
    set.golden[e] = golden::emotion_value(set.emotions[e]);
  }
  const auto paper =
      build_emotion_stream(set.emotions, replicas, {0.05, 0.1}, test::test_seed("compact stream"));
  EmotionStream compact = paper;
  for (Beat& b : compact.beats) {
    b.compact = true;
    for (Slot& slot : b.slots) {
      if (!slot.valid) continue;
      slot.index = *table.index_of(parameters_of(slot.c));
      slot.c = Contribution{slot.c.a};  // only the appraisal travels
    }
  }
  auto dut = verilated::make_processor(replicas);
  for (std::size_t i = 0; i < table.size(); ++i) {
    dut->write_table(static_cast<std::uint16_t>(i), table.entries()[i]);
    dut->present(nullptr);
    dut->settle();
    dut->tick();
  }
  const auto always = [](std::uint64_t) { return true; };
  const std::uint64_t limit = (paper.beats.size() + 1000) * 20;
  int form = 0;
  const std::vector<const EmotionStream*> streams = {&paper, &compact, &paper};
  for (const EmotionStream* stream : streams) {
    const bool is_compact = stream == &compact;
    verilated::ProcessorRunStats stats;
    const auto results =
        verilated::run_beats(*dut, stream->beats, count, always, always, stats, limit);
    EXPECT_FALSE(stats.timed_out);
    EXPECT_EQ(stats.cycles, edge_of_last_emotion_end(stream->beats) +
                                (is_compact ? verilated::compact_processor_latency_cycles()
                                            : verilated::processor_latency_cycles()))
        << "stream " << form;
    EmotionScoreboard board = scoreboard_for(set, *stream);
    for (const auto& r : results) check_result(board, r);
    expect_all_matched(board, std::to_string(replicas) + " replicas, stream " +
                                  std::to_string(form++) +
                                  (is_compact ? " (compact)" : " (paper)"));
  }
}

// The units' stages skip their logic on bubbles (hdl/fp_pkg.sv); the reference model computes every
// stage on every enabled cycle. Both must hand over the same results at the same edges, on a
// stream with bubbles, same-lane runs, bursts and FIFO-out backpressure (stalls).
TEST(EmoProcessorStageGating, GatedAndUngatedGiveTheSameResultsOnTheSameCycles) {
  const int replicas = verilated::ungated_replica_count();
  const auto set = random_emotions(20'000, 0.3, test::test_seed("stage gating emotions"));
  const auto stream = build_emotion_stream(set.emotions, replicas, {0.2, 0.3},
                                           test::test_seed("stage gating stream"));
  for (const double ready : {1.0, 0.6}) {
    const std::uint64_t pattern = test::test_seed("stage gating pattern");
    verilated::ProcessorRunStats gated_stats, ungated_stats;
    const auto gated = run_processor(replicas, set, stream, 0.5, ready, pattern, gated_stats);
    const auto ungated = run_processor(replicas, set, stream, 0.5, ready, pattern, ungated_stats,
                                       verilated::StageGating::Ungated);
    const std::string what = "out_ready " + std::to_string(ready);
    EXPECT_FALSE(gated_stats.timed_out) << what;
    EXPECT_EQ(gated_stats.cycles, ungated_stats.cycles) << what;
    EXPECT_EQ(gated_stats.stall_cycles, ungated_stats.stall_cycles) << what;
    if (ready < 1.0) {
      EXPECT_GT(gated_stats.stall_cycles, 0u) << what << ": FIFO-out did stall the replicas";
    }
    ASSERT_TRUE(same_results(gated, ungated, true)) << what;
    EmotionScoreboard board = scoreboard_for(set, stream);
    for (const auto& r : gated) check_result(board, r);
    expect_all_matched(board, what);
  }
}

// A count without a model of its own runs on a larger model, the replicas beyond it idle: it must
// hand over the same results at the same edges as the count's own model would, with bubbles,
// bursts and backpressure. Each built count is checked on every larger built model.
TEST(EmoProcessorSizeClass, ACountOnALargerModelEqualsItsOwnModel) {
  const auto& built = verilated::built_replica_counts();
  int pairs = 0;
  for (std::size_t small = 1; small < built.size(); ++small) {
    const int replicas = built[small - 1];
    const int model = built[small];
    const auto set =
        random_emotions(5'000, 0.3, test::test_seed("size class R=" + std::to_string(replicas)));
    const auto stream = build_emotion_stream(set.emotions, replicas, {0.2, 0.3},
                                             test::test_seed("size class stream"));
    const std::uint64_t pattern = test::test_seed("size class pattern");
    verilated::ProcessorRunStats own_stats, larger_stats;
    const auto own = run_processor(replicas, set, stream, 0.6, 0.7, pattern, own_stats);
    const auto larger = run_processor(replicas, set, stream, 0.6, 0.7, pattern, larger_stats,
                                      verilated::StageGating::Gated, model);
    const std::string what =
        std::to_string(replicas) + " replicas on the " + std::to_string(model) + "-replica model";
    EXPECT_FALSE(own_stats.timed_out) << what;
    EXPECT_GT(own_stats.stall_cycles, 0u) << what << ": backpressure did stall";
    EXPECT_EQ(own_stats.cycles, larger_stats.cycles) << what;
    EXPECT_EQ(own_stats.stall_cycles, larger_stats.stall_cycles) << what;
    ASSERT_TRUE(same_results(own, larger, true)) << what;
    ++pairs;
  }
  EXPECT_GE(pairs, 1) << "the build has at least two models";
  // A count without a model of its own is made on the next larger one.
  for (int r : verilated::runnable_replica_counts()) {
    auto dut = verilated::make_processor(r);
    EXPECT_EQ(dut->replicas(), r);
    EXPECT_GE(dut->model_replicas(), r);
  }
}

// Every count the binary runs, 1 to 16: those with a model of their own and those run on a larger
// one.
INSTANTIATE_TEST_SUITE_P(Replicas, EmoProcessorRtl,
                         ::testing::ValuesIn(verilated::runnable_replica_counts()),
                         [](const auto& info) { return "R" + std::to_string(info.param); });

}  // namespace
}  // namespace emo::tb
