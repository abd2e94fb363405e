// SPDX-License-Identifier: Apache-2.0
// The comparison report's logic on the paper's own capacities: the strict rule, the
// paper's summary counts, the checks of §5's text, and the tables' shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "evaluation/comparison_table.hpp"
#include "evaluation/multicore_capacity.hpp"
#include "evaluation/scenario_verdict.hpp"
#include "paper/paper_claims.hpp"
#include "paper/platform_presets.hpp"
#include "paper/scenario.hpp"

using namespace emo;
using namespace emo::evaluation;

namespace {

ComparisonReport paper_only_report() {
  ComparisonReport report;
  report.scenarios = paper::all_scenarios();
  for (const auto& p : paper::paper_platforms())
    report.columns.push_back(paper_column(p, report.scenarios.size()));
  report.machine = "test";
  report.command = "test";
  return report;
}

CapacityColumn measured_column(const std::string& key, paper::PaperPlatform platform, double mops,
                               std::size_t n) {
  CapacityColumn c;
  c.key = key;
  c.label = key;
  c.measured = true;
  c.stands_for = platform;
  c.capacity_mops.assign(n, mops);
  c.t_e_s.assign(n, 0.01);
  c.measured_on.assign(n, "synthetic");
  return c;
}

}  // namespace

TEST(ReportVerdicts, ACapacityMustExceedTheRequirementStrictly) {
  EXPECT_FALSE(capacity_solves(25, 25));
  EXPECT_TRUE(capacity_solves(25.001, 25));
  EXPECT_FALSE(capacity_solves(24.999, 25));
  // The case that makes the single core's 15: its 25 MOPS against simple/relaxed/1.0's 25.
  const paper::Scenario s = paper::parse_scenario("simple/relaxed/1.0");
  ASSERT_EQ(s.required_mops(), 25);
  EXPECT_FALSE(capacity_solves(
      paper::paper_platform(paper::PaperPlatform::SingleCore).capacity_mops, s.required_mops()));
}

TEST(ReportVerdicts, ThePapersCapacitiesGiveItsSummary) {
  const auto scenarios = paper::all_scenarios();
  ASSERT_EQ(scenarios.size(), 27u);
  EXPECT_EQ(
      count_solved(paper::paper_platform(paper::PaperPlatform::QuadCore).capacity_mops, scenarios)
          .solved,
      24);
  EXPECT_EQ(
      count_solved(paper::paper_platform(paper::PaperPlatform::SingleCore).capacity_mops, scenarios)
          .solved,
      15);
  EXPECT_EQ(
      count_solved(paper::paper_platform(paper::PaperPlatform::StratixIV).capacity_mops, scenarios)
          .solved,
      27);
  // Every summary the paper states, and its percentage to within its rounding (15/27 = 55.6 %,
  // which the paper writes 55 %).
  for (const auto& summary : paper::paper_summary()) {
    const SolvedCount n =
        count_solved(paper::paper_platform(summary.platform).capacity_mops, scenarios);
    EXPECT_EQ(n.solved, summary.solved) << summary.quote;
    EXPECT_LT(std::abs(n.percent() - summary.percent), 1.0) << summary.quote;
  }
}

TEST(ReportVerdicts, TheOtherBarsCountAsTheTableSays) {
  const auto scenarios = paper::all_scenarios();
  // 40 MOPS exceeds every requirement up to 39: 20 of the 27; 46 the same set (none lies
  // in 40..45).
  EXPECT_EQ(count_solved(40, scenarios).solved, 20);
  EXPECT_EQ(count_solved(46, scenarios).solved, 20);
  // Just under 39 loses complex/stressed/2.0.
  EXPECT_EQ(count_solved(38.4, scenarios).solved, 19);
  EXPECT_EQ(count_solved(200, scenarios).solved,
            26);  // 200 does not exceed complex/relaxed/2.0's 200
}

TEST(ReportVerdicts, ThePapersTextDisagreesWithItsOwnCapacitiesInExactlyTheKnownPlaces) {
  const ComparisonReport report = paper_only_report();
  const auto d = find_disagreements(report);
  ASSERT_EQ(d.size(), 2u);
  // docs/design.md §8: Table 9's 40 MOPS exceeds 39, the text says Stratix III fails it.
  EXPECT_EQ(d[0].scenario, "complex/stressed/2.0");
  EXPECT_EQ(d[0].required_mops, 39);
  EXPECT_FALSE(d[0].text_says_solves);
  EXPECT_TRUE(d[0].verdict_solves);
  // The sentence that has Stratix III failing complex/normal/1.0 (33 MOPS) against its 40.
  EXPECT_EQ(d[1].scenario, "complex/normal/1.0");
  EXPECT_FALSE(d[1].text_says_solves);
  EXPECT_NE(d[1].reason.find("contradicts itself"), std::string::npos);
}

TEST(ReportVerdicts, AMeasuredStratixIIIUnder39SidesWithTheText) {
  ComparisonReport report = paper_only_report();
  report.columns.push_back(
      measured_column("s3", paper::PaperPlatform::StratixIII, 38.4, report.scenarios.size()));
  report.columns.push_back(
      measured_column("s4", paper::PaperPlatform::StratixIV, 200.9, report.scenarios.size()));
  const auto d = find_disagreements(report);
  // The paper bar's two, and the measured column's complex/normal/1.0 (38.4 > 33 solves it).
  ASSERT_EQ(d.size(), 3u);
  for (const auto& x : d) {
    if (x.column == "s3") {
      EXPECT_EQ(x.scenario, "complex/normal/1.0");
    }
    EXPECT_NE(x.column, "s4");
  }
  // The paper-bar reason cites the measurement.
  EXPECT_NE(d[0].reason.find("38.4"), std::string::npos);
  EXPECT_NE(d[0].reason.find("sides with the text"), std::string::npos) << d[0].reason;
}

TEST(ReportVerdicts, AMeasuredStratixIIIOver39SidesWithTable9AndIsListed) {
  ComparisonReport report = paper_only_report();
  report.columns.push_back(
      measured_column("s3", paper::PaperPlatform::StratixIII, 39.7, report.scenarios.size()));
  const auto d = find_disagreements(report);
  // The paper bar's two, and the measured column's complex/stressed/2.0 (39.7 > 39 solves it
  // where the text says it does not) and complex/normal/1.0.
  ASSERT_EQ(d.size(), 4u);
  EXPECT_NE(d[0].reason.find("sides with Table 9"), std::string::npos) << d[0].reason;
  EXPECT_NE(d[0].reason.find("39.7"), std::string::npos) << d[0].reason;
  EXPECT_NE(d[0].reason.find("1.8 % above 39"), std::string::npos) << d[0].reason;
  const auto it = std::find_if(d.begin(), d.end(), [](const Disagreement& x) {
    return x.column == "s3" && x.scenario == "complex/stressed/2.0";
  });
  ASSERT_NE(it, d.end());
  EXPECT_FALSE(it->text_says_solves);
  EXPECT_TRUE(it->verdict_solves);
}

TEST(ReportVerdicts, AMeasuredStratixIVUnder200WouldBeListed) {
  ComparisonReport report = paper_only_report();
  report.columns.push_back(
      measured_column("s4", paper::PaperPlatform::StratixIV, 199.5, report.scenarios.size()));
  const auto d = find_disagreements(report);
  const auto it =
      std::find_if(d.begin(), d.end(), [](const Disagreement& x) { return x.column == "s4"; });
  ASSERT_NE(it, d.end());
  EXPECT_EQ(it->scenario, "complex/relaxed/2.0");
  EXPECT_TRUE(it->text_says_solves);
  EXPECT_FALSE(it->verdict_solves);
}

TEST(ReportVerdicts, TheTextsQuotedRequirementsThatDifferFromTable4AreListed) {
  const auto lines = quoted_requirement_mismatches(paper::all_scenarios());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("38"), std::string::npos);
  EXPECT_NE(lines[0].find("Table 4 says 33"), std::string::npos);
  EXPECT_NE(lines[1].find("Table 4 says 51"), std::string::npos);
}

TEST(ReportVerdicts, TheTablesHaveARowPerScenario) {
  ComparisonReport report = paper_only_report();
  report.columns.push_back(
      measured_column("s3", paper::PaperPlatform::StratixIII, 38.4, report.scenarios.size()));
  const std::string csv = comparison_csv(report);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'),
            1 + 27 * static_cast<long>(report.columns.size()));
  EXPECT_EQ(csv.rfind("scenario,complexity,state,", 0), 0u);
  const std::string md = comparison_markdown(report, "figure.png");
  for (const auto& s : report.scenarios)
    EXPECT_NE(md.find("| " + s.name() + " |"), std::string::npos) << s.name();
  EXPECT_NE(md.find("![capacity bars"), std::string::npos);
}

// The sentence that gives the paper's counts is computed from the columns, not written out: on the
// paper's own capacities it reproduces 24, 15 and 27, and with another single-core capacity it
// says what that capacity solves and that the paper's count is not reproduced.
TEST(ReportVerdicts, ThePapersCountsAreComputedFromTheColumns) {
  ComparisonReport report = paper_only_report();
  const std::string md = comparison_markdown(report, "figure.png");
  EXPECT_NE(
      md.find(
          "The paper's counts are reproduced from its own capacities: Quad core 24/27, Single core "
          "15/27, Stratix IV 27/27. The rule is strict: Single core's 25.0 MOPS does not solve "
          "simple/relaxed/1.0's 25."),
      std::string::npos)
      << md.substr(0, 2000);

  for (auto& c : report.columns) {
    if (!c.measured && c.stands_for == paper::PaperPlatform::SingleCore)
      c.capacity_mops.assign(c.capacity_mops.size(), 30.5);
  }
  int solved_at_30_5 = 0;
  for (const auto& s : report.scenarios) solved_at_30_5 += 30.5 > s.required_mops() ? 1 : 0;
  ASSERT_NE(solved_at_30_5, 15);
  const std::string changed = comparison_markdown(report, "figure.png");
  EXPECT_NE(changed.find("are not all reproduced"), std::string::npos);
  EXPECT_NE(
      changed.find("Single core " + std::to_string(solved_at_30_5) + "/27 (the paper says 15)"),
      std::string::npos);
  EXPECT_EQ(changed.find("The rule is strict"), std::string::npos)
      << "no capacity equals a requirement now";
}

// The figures in the report's prose come from the presets: the Ethernet link's contribution rate
// and datagram, the Stratix III replicas' compute ceiling.
TEST(ReportVerdicts, TheProsesFiguresComeFromThePresets) {
  ComparisonReport report = paper_only_report();
  report.columns.push_back(
      measured_column("s3", paper::PaperPlatform::StratixIII, 39.66, report.scenarios.size()));
  const std::string md = comparison_markdown(report, "figure.png");
  const auto& platform = paper::find_platform("stratix3-ethernet");
  const auto& link = paper::find_link(platform.link);
  const auto& device = paper::find_device(platform.device);
  char rate[32], compute[32];
  std::snprintf(rate, sizeof rate, "%.1f M contributions/s",
                paper::link_contribution_rate(link, 24) / 1e6);
  std::snprintf(compute, sizeof compute, "%d replicas could do %.0f MOPS", device.max_replicas,
                std::floor(device.max_replicas * paper::fmax_for(device, device.max_replicas).mhz));
  EXPECT_NE(md.find(rate), std::string::npos) << rate;
  EXPECT_NE(md.find(compute), std::string::npos) << compute;
  EXPECT_NE(md.find(std::to_string(link.max_payload_bytes) + " B UDP datagrams paying " +
                    std::to_string(link.overhead_bytes) + " B"),
            std::string::npos);
  // The paper's figures for the same platform, which the presets must agree with.
  EXPECT_STREQ(rate, "39.9 M contributions/s");
  EXPECT_STREQ(compute, "7 replicas could do 1467 MOPS");
}

TEST(ReportVerdicts, EveryClaimNamesARealScenario) {
  const auto scenarios = paper::all_scenarios();
  std::size_t assertions = 0;
  for (const auto& claim : paper::paper_text_claims()) {
    for (const auto& a : claim.assertions) {
      ++assertions;
      EXPECT_NO_THROW(paper::parse_scenario(a.scenario)) << claim.quote;
      EXPECT_EQ(paper::parse_scenario(a.scenario).name(), a.scenario) << claim.quote;
    }
  }
  EXPECT_GT(assertions, 100u);
}

TEST(ReportVerdicts, MulticoreMeasurementsSurviveTheirCsv) {
  std::vector<MulticoreMeasurement> m(2);
  m[0].scenario = "complex/relaxed/2.0";
  m[0].cores = 2;
  m[0].kernel = "vector";
  m[0].vector_target = "AVX3";
  m[0].median_t_e_s = 0.0323456789;
  m[0].median_mops = 61.83;
  m[0].min_mops = 60.1;
  m[0].states_equal_golden = true;
  m[0].pinned = true;
  m[0].realtime = false;
  m[0].setup_note = "pinned to CPU 0, 1, normal priority";
  m[1].scenario = "simple/stressed/0.1";
  m[1].cores = 1;
  const std::string path = ::testing::TempDir() + "/multicore_roundtrip.csv";
  {
    std::ofstream out(path);
    out << multicore_measurements_csv(m);
  }
  const auto back = read_multicore_measurements_csv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].scenario, m[0].scenario);
  EXPECT_EQ(back[0].cores, 2u);
  EXPECT_EQ(back[0].kernel, "vector");
  EXPECT_EQ(back[0].vector_target, "AVX3");
  EXPECT_EQ(back[1].kernel, "scalar");
  EXPECT_EQ(back[1].vector_target, "");
  EXPECT_DOUBLE_EQ(back[0].median_t_e_s, m[0].median_t_e_s);
  EXPECT_DOUBLE_EQ(back[0].median_mops, m[0].median_mops);
  EXPECT_TRUE(back[0].states_equal_golden);
  EXPECT_TRUE(back[0].pinned);
  EXPECT_FALSE(back[0].realtime);
  EXPECT_EQ(back[0].setup_note,
            "pinned to CPU 0; 1; normal priority");  // commas kept out of the field
  EXPECT_EQ(back[1].scenario, m[1].scenario);
  // A kernel the report does not know is refused, naming the line.
  {
    std::ofstream out(path);
    std::string text = multicore_measurements_csv(m);
    text.replace(text.find(",vector,"), 8, ",simd,");
    out << text;
  }
  try {
    read_multicore_measurements_csv(path);
    ADD_FAILURE() << "a row with kernel 'simd' was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2: kernel 'simd' is neither scalar nor vector"),
              std::string::npos)
        << e.what();
  }
}
