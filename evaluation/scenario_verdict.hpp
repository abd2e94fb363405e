// SPDX-License-Identifier: Apache-2.0
// The rule of the paper's comparison (docs/design.md §8): a platform solves a scenario when its
// capacity exceeds the scenario's required MOPS strictly; and the counts the paper summarizes.
#pragma once

#include <string>
#include <vector>

#include "paper/scenario.hpp"

namespace emo::evaluation {

// Strictly greater: a capacity equal to the requirement does not solve it (the single core's
// 25 MOPS does not solve simple/relaxed/1.0's 25, which is how the paper gets its 15 of 27).
bool capacity_solves(double capacity_mops, double required_mops);

struct SolvedCount {
  int solved = 0;
  int total = 0;
  double percent() const { return total ? 100.0 * solved / total : 0.0; }
};

// capacities[i] is the platform's capacity on scenarios[i].
SolvedCount count_solved(const std::vector<double>& capacities,
                         const std::vector<paper::Scenario>& scenarios);
// The same capacity on every scenario (the paper's bars).
SolvedCount count_solved(double capacity_mops, const std::vector<paper::Scenario>& scenarios);

}  // namespace emo::evaluation
