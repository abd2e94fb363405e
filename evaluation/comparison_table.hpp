// SPDX-License-Identifier: Apache-2.0
// The platform comparison (paper §5): a capacity per platform and scenario, the verdicts under
// docs/design.md §8's strict rule, the checks of the paper's text against them, and the Markdown
// and CSV tables the report writes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "evaluation/scenario_verdict.hpp"
#include "paper/paper_claims.hpp"
#include "paper/scenario.hpp"

namespace emo::evaluation {

struct CapacityColumn {
  std::string key;     // "single", "stratix3-cosim", "multicore-2", ...
  std::string label;   // what the table's header says
  std::string source;  // where the figure comes from, in a sentence
  bool measured = false;
  // The paper platform this column stands for, when the paper's text makes claims about it.
  std::optional<paper::PaperPlatform> stands_for;
  std::vector<double> capacity_mops;     // one per scenario, in the report's scenario order
  std::vector<double> t_e_s;             // measured columns: t_e on each scenario (0 when none)
  std::vector<std::string> measured_on;  // measured columns: the run the figure comes from
};

// A column with the same capacity on every scenario: one of the paper's bars.
CapacityColumn paper_column(const paper::PaperPlatformFigure& figure, std::size_t scenarios);

struct Disagreement {
  std::string quote;
  std::string column;  // the column's label
  std::string scenario;
  int required_mops = 0;
  bool text_says_solves = false;
  double capacity_mops = 0;
  bool verdict_solves = false;  // capacity_solves(capacity, required)
  std::string reason;
};

struct ComparisonReport {
  std::vector<paper::Scenario> scenarios;
  std::vector<CapacityColumn> columns;
  std::vector<std::string> method;  // how each measured column was made (commands, sizes, seeds)
  std::string machine;              // "2-core AMD EPYC ..."
  std::string command;              // the command that made the report
  std::string provenance;           // e.g. that some measurements were reused from an earlier run
  double run_time_s = 0;

  const CapacityColumn& column(const std::string& key) const;  // throws std::out_of_range
  SolvedCount solved(const CapacityColumn& column) const;
};

// Every assertion of the paper's §5 text that a column standing for that platform contradicts,
// with the reason (docs/design.md §8's Stratix III / 39-MOPS case among them).
std::vector<Disagreement> find_disagreements(const ComparisonReport& report);
// Text that quotes a requirement other than Table 4's.
std::vector<std::string> quoted_requirement_mismatches(
    const std::vector<paper::Scenario>& scenarios);

// The report in Markdown: summary against the paper's, scenario by scenario, disagreements, method.
std::string comparison_markdown(const ComparisonReport& report, const std::string& figure_name);
// One row per scenario and column:
// scenario,complexity,state,speed_mps,mopc,required_mops,budget_ms,
// column,label,measured,capacity_mops,t_e_ms,solved,measured_on
std::string comparison_csv(const ComparisonReport& report);

}  // namespace emo::evaluation
