// SPDX-License-Identifier: Apache-2.0
// Independent checks of a scheduled stream, shared by the scheduler tests and the trace replay:
// they look only at the beats (as the RTL would) and at the cycle, not at the schedule's
// internals.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "core/attention_cycle.hpp"
#include "golden/emotion_model.hpp"
#include "golden/fp_ops.hpp"
#include "host/stream_scheduler.hpp"

namespace emo::test {

struct StreamCheck {
  std::size_t emotions_seen = 0;
  std::size_t contributions_seen = 0;
};

// Walks every beat: per (replica, lane) an emotion runs from `first` to `last` over consecutive
// visits of its lane (14 beats apart) with nothing else between; its tag names its index (the
// cycles checked here have fewer than 65536 emotions, so the tag is the index) and its
// contributions must be exactly the cycle's, each emotion exactly once.
inline StreamCheck check_stream(const AttentionCycle& cycle, const std::vector<Beat>& beats,
                                int replicas) {
  EXPECT_LT(cycle.emotion_count(), 65536u) << "tags are indices only below 65536 emotions";
  StreamCheck result;
  struct Open {
    bool active = false;
    std::uint16_t tag = 0;
    std::size_t next = 0;  // contributions received
    std::uint64_t last_beat = 0;
  };
  std::vector<Open> open(static_cast<std::size_t>(replicas) * Lanes);
  std::vector<int> seen(cycle.emotion_count(), 0);
  for (std::size_t n = 0; n < beats.size(); ++n) {
    const int lane = static_cast<int>(n % Lanes);
    for (int r = 0; r < MaxReplicas; ++r) {
      const Slot& s = beats[n].slots[r];
      if (r >= replicas) {
        if (s.valid)
          ADD_FAILURE() << "beat " << n << " slot " << r << " valid beyond R=" << replicas;
        continue;
      }
      Open& o = open[static_cast<std::size_t>(r) * Lanes + lane];
      if (!s.valid) {
        if (o.active) ADD_FAILURE() << "bubble inside emotion " << o.tag << " at beat " << n;
        continue;
      }
      ++result.contributions_seen;
      if (s.first) {
        if (o.active) {
          ADD_FAILURE() << "emotion " << s.tag << " starts at beat " << n << " inside emotion "
                        << o.tag;
          return result;
        }
        o = Open{true, s.tag, 0, n};
        if (s.tag >= cycle.emotion_count()) {
          ADD_FAILURE() << "tag " << s.tag << " names no emotion";
          return result;
        }
      } else {
        if (!o.active) {
          ADD_FAILURE() << "contribution without a first at beat " << n << " replica " << r;
          return result;
        }
        if (s.tag != o.tag) ADD_FAILURE() << "tag changes inside an emotion at beat " << n;
        if (n != o.last_beat + Lanes)
          ADD_FAILURE() << "contributions not 14 beats apart at beat " << n;
      }
      const std::size_t e = o.tag;
      if (o.next >= cycle.contribution_count(e)) {
        ADD_FAILURE() << "emotion " << e << " gets too many contributions";
        return result;
      }
      if (!(s.c == cycle.contributions_of(e)[o.next]))
        ADD_FAILURE() << "emotion " << e << " contribution " << o.next << " differs at beat " << n;
      ++o.next;
      o.last_beat = n;
      const bool should_be_last = o.next == cycle.contribution_count(e);
      if (s.last != should_be_last)
        ADD_FAILURE() << "emotion " << e << ": last flag " << s.last << " at contribution "
                      << o.next - 1;
      if (s.last) {
        o.active = false;
        ++seen[e];
        ++result.emotions_seen;
      }
    }
  }
  for (const Open& o : open)
    if (o.active) ADD_FAILURE() << "emotion " << o.tag << " never ends";
  for (std::size_t e = 0; e < seen.size(); ++e)
    if (seen[e] != 1) ADD_FAILURE() << "emotion " << e << " sent " << seen[e] << " times";
  EXPECT_EQ(result.contributions_seen, cycle.contribution_count());
  return result;
}

// A behavioural model of the processor's output side (docs/design.md §3): per replica and lane an
// accumulator from -0.0; a result leaves 131 beats after its last contribution with its tag.
// Results are then mapped back with ResultMapper in output order and compared with the golden
// emotional state of the emotion they name.
inline void check_results_map_back(const AttentionCycle& cycle, const host::Schedule& schedule,
                                   const std::vector<Beat>& beats) {
  struct Result {
    std::uint64_t time;
    int replica;
    std::uint16_t tag;
    std::uint32_t es;
  };
  const int replicas = schedule.replicas();
  std::vector<std::uint32_t> sums(static_cast<std::size_t>(replicas) * Lanes,
                                  golden::AccumulatorStart);
  std::vector<Result> results;
  for (std::size_t n = 0; n < beats.size(); ++n)
    for (int r = 0; r < replicas; ++r) {
      const Slot& s = beats[n].slots[r];
      if (!s.valid) continue;
      std::uint32_t& sum = sums[static_cast<std::size_t>(r) * Lanes + n % Lanes];
      sum =
          golden::fp_add(s.first ? golden::AccumulatorStart : sum, golden::contribution_value(s.c));
      if (s.last) results.push_back(Result{n + 131, r, s.tag, sum});
    }
  std::stable_sort(results.begin(), results.end(),
                   [](const Result& a, const Result& b) { return a.time < b.time; });
  host::ResultMapper mapper(cycle, schedule);
  std::vector<int> mapped(cycle.emotion_count(), 0);
  for (const Result& r : results) {
    const std::uint32_t e = mapper.resolve(r.replica, r.tag);
    ASSERT_LT(e, cycle.emotion_count());
    ++mapped[e];
    ASSERT_EQ(r.es, golden::emotion_value(cycle.contributions_of(e), cycle.contribution_count(e)))
        << "result of replica " << r.replica << " tag " << r.tag << " mapped to emotion " << e;
  }
  EXPECT_EQ(mapper.outstanding(), 0u);
  for (std::size_t e = 0; e < mapped.size(); ++e) EXPECT_EQ(mapped[e], 1) << "emotion " << e;
}

}  // namespace emo::test
