// SPDX-License-Identifier: Apache-2.0
#include "cosim/mismatch_triage.hpp"

#include "tb/emotion_replay.hpp"

namespace emo::cosim {

std::vector<tb::EmotionMismatch> mismatch_facts(
    const AttentionCycle& cycle, std::size_t cycle_index, const host::Schedule& schedule,
    const tb::EmotionScoreboard& board, const ProcessorStats& processor,
    const sc_core::sc_time& clock_period, std::size_t count) {
  std::vector<tb::EmotionMismatch> facts;
  const auto period_ps = static_cast<std::uint64_t>(clock_period.value());
  for (const tb::MismatchRecord& r : board.mismatches()) {
    if (facts.size() == count) break;
    tb::EmotionMismatch m;
    m.cycle = cycle_index;
    m.emotion = r.emotion;
    m.emotion_id = cycle.emotion_id(r.emotion);
    m.replica = r.replica;
    m.tag = r.tag;
    m.received = r.es;
    m.expected = r.expected;
    const std::uint64_t first_beat = schedule.first_beat_of(cycle, r.emotion);
    if (first_beat < processor.beat_lanes.size()) {
      m.lane = processor.beat_lanes[first_beat];
      if (period_ps > 0) m.first_beat_cycle = processor.beat_times_ps[first_beat] / period_ps;
    }
    if (r.arrival < processor.result_times_ps.size() && period_ps > 0) {
      const std::uint64_t t = processor.result_times_ps[r.arrival];
      m.result_cycle = t / period_ps;
      m.result_time_s = static_cast<double>(t) * 1e-12;
    }
    const Contribution* c = cycle.contributions_of(r.emotion);
    m.contributions.assign(c, c + cycle.contribution_count(r.emotion));
    facts.push_back(std::move(m));
  }
  return facts;
}

void diagnose_mismatches(
    PlatformReport& report,
    const std::function<std::string(const tb::EmotionMismatch&)>& replay_command,
    verilated::StageGating gating, std::size_t count) {
  for (CycleReport& c : report.cycles) {
    for (std::size_t i = 0; i < c.mismatch_facts.size() && i < count; ++i) {
      const tb::EmotionMismatch& m = c.mismatch_facts[i];
      c.diagnoses.push_back(
          tb::diagnose_mismatch(m, replay_command ? replay_command(m) : std::string(), gating));
    }
  }
}

}  // namespace emo::cosim
