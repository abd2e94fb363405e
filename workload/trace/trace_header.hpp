// SPDX-License-Identifier: Apache-2.0
// What a recorded trace says about where its cycles came from (docs/design.md §7).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace emo::workload {

// The parameters of one contribution type of the agent's character, as binary32 bit patterns.
struct CharacterEntry {
  std::string name;
  std::uint32_t x0 = 0, dx = 0, y0 = 0, dy = 0, w = 0;
  bool operator==(const CharacterEntry& o) const {
    return name == o.name && x0 == o.x0 && dx == o.dx && y0 == o.y0 && dy == o.dy && w == o.w;
  }
};

struct TraceHeader {
  std::string scenario;                      // "complex/relaxed/2.0"; empty for hand-made traces
  std::uint64_t seed = 0;                    // the agent simulator's seed
  double attention_cycle_s = 0;              // Ta
  double budget_s = 0;                       // the t_e budget: Mopc / required MOPS
  double epsilon_low = 0, epsilon_high = 0;  // the scenario's emotional-state band
  std::uint64_t target_contributions = 0;    // contributions per cycle the agent aims at
  std::vector<CharacterEntry> character;
  std::uint32_t cycle_count = 0;  // set by the writer when it finishes

  bool operator==(const TraceHeader& o) const {
    return scenario == o.scenario && seed == o.seed && attention_cycle_s == o.attention_cycle_s &&
           budget_s == o.budget_s && epsilon_low == o.epsilon_low &&
           epsilon_high == o.epsilon_high && target_contributions == o.target_contributions &&
           character == o.character && cycle_count == o.cycle_count;
  }
};

}  // namespace emo::workload
