// SPDX-License-Identifier: Apache-2.0
#include "evaluation/scenario_verdict.hpp"

#include <stdexcept>

namespace emo::evaluation {

bool capacity_solves(double capacity_mops, double required_mops) {
  return capacity_mops > required_mops;
}

SolvedCount count_solved(const std::vector<double>& capacities,
                         const std::vector<paper::Scenario>& scenarios) {
  if (capacities.size() != scenarios.size()) {
    throw std::invalid_argument("count_solved: " + std::to_string(capacities.size()) +
                                " capacities for " + std::to_string(scenarios.size()) +
                                " scenarios");
  }
  SolvedCount count;
  count.total = static_cast<int>(scenarios.size());
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (capacity_solves(capacities[i], scenarios[i].required_mops())) ++count.solved;
  }
  return count;
}

SolvedCount count_solved(double capacity_mops, const std::vector<paper::Scenario>& scenarios) {
  return count_solved(std::vector<double>(scenarios.size(), capacity_mops), scenarios);
}

}  // namespace emo::evaluation
