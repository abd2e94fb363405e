// SPDX-License-Identifier: Apache-2.0
#include "evaluation/comparison_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/link_stream_layout.hpp"
#include "evaluation/printf_text.hpp"
#include "paper/platform_presets.hpp"

namespace emo::evaluation {

namespace {

std::string format(const char* fmt, double v) { return printf_text(v, fmt); }

std::string mops_text(double v) { return format(v >= 10 ? "%.1f" : "%.2f", v); }

std::size_t scenario_index(const std::vector<paper::Scenario>& scenarios, const std::string& name) {
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (scenarios[i].name() == name) return i;
  }
  throw std::out_of_range("no scenario '" + name + "' in the report");
}

// The measured column standing for `platform`, if the report has one.
const CapacityColumn* measured_column_for(const ComparisonReport& report,
                                          paper::PaperPlatform platform) {
  for (const auto& c : report.columns) {
    if (c.measured && c.stands_for && *c.stands_for == platform) return &c;
  }
  return nullptr;
}

// The paper's Stratix III platform as the presets define it: what its 10 GbE link carries at
// the paper's 24 B per contribution, in which datagrams, and what its replicas could compute.
struct EthernetPlatformFacts {
  double link_rate_m;  // M contributions/s
  int payload_bytes, overhead_bytes;
  int replicas;
  double compute_mops;  // R x Fmax(R)
};

EthernetPlatformFacts stratix3_ethernet_facts() {
  const paper::PlatformPreset& platform = paper::find_platform("stratix3-ethernet");
  const paper::LinkPreset& link = paper::find_link(platform.link);
  const paper::DevicePreset& device = paper::find_device(platform.device);
  const int replicas = device.max_replicas;
  return {paper::link_contribution_rate(link, static_cast<double>(ContributionBytes)) / 1e6,
          link.max_payload_bytes, link.overhead_bytes, replicas,
          replicas * paper::fmax_for(device, replicas).mhz};
}

// Why a column's verdict differs from the text's: the two cases docs/design.md §8 and the text
// itself raise, explained; anything else gets the arithmetic, so that a surprise is never silent.
std::string disagreement_reason(const ComparisonReport& report, const CapacityColumn& column,
                                std::size_t s, const paper::ClaimAssertion& claim) {
  const paper::Scenario& scenario = report.scenarios[s];
  const double capacity = column.capacity_mops[s];
  const int required = scenario.required_mops();
  const CapacityColumn* measured_s3 = measured_column_for(report, paper::PaperPlatform::StratixIII);
  std::ostringstream why;
  if (claim.platform == paper::PaperPlatform::StratixIII &&
      scenario.name() == "complex/stressed/2.0" && !column.measured) {
    why << "Table 9's 40 MOPS exceeds 39 strictly, so by the paper's own Stratix III figure it "
           "solves this "
           "scenario, yet the text says only Dual, Quad and Stratix IV do (docs/design.md §8). ";
    if (measured_s3) {
      const double measured = measured_s3->capacity_mops[s];
      const bool solves = capacity_solves(measured, required);
      const EthernetPlatformFacts eth = stratix3_ethernet_facts();
      why << "The co-simulation sides with " << (solves ? "Table 9" : "the text")
          << ": Stratix III behind 10 Gb/s Ethernet is link-bound at " << mops_text(measured)
          << " MOPS, the link carrying at most " << format("%.1f", eth.link_rate_m)
          << " M contributions/s (" << ContributionBytes << " B each in " << eth.payload_bytes
          << " B UDP datagrams paying " << eth.overhead_bytes
          << " B of Ethernet/IP/UDP framing and gap) less the stream's own framing; its "
          << eth.replicas << " replicas could do " << format("%.0f", std::floor(eth.compute_mops))
          << " MOPS. ";
      if (solves) {
        why << "That is " << format("%.1f", (measured / required - 1) * 100) << " % above "
            << required
            << ", so it solves the scenario; the text's verdict needs a platform that loses more "
               "than "
            << format("%.1f", (1 - required / eth.link_rate_m) * 100)
            << " % of the link's rate (to framing, DMA gaps or a slower clock), which this one "
               "does not.";
      } else {
        why << "Table 9's 40 is the link's rate rounded up; a platform that delivers what the link "
               "allows is under "
            << required
            << ", which is the text's verdict (and the '38 MOPS' the text quotes for Stratix III "
               "elsewhere).";
      }
    }
    return why.str();
  }
  if (claim.platform == paper::PaperPlatform::StratixIII &&
      scenario.name() == "complex/normal/1.0" && !claim.solves) {
    why << "The text contradicts itself: one sentence has Stratix III solving 'complex problem and "
           "normal agent at "
           "1m/s - 38MOPS', the next has Dual-Core solving it where Stratix III cannot, at 33 "
           "MOPS. Table 4 says "
           "33 MOPS; "
        << mops_text(capacity) << " MOPS exceeds it, so Stratix III solves it"
        << (column.measured ? " as measured" : " by the paper's own figure")
        << ". The '38 MOPS' is no Table 4 figure for this scenario; the sentence may quote a "
           "platform's throughput "
           "rather than the requirement";
    if (measured_s3)
      why << " (the co-simulated Stratix III delivers " << mops_text(measured_s3->capacity_mops[s])
          << ")";
    why << ".";
    return why.str();
  }
  why << column.label << " has " << mops_text(capacity) << " MOPS against " << required
      << " required: "
      << (capacity_solves(capacity, required) ? "strictly more, so it solves it"
                                              : "not strictly more, so it does not");
  if (column.measured && s < column.t_e_s.size() && column.t_e_s[s] > 0) {
    why << " (t_e " << format("%.3f", column.t_e_s[s] * 1e3) << " ms against a budget of "
        << format("%.3f", scenario.budget_s() * 1e3) << " ms)";
  }
  why << "; the text says it " << (claim.solves ? "does." : "does not.");
  return why.str();
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

// Scenarios where a paper bar and the measured column of the same platform reach different
// verdicts, so that the effect of measuring instead of quoting is listed in full.
std::vector<std::string> verdict_changes(const ComparisonReport& report) {
  std::vector<std::string> out;
  for (const auto& paper : report.columns) {
    if (paper.measured || !paper.stands_for) continue;
    const CapacityColumn* measured = measured_column_for(report, *paper.stands_for);
    if (!measured) continue;
    int changed = 0;
    for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
      const int required = report.scenarios[s].required_mops();
      const bool by_paper = capacity_solves(paper.capacity_mops[s], required);
      const bool by_measure = capacity_solves(measured->capacity_mops[s], required);
      if (by_paper == by_measure) continue;
      ++changed;
      out.push_back(
          report.scenarios[s].name() + " (" + std::to_string(required) + " MOPS): " + paper.label +
          (by_paper ? " solves it, " : " does not solve it, ") + measured->label + " at " +
          mops_text(measured->capacity_mops[s]) + (by_measure ? " does." : " does not."));
    }
    if (changed == 0) {
      out.push_back(paper.label + " and " + measured->label + " reach the same verdict on all " +
                    std::to_string(report.scenarios.size()) + " scenarios.");
    }
  }
  return out;
}

// The paper's summary counts recomputed from its own capacities under the report's strict rule,
// each beside the count the paper states, and the scenarios where the strictness decides.
std::string paper_counts_sentence(const ComparisonReport& report) {
  std::ostringstream out;
  bool all_equal = true;
  std::vector<std::string> counts, ties;
  for (const auto& stated : paper::paper_summary()) {
    const CapacityColumn* column = nullptr;
    for (const auto& c : report.columns) {
      if (!c.measured && c.stands_for && *c.stands_for == stated.platform) column = &c;
    }
    const std::string label = paper::paper_platform(stated.platform).label;
    if (column == nullptr) {
      counts.push_back(label + ": no column in this report");
      all_equal = false;
      continue;
    }
    const SolvedCount n = report.solved(*column);
    all_equal = all_equal && n.solved == stated.solved;
    counts.push_back(label + " " + std::to_string(n.solved) + "/" + std::to_string(n.total) +
                     (n.solved == stated.solved
                          ? ""
                          : " (the paper says " + std::to_string(stated.solved) + ")"));
    for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
      if (column->capacity_mops[s] == report.scenarios[s].required_mops()) {
        ties.push_back(label + "'s " + mops_text(column->capacity_mops[s]) +
                       " MOPS does not solve " + report.scenarios[s].name() + "'s " +
                       std::to_string(report.scenarios[s].required_mops()));
      }
    }
  }
  out << "The paper's counts " << (all_equal ? "are reproduced" : "are not all reproduced")
      << " from its own capacities: ";
  for (std::size_t i = 0; i < counts.size(); ++i) out << (i ? ", " : "") << counts[i];
  out << ".";
  if (!ties.empty()) {
    out << " The rule is strict: ";
    for (std::size_t i = 0; i < ties.size(); ++i) out << (i ? "; " : "") << ties[i];
    out << ".";
  }
  return out.str();
}

}  // namespace

CapacityColumn paper_column(const paper::PaperPlatformFigure& figure, std::size_t scenarios) {
  CapacityColumn c;
  c.key = figure.key;
  c.label = figure.label + " (paper, " + format("%g", figure.capacity_mops) + ")";
  c.source = "the paper's figure: " + figure.where;
  c.stands_for = figure.platform;
  c.capacity_mops.assign(scenarios, figure.capacity_mops);
  return c;
}

const CapacityColumn& ComparisonReport::column(const std::string& key) const {
  for (const auto& c : columns) {
    if (c.key == key) return c;
  }
  throw std::out_of_range("no column '" + key + "' in the report");
}

SolvedCount ComparisonReport::solved(const CapacityColumn& column) const {
  return count_solved(column.capacity_mops, scenarios);
}

std::vector<Disagreement> find_disagreements(const ComparisonReport& report) {
  std::vector<Disagreement> out;
  for (const auto& claim : paper::paper_text_claims()) {
    for (const auto& assertion : claim.assertions) {
      const std::size_t s = scenario_index(report.scenarios, assertion.scenario);
      for (const auto& column : report.columns) {
        if (!column.stands_for || *column.stands_for != assertion.platform) continue;
        const double capacity = column.capacity_mops[s];
        const bool verdict = capacity_solves(capacity, report.scenarios[s].required_mops());
        if (verdict == assertion.solves) continue;
        Disagreement d;
        d.quote = claim.quote;
        d.column = column.label;
        d.scenario = assertion.scenario;
        d.required_mops = report.scenarios[s].required_mops();
        d.text_says_solves = assertion.solves;
        d.capacity_mops = capacity;
        d.verdict_solves = verdict;
        d.reason = disagreement_reason(report, column, s, assertion);
        out.push_back(std::move(d));
      }
    }
  }
  return out;
}

std::vector<std::string> quoted_requirement_mismatches(
    const std::vector<paper::Scenario>& scenarios) {
  std::vector<std::string> out;
  for (const auto& q : paper::paper_quoted_requirements()) {
    const std::size_t s = scenario_index(scenarios, q.scenario);
    const int table = scenarios[s].required_mops();
    if (static_cast<double>(table) == q.quoted_mops) continue;
    std::ostringstream line;
    line << "'" << q.quote << "': the text quotes " << q.quoted_mops << " MOPS for " << q.scenario
         << ", Table 4 says " << table << ". The tables and figures here use Table 4.";
    out.push_back(line.str());
  }
  return out;
}

namespace {

// Each column's capacity range and solved count beside what the paper says of its platform.
void summary_section(std::ostream& md, const ComparisonReport& report) {
  md << "## Summary, next to the paper's\n\n| platform | capacity (MOPS) | solved here | the paper "
        "says |\n|---|---|---|---|\n";
  for (const auto& column : report.columns) {
    double lo = column.capacity_mops.front(), hi = lo;
    for (double v : column.capacity_mops) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const SolvedCount n = report.solved(column);
    std::string paper = "";
    if (!column.measured && column.stands_for) {
      for (const auto& p : paper::paper_summary()) {
        if (p.platform == *column.stands_for) {
          paper = std::to_string(p.solved) + "/27 (" + std::to_string(p.percent) + " %)";
        }
      }
    }
    if (column.measured && column.stands_for) {
      for (const auto& p : paper::paper_summary()) {
        if (p.platform == *column.stands_for)
          paper = std::to_string(p.solved) + "/27 at " +
                  mops_text(paper::paper_platform(p.platform).capacity_mops);
      }
    }
    md << "| " << column.label << " | "
       << (hi - lo < 0.05 ? mops_text(lo) : mops_text(lo) + " to " + mops_text(hi)) << " | "
       << n.solved << "/" << n.total << " (" << format("%.1f", n.percent()) << " %) | "
       << (paper.empty() ? "-" : paper) << " |\n";
  }
  md << "\n" << paper_counts_sentence(report) << "\n\n";
}

// Every scenario's requirement and every column's capacity and verdict on it.
void scenario_section(std::ostream& md, const ComparisonReport& report) {
  md << "## Scenario by scenario\n\nEach cell: capacity in MOPS, and whether it solves the "
        "scenario.\n\n"
     << "| scenario | Mopc | required MOPS | t_e budget (ms) |";
  for (const auto& column : report.columns) md << " " << column.label << " |";
  md << "\n|---|---|---|---|";
  for (std::size_t c = 0; c < report.columns.size(); ++c) md << "---|";
  md << "\n";
  for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
    const paper::Scenario& sc = report.scenarios[s];
    md << "| " << sc.name() << " | " << format("%.1f M", sc.contributions_per_cycle() / 1e6)
       << " | " << sc.required_mops() << " | " << format("%.3f", sc.budget_s() * 1e3) << " |";
    for (const auto& column : report.columns) {
      const double v = column.capacity_mops[s];
      md << " " << mops_text(v) << " " << yes_no(capacity_solves(v, sc.required_mops())) << " |";
    }
    md << "\n";
  }
}

// Where the measurement and the paper's text part, and why.
void disagreement_section(std::ostream& md, const ComparisonReport& report) {
  md << "\n## Where our measurement and the paper's text disagree\n\n";
  const std::vector<Disagreement> disagreements = find_disagreements(report);
  if (disagreements.empty())
    md << "Nowhere: every sentence of §5 holds for every column standing for its platform.\n";
  for (const auto& d : disagreements) {
    md << "- **" << d.scenario << ", " << d.column << "** (" << d.required_mops
       << " MOPS required): the text says it " << (d.text_says_solves ? "solves" : "does not solve")
       << " it (\"" << d.quote << "\"); " << mops_text(d.capacity_mops) << " MOPS "
       << (d.verdict_solves ? "does" : "does not") << ". " << d.reason << "\n";
  }
  for (const auto& q : quoted_requirement_mismatches(report.scenarios)) md << "- " << q << "\n";
  md << "- Capacities: the paper's Stratix III and Stratix IV bars are Table 9's link rates ("
     << mops_text(paper::paper_platform(paper::PaperPlatform::StratixIII).capacity_mops) << " and "
     << mops_text(paper::paper_platform(paper::PaperPlatform::StratixIV).capacity_mops)
     << " MOPS); the co-simulated platforms deliver what the summary above shows, just under them: "
        "10 Gb/s Ethernet "
        "carries "
     << format("%.1f", stratix3_ethernet_facts().link_rate_m) << " M contributions/s, not "
     << mops_text(paper::paper_platform(paper::PaperPlatform::StratixIII).capacity_mops)
     << ", and the stream adds one flag bit per slot and a queue table to the " << ContributionBytes
     << " B per contribution (docs/design.md §6).\n";
  for (const auto& d : verdict_changes(report)) md << "- " << d << "\n";
}

// The measured verdicts a small change of platform or load would turn.
void marginal_section(std::ostream& md, const ComparisonReport& report) {
  md << "\n## Marginal verdicts\n\nMeasured capacities within 5 % of a scenario's requirement, "
        "where a small "
        "change of platform (framing, a clock) or, for this machine, of its load would turn the "
        "verdict:\n\n";
  int marginal = 0;
  for (const auto& column : report.columns) {
    if (!column.measured) continue;
    for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
      const double required = report.scenarios[s].required_mops();
      const double margin = (column.capacity_mops[s] - required) / required;
      if (std::abs(margin) >= 0.05) continue;
      ++marginal;
      md << "- " << report.scenarios[s].name() << " (" << required << " MOPS): " << column.label
         << " at " << mops_text(column.capacity_mops[s]) << " (" << format("%+.1f", margin * 100)
         << " %), " << (margin > 0 ? "solved" : "not solved") << "\n";
    }
  }
  if (marginal == 0) md << "- none\n";
}

// How each column was made.
void method_section(std::ostream& md, const ComparisonReport& report) {
  md << "\n## How each column was made\n\n";
  for (const auto& column : report.columns)
    md << "- **" << column.label << "**: " << column.source << "\n";
  for (const auto& m : report.method) md << "- " << m << "\n";
}

}  // namespace

std::string comparison_markdown(const ComparisonReport& report, const std::string& figure_name) {
  std::ostringstream md;
  md << "# Platform comparison: the 27 scenarios of Table 4 on every platform\n\n"
     << "Made by `" << report.command << "`"
     << (report.provenance.empty() ? "" : " (" + report.provenance + ")") << " on "
     << report.machine << " in " << format("%.0f", report.run_time_s)
     << " s. A platform solves a scenario when its capacity exceeds the scenario's required MOPS "
        "strictly "
        "(docs/design.md §8); measured capacities are contributions / t_e of the run named in the "
        "CSV.\n\n";
  md << "![capacity bars against each scenario's requirement](" << figure_name << ")\n\n";

  summary_section(md, report);
  scenario_section(md, report);
  disagreement_section(md, report);
  marginal_section(md, report);
  method_section(md, report);
  return md.str();
}

std::string comparison_csv(const ComparisonReport& report) {
  std::ostringstream csv;
  csv << "scenario,complexity,state,speed_mps,mopc,required_mops,budget_ms,column,label,measured,"
         "capacity_mops,"
         "t_e_ms,solved,measured_on\n";
  for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
    const paper::Scenario& sc = report.scenarios[s];
    for (const auto& column : report.columns) {
      const double t_e = s < column.t_e_s.size() ? column.t_e_s[s] : 0.0;
      csv << sc.name() << "," << paper::complexity_name(sc.complexity) << ","
          << paper::state_name(sc.state) << "," << format("%.1f", sc.speed_mps()) << ","
          << sc.contributions_per_cycle() << "," << sc.required_mops() << ","
          << format("%.6f", sc.budget_s() * 1e3) << "," << column.key << ",\"" << column.label
          << "\"," << (column.measured ? 1 : 0) << "," << format("%.4f", column.capacity_mops[s])
          << "," << (t_e > 0 ? format("%.6f", t_e * 1e3) : "") << ","
          << (capacity_solves(column.capacity_mops[s], sc.required_mops()) ? 1 : 0) << ","
          << (s < column.measured_on.size() ? column.measured_on[s] : "") << "\n";
    }
  }
  return csv.str();
}

}  // namespace emo::evaluation
