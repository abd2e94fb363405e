// SPDX-License-Identifier: Apache-2.0
// The platform's side of the diagnosis of a wrong result (docs/design.md §6, "When a result is
// wrong"): what the run knows of each of a cycle's first wrong results (its emotion and
// operands, its replica, lane and tag, when it left the processor), gathered when the cycle is
// checked; then, after the run, each one replayed alone and compared stage by stage
// (tb/emotion_replay). Nothing here runs while every result matches.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <systemc>
#include <vector>

#include "core/attention_cycle.hpp"
#include "cosim/platform_config.hpp"
#include "cosim/processor_model.hpp"
#include "host/stream_scheduler.hpp"
#include "tb/mismatch_diagnosis.hpp"
#include "tb/scoreboard.hpp"

namespace emo::cosim {

// The first `count` wrong results the scoreboard kept, with the lane each emotion's first beat
// ran in and the time its result left (`processor`'s records of the cycle).
std::vector<tb::EmotionMismatch> mismatch_facts(
    const AttentionCycle& cycle, std::size_t cycle_index, const host::Schedule& schedule,
    const tb::EmotionScoreboard& board, const ProcessorStats& processor,
    const sc_core::sc_time& clock_period, std::size_t count);

// Replays and diagnoses the first `count` of every cycle's mismatch_facts into its diagnoses;
// `replay_command` says how to replay one from the command line ("" for none).
void diagnose_mismatches(
    PlatformReport& report,
    const std::function<std::string(const tb::EmotionMismatch&)>& replay_command,
    verilated::StageGating gating, std::size_t count);

}  // namespace emo::cosim
