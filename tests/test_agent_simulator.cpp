// SPDX-License-Identifier: Apache-2.0
// The agent simulator: scenarios, the character file, determinism, cycle size, and the closed
// loop (emotional states computed by the golden model drive what the agenda does).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"
#include "tests/test_seed.hpp"
#include "workload/agent/agent_simulator.hpp"

namespace emo {
namespace {

const std::map<std::string, std::uint64_t> TableMopc = {
    {"simple", 500'000}, {"normal", 1'000'000}, {"complex", 2'000'000}};
const std::map<std::string, int> Table4 = {
    {"simple/stressed/0.1", 3},  {"simple/stressed/1.0", 5},   {"simple/stressed/2.0", 11},
    {"simple/normal/0.1", 4},    {"simple/normal/1.0", 8},     {"simple/normal/2.0", 17},
    {"simple/relaxed/0.1", 13},  {"simple/relaxed/1.0", 25},   {"simple/relaxed/2.0", 51},
    {"normal/stressed/0.1", 6},  {"normal/stressed/1.0", 11},  {"normal/stressed/2.0", 19},
    {"normal/normal/0.1", 8},    {"normal/normal/1.0", 17},    {"normal/normal/2.0", 33},
    {"normal/relaxed/0.1", 26},  {"normal/relaxed/1.0", 49},   {"normal/relaxed/2.0", 99},
    {"complex/stressed/0.1", 9}, {"complex/stressed/1.0", 21}, {"complex/stressed/2.0", 39},
    {"complex/normal/0.1", 17},  {"complex/normal/1.0", 33},   {"complex/normal/2.0", 68},
    {"complex/relaxed/0.1", 51}, {"complex/relaxed/1.0", 99},  {"complex/relaxed/2.0", 200}};

TEST(AgentScenario, AllTwentySevenByNameWithTheirBudgets) {
  const std::vector<paper::Scenario> all = paper::all_scenarios();
  ASSERT_EQ(all.size(), 27u);
  std::map<std::string, int> names;
  for (const paper::Scenario& s : all) {
    ++names[s.name()];
    const paper::Scenario back = paper::parse_scenario(s.name());
    EXPECT_EQ(back.name(), s.name());
    // The paper's Tables 1 and 4, written here from the paper, not read from paper/: Mopc by
    // complexity (0.5 / 1 / 2 M), the required MOPS by problem, state and speed, the budget
    // Mopc / MOPS.
    const auto mopc = TableMopc.find(s.name().substr(0, s.name().find('/')));
    const auto mops = Table4.find(s.name());
    ASSERT_NE(mopc, TableMopc.end()) << s.name();
    ASSERT_NE(mops, Table4.end()) << s.name();
    EXPECT_EQ(s.contributions_per_cycle(), mopc->second) << s.name();
    EXPECT_EQ(s.required_mops(), mops->second) << s.name();
    EXPECT_NEAR(s.budget_s(), static_cast<double>(mopc->second) / (mops->second * 1e6), 1e-15)
        << s.name();
    EXPECT_NEAR(s.attention_cycle_s() * s.epsilon_high(), s.budget_s(), 1e-15);
  }
  EXPECT_EQ(names.size(), 27u);
  const paper::Scenario c = paper::parse_scenario("complex/relaxed/2.0");
  EXPECT_EQ(c.contributions_per_cycle(), 2000000u);
  EXPECT_EQ(c.required_mops(), 200);
  EXPECT_DOUBLE_EQ(c.budget_s(), 0.01);
  EXPECT_DOUBLE_EQ(c.epsilon_high(), 0.1);
  EXPECT_EQ(paper::parse_scenario("simple/stressed/0.1").required_mops(), 3);
  EXPECT_EQ(paper::parse_scenario("normal/normal/1").required_mops(), 17);
  EXPECT_DOUBLE_EQ(paper::parse_scenario("normal/stressed/2.0").epsilon_low(), 0.25);
  for (const char* bad : {"", "complex", "complex/relaxed", "complex/relaxed/3.0",
                          "hard/relaxed/1.0", "complex/calm/1.0", "complex/relaxed/1.0/x"})
    EXPECT_THROW(paper::parse_scenario(bad), std::invalid_argument) << bad;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AgentCharacter, ShippedFileIsTheCompiledInDefaultAndParses) {
  const std::string path =
      std::string(EMOCOSIM_SOURCE_DIR) + "/workload/agent/default_character.ini";
  EXPECT_EQ(read_text(path), workload::default_character_text());
  const workload::Character c = workload::load_character(path);
  EXPECT_EQ(c.of(workload::Appraisal::Importance).w, golden::bits_of(0.30f));
  EXPECT_EQ(c.of(workload::Appraisal::CollisionRisk).dx, golden::bits_of(10.0f));
  // Round trip through the exact INI form and through a trace header's entries.
  const workload::Character again = workload::parse_character(c.to_ini(), "to_ini");
  EXPECT_EQ(again.entries(), c.entries());
  EXPECT_EQ(workload::Character::from_entries(c.entries()).entries(), c.entries());
}

std::string character_error(const std::string& text) {
  try {
    workload::parse_character(text, "my.ini");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AgentCharacter, ErrorsNameTheFileAndLine) {
  std::string text = workload::default_character_text();
  std::string e = character_error(text + "\n[importance]\n");
  EXPECT_NE(e.find("my.ini: line "), std::string::npos) << e;
  EXPECT_NE(e.find("appears twice"), std::string::npos) << e;
  e = character_error("[fear]\nx0 = 1\n");
  EXPECT_EQ(e, "my.ini: line 1: unknown contribution type [fear]");
  e = character_error("[importance]\nx0 = half\n");
  EXPECT_EQ(e, "my.ini: line 2: x0: 'half' is not a number");
  e = character_error("[importance]\nx0 = 0.5\n");
  EXPECT_NE(e.find("lacks key 'dx'"), std::string::npos) << e;
  e = character_error("[importance]\nslope = 0.5\n");
  EXPECT_NE(e.find("my.ini: line 2: unknown key 'slope'"), std::string::npos) << e;
  e = character_error("[importance]\nx0 = inf\n");
  EXPECT_NE(e.find("non-finite"), std::string::npos) << e;
}

TEST(AgentSimulator, SameSeedSameCyclesOtherSeedOtherCycles) {
  const paper::Scenario s = paper::parse_scenario("normal/relaxed/1.0");
  workload::AgentSimulator a(s, workload::default_character(), 77, 20000);
  workload::AgentSimulator b(s, workload::default_character(), 77, 20000);
  workload::AgentSimulator c(s, workload::default_character(), 78, 20000);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(a.cycle() == b.cycle()) << "cycle " << k;
    EXPECT_FALSE(a.cycle() == c.cycle()) << "cycle " << k;
    a.advance();
    b.advance();
    c.advance();
  }
}

// docs/design.md §7: growth is admitted only while the cycle stays within its Mopc, which it then
// holds within 0.01 %, at about 3.98 contributions per emotion (3.974 to 3.989 over the 27
// scenarios, three cycles each, five seeds).
void expect_size(const AttentionCycle& cycle, std::uint64_t target, const std::string& what) {
  const std::uint64_t contributions = cycle.contribution_count();
  EXPECT_LE(contributions, target) << what;
  EXPECT_GE(static_cast<double>(contributions), 0.9999 * static_cast<double>(target)) << what;
  const double per_emotion =
      static_cast<double>(contributions) / static_cast<double>(cycle.emotion_count());
  std::printf("%s: %llu contributions (Mopc %llu), %.4f per emotion\n", what.c_str(),
              static_cast<unsigned long long>(contributions),
              static_cast<unsigned long long>(target), per_emotion);
  EXPECT_NEAR(per_emotion, 3.98, 0.01) << what;
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
    const std::size_t n = cycle.contribution_count(e);
    ASSERT_TRUE(n >= 1 && n <= 6) << what << " emotion " << e;
  }
}

TEST(AgentSimulator, FullSizeCyclesHoldTheirMopcWithinAHundredthOfAPercent) {
  const std::uint64_t seed = test::test_seed("agent full-size cycles");
  for (const char* name : {"simple/normal/0.1", "normal/stressed/2.0"}) {
    workload::AgentSimulator agent(paper::parse_scenario(name), workload::default_character(),
                                   seed);
    const std::uint64_t target = paper::parse_scenario(name).contributions_per_cycle();
    for (int k = 0; k < 3; ++k) {
      expect_size(agent.cycle(), target, std::string(name) + " cycle " + std::to_string(k));
      agent.advance();
    }
  }
  workload::AgentSimulator complex(paper::parse_scenario("complex/normal/1.0"),
                                   workload::default_character(), seed);
  expect_size(complex.cycle(), 2000000, "complex/normal/1.0 cycle 0");
  complex.advance();
  expect_size(complex.cycle(), 2000000, "complex/normal/1.0 cycle 1");
}

TEST(AgentSimulator, EvaluatesEachCycleWithTheGoldenModel) {
  workload::AgentSimulator agent(paper::parse_scenario("simple/relaxed/1.0"),
                                 workload::default_character(), 3, 5000);
  const AttentionCycle before = agent.cycle();
  agent.advance();
  EXPECT_EQ(agent.last_results(), golden::golden_results(before));
}

TEST(AgentSimulator, TheAgendaGrowsAndShrinksThroughTheLoop) {
  const std::uint64_t seed = test::test_seed("agent loop");
  workload::AgentSimulator agent(paper::parse_scenario("normal/normal/1.0"),
                                 workload::default_character(), seed, 60000);
  std::uint64_t fired = 0, spawned = 0, solved = 0, abandoned = 0;
  std::uint32_t depth = 0;
  std::uint64_t types_seen[workload::ProblemTypeCount] = {};
  for (int k = 0; k < 30; ++k) {
    agent.advance();
    const workload::AgentStatistics& s = agent.statistics();
    fired += s.decisions_fired;
    spawned += s.spawned;
    solved += s.solved;
    abandoned += s.abandoned;
    depth = std::max(depth, s.max_depth);
    EXPECT_GT(s.attended, 0u);
    for (int t = 0; t < workload::ProblemTypeCount; ++t) types_seen[t] += s.problems_by_type[t];
  }
  EXPECT_GT(fired, 0u);
  EXPECT_GT(spawned, 0u);
  EXPECT_GT(solved, 0u);
  EXPECT_GT(abandoned, 0u);
  EXPECT_GE(depth, 5u);  // service -> displacement -> path planning (x2) -> trajectory -> motor
  for (int t = 0; t < workload::ProblemTypeCount; ++t)
    EXPECT_GT(types_seen[t], 0u) << workload::problem_name(static_cast<workload::ProblemType>(t));
}

// The loop is closed: a character whose decision points can never reach half their range (all
// non-intrinsic weights zero) fires nothing and builds no sub-problem, with the same seed.
TEST(AgentSimulator, EmotionalStatesDecideWhatHappens) {
  workload::Character numb = workload::default_character();
  for (int a = workload::IntrinsicContributions; a < workload::AppraisalCount; ++a) {
    workload::ContributionParameters p = numb.of(static_cast<workload::Appraisal>(a));
    p.w = 0;
    numb.set(static_cast<workload::Appraisal>(a), p);
  }
  const paper::Scenario s = paper::parse_scenario("normal/normal/1.0");
  workload::AgentSimulator normal(s, workload::default_character(), 9, 20000);
  workload::AgentSimulator unmoved(s, numb, 9, 20000);
  std::uint64_t fired_normal = 0, fired_unmoved = 0, spawned_unmoved = 0;
  for (int k = 0; k < 10; ++k) {
    normal.advance();
    unmoved.advance();
    fired_normal += normal.statistics().decisions_fired;
    fired_unmoved += unmoved.statistics().decisions_fired;
    spawned_unmoved += unmoved.statistics().spawned;
  }
  EXPECT_GT(fired_normal, 0u);
  EXPECT_EQ(fired_unmoved, 0u);
  EXPECT_EQ(spawned_unmoved, 0u);
}

// Appraisals move with the robot's speed: between two cycles the spatial appraisals of the same
// intrinsic emotions (confidence on observations and opportunity, contributions 1 and 5, which
// change with the distance travelled) change more at 2 m/s than at 0.1 m/s.
double mean_appraisal_change(const char* scenario) {
  workload::AgentSimulator agent(paper::parse_scenario(scenario), workload::default_character(), 21,
                                 30000);
  const AttentionCycle before = agent.cycle();
  agent.advance();
  const AttentionCycle& after = agent.cycle();
  std::map<std::uint64_t, std::size_t> index;
  for (std::size_t e = 0; e < after.emotion_count(); ++e) index[after.emotion_id(e)] = e;
  double change = 0;
  std::size_t n = 0;
  for (std::size_t e = 0; e < before.emotion_count(); ++e) {
    const auto it = index.find(before.emotion_id(e));
    if (before.emotion_id(e) % 4 != 0 || it == index.end()) continue;  // intrinsic emotions only
    for (std::size_t i : {1, 5}) {
      change += std::fabs(golden::float_of(after.contributions_of(it->second)[i].a) -
                          golden::float_of(before.contributions_of(e)[i].a));
      ++n;
    }
  }
  return change / static_cast<double>(n);
}

TEST(AgentSimulator, AppraisalsMoveWithTheRobotsSpeed) {
  const double slow = mean_appraisal_change("normal/normal/0.1");
  const double fast = mean_appraisal_change("normal/normal/2.0");
  EXPECT_GT(fast, 2 * slow) << "slow " << slow << " fast " << fast;
}

TEST(AgentSimulator, TraceHeaderDescribesTheRun) {
  workload::AgentSimulator agent(paper::parse_scenario("complex/relaxed/2.0"),
                                 workload::default_character(), 5, 1000);
  const workload::TraceHeader h = agent.trace_header();
  EXPECT_EQ(h.scenario, "complex/relaxed/2.0");
  EXPECT_EQ(h.seed, 5u);
  EXPECT_DOUBLE_EQ(h.budget_s, 0.01);
  EXPECT_DOUBLE_EQ(h.attention_cycle_s, 0.1);
  EXPECT_EQ(h.target_contributions, 1000u);
  EXPECT_EQ(h.character.size(), static_cast<std::size_t>(workload::AppraisalCount));
}

}  // namespace
}  // namespace emo
