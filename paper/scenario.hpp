// SPDX-License-Identifier: Apache-2.0
// The 27 agent scenarios of the paper's Table 4 (docs/design.md §7): complexity x emotional state x
// speed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace emo::paper {

enum class Complexity { Simple, Normal, Complex };
enum class EmotionalState { Stressed, Normal, Relaxed };

struct Scenario {
  Complexity complexity = Complexity::Simple;
  EmotionalState state = EmotionalState::Stressed;
  int speed_index = 0;  // 0: 0.1 m/s (safe), 1: 1 m/s (normal), 2: 2 m/s (risky)

  // "complex/relaxed/2.0"
  std::string name() const;
  double speed_mps() const;
  // Mopc (Table 2) as contributions per attention cycle: 0.5, 1 or 2 M.
  std::uint64_t contributions_per_cycle() const;
  // Table 4: the MOPS the CC needs to stay in this emotional state.
  int required_mops() const;
  // t_e budget = Mopc / required MOPS (docs/design.md §7).
  double budget_s() const;
  // Table 3's band of epsilon = t_e / Ta: relaxed [0, 0.1), normal [0.1, 0.25], stressed [0.25,
  // 0.4].
  double epsilon_low() const;
  double epsilon_high() const;
  // The paper gives Ta only as a range (0.1 s to 0.5 s, by speed and obstacles). The project
  // reads Table 4 as the throughput that puts epsilon at the top of the state's band, so
  // Ta = budget / epsilon_high: 0.098 s to 0.56 s, shorter for faster robots, as the paper says.
  double attention_cycle_s() const;
};

// Parses "complexity/state/speed" (simple|normal|complex, stressed|normal|relaxed,
// 0.1|1.0|2.0, also 1 and 2); throws std::invalid_argument with the accepted forms.
Scenario parse_scenario(const std::string& name);
// "simple", "normal", "complex"; "stressed", "normal", "relaxed": the parts of a scenario's name.
std::string complexity_name(Complexity complexity);
std::string state_name(EmotionalState state);
// All 27 in Table 4's order: complexity, then state (stressed, normal, relaxed), then speed.
std::vector<Scenario> all_scenarios();

}  // namespace emo::paper
