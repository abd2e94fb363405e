// SPDX-License-Identifier: Apache-2.0
// One emotion run alone through a one-replica processor built from the same RTL, with every stage
// tap read back from its waveform dump (docs/design.md §6, "When a result is wrong"): what the
// diagnosis of a wrong result compares with the golden model, stage by stage.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/contribution.hpp"
#include "tb/mismatch_diagnosis.hpp"
#include "tb/scoreboard.hpp"
#include "verilated/processor_driver.hpp"

namespace emo::tb {

struct EmotionReplay {
  bool result_seen = false;
  std::uint32_t es = 0;
  std::uint64_t result_cycle = 0;  // the edge (1-based) at which FIFO-out handed it over
  int lane = -1;                   // the accumulator lane its contributions ran in
  std::vector<StageValues> taps;   // the RTL's, per contribution (Stage order)
};

// Runs `contributions` (1 to 6) as one emotion with `tag` on replica 0 of a fresh one-replica
// processor, its contributions in accumulator lane `lane` (0 to 13) and 14 cycles apart, as the
// scheduler places them; dumps the operator to a temporary VCD (gtkwave's fst2vcd), reads the taps
// back and removes it. Throws std::invalid_argument for a bad emotion or lane, and
// std::runtime_error when the dump cannot be written or read.
EmotionReplay replay_emotion(const std::vector<Contribution>& contributions, int lane,
                             std::uint16_t tag = 0,
                             verilated::StageGating gating = verilated::StageGating::Gated);

// The mismatch replayed and compared with the golden model; `replay_command` is copied into the
// diagnosis. A replay that cannot run (no fst2vcd, say) gives a diagnosis that says why.
MismatchDiagnosis diagnose_mismatch(const EmotionMismatch& mismatch,
                                    const std::string& replay_command = "",
                                    verilated::StageGating gating = verilated::StageGating::Gated);

// For EmotionScoreboard::explain_mismatches in the RTL tests: emotion e of `emotions`, which ran in
// accumulator lane `lanes[e]`, replayed and diagnosed (no replay command: a test replays itself).
// A result's cycle, when the scoreboard was told it, is also given as the time of the tests' dumps
// (verilated::NominalPeriodPs a cycle).
MismatchExplainer replay_explainer(std::vector<std::vector<Contribution>> emotions,
                                   std::vector<int> lanes);

}  // namespace emo::tb
