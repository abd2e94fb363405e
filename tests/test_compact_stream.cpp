// SPDX-License-Identifier: Apache-2.0
// The compact stream end to end through emocosim (docs/design.md §6, "The compact stream"): for
// every committed trace and for generated cycles of each complexity, on one replica and on eight,
// the results file of a compact run equals the paper run's byte for byte and the golden model's;
// the CC loads the parameter table once while it serves, and falls back to the paper's form,
// reported, when a cycle's distinct tuples do not fit the table it may use.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/report_json.hpp"
#include "tests/shell_command.hpp"

namespace {

const std::string Traces = EMO_SOURCE_DIR "/workload/traces/";

// The command's stdout and stderr together.
emo::test::ShellResult shell(const std::string& cmd) { return emo::test::run_shell(cmd + " 2>&1"); }

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string scratch(const std::string& name) { return ::testing::TempDir() + "compact_" + name; }

struct Source {
  std::string name;
  std::string trace;  // a committed trace, or empty: generated below
  std::string scenario;
  bool csv = false;
  std::size_t cycles = 0;  // what the report must list
};

void PrintTo(const Source& s, std::ostream* os) { *os << s.name; }

std::vector<Source> sources() {
  // The committed traces' cycles as `emotrace info` lists them; two generated below.
  return {{"simple_stressed_trace", Traces + "agent_simple_stressed_0.1.bin", "", false, 3},
          {"normal_normal_trace", Traces + "agent_normal_normal_1.0.bin", "", false, 4},
          {"complex_relaxed_trace", Traces + "agent_complex_relaxed_2.0.bin", "", false, 2},
          {"handmade_edge_cases", Traces + "handmade_edge_cases.csv", "", true, 1},
          {"generated_simple", "", "simple/normal/1.0", false, 2},
          {"generated_normal", "", "normal/stressed/1.0", false, 2},
          {"generated_complex", "", "complex/relaxed/2.0", false, 2}};
}

class CompactStream : public ::testing::TestWithParam<Source> {
 protected:
  // The trace to run: the committed one, or two generated cycles of the scenario (a second cycle of
  // the same character reuses the loaded table).
  std::string trace() {
    const Source& s = GetParam();
    if (!s.trace.empty()) return s.trace;
    const std::string path = scratch(s.name + ".bin");
    const emo::test::ShellResult g =
        shell(std::string(EMOTRACE_BINARY) + " generate --scenario " + s.scenario +
              " --seed 11 --cycles 2 --contributions 30000 --out " + path);
    EXPECT_EQ(g.status, 0) << g.output;
    return path;
  }
};

TEST_P(CompactStream, ResultsEqualThePaperFormsByteForByteAndTheGoldenModels) {
  const Source& s = GetParam();
  const std::string path = trace();
  const std::string extra = s.csv ? " --allow-non-finite" : "";
  const std::string golden = scratch(s.name + "_golden.csv");
  const emo::test::ShellResult g = shell(std::string(EMOTRACE_BINARY) + " golden --trace " + path +
                                         extra + " --results " + golden);
  ASSERT_EQ(g.status, 0) << g.output;
  const std::string expected = slurp(golden);
  ASSERT_GT(expected.size(), 50u);
  for (int replicas : {1, 8}) {
    std::string results[2];
    for (int compact = 0; compact < 2; ++compact) {
      const std::string tag =
          s.name + "_R" + std::to_string(replicas) + (compact ? "_compact" : "_paper");
      const std::string out = scratch(tag + ".csv"), json = scratch(tag + ".json");
      const emo::test::ShellResult r =
          shell(std::string(EMOCOSIM_BINARY) + " run --trace " + path + extra + " --replicas " +
                std::to_string(replicas) + " --no-progress --stream " +
                (compact ? "compact" : "paper") + " --results " + out + " --json " + json);
      ASSERT_EQ(r.status, 0) << tag << ": " << r.output;
      results[compact] = slurp(out);
      const nlohmann::json cycles = emo::test::report_cycles(emo::test::read_json_report(json));
      ASSERT_EQ(cycles.size(), s.cycles) << tag;
      // Every cycle ran in the form asked for: a compact run that fell back would prove nothing.
      for (const nlohmann::json& c : cycles) {
        EXPECT_EQ(c.at("form").get<std::string>(), compact ? "compact" : "paper")
            << tag << " cycle " << c.at("index");
        EXPECT_EQ(c.at("fallback").get<std::string>(), "") << tag << " cycle " << c.at("index");
      }
      if (compact) {
        // The table is loaded before the first cycle and only when it changes: the agent's
        // character is the same in every cycle of a trace.
        EXPECT_GT(cycles[0].at("table_load_bytes").get<std::uint64_t>(), 0u) << tag;
        for (std::size_t c = 1; c < cycles.size(); ++c)
          EXPECT_EQ(cycles[c].at("table_load_bytes").get<std::uint64_t>(), 0u)
              << tag << " cycle " << c;
      }
    }
    EXPECT_EQ(results[1], results[0])
        << s.name << " R=" << replicas << ": the compact run's results differ";
    EXPECT_EQ(results[0], expected)
        << s.name << " R=" << replicas << ": the results differ from the golden model's";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryTraceAndComplexity, CompactStream, ::testing::ValuesIn(sources()),
                         [](const auto& info) { return info.param.name; });

// A table the CC may use for fewer entries than the cycle's distinct tuples: the cycle goes in
// the paper's form, the report says so, and the results are the same.
TEST(CompactStreamFallback, TooManyTuplesForTheTableRunInThePapersFormReported) {
  const std::string trace = Traces + "agent_normal_normal_1.0.bin";
  const std::string out = scratch("fallback.csv"), json = scratch("fallback.json");
  const std::string golden = scratch("fallback_golden.csv");
  ASSERT_EQ(
      shell(std::string(EMOTRACE_BINARY) + " golden --trace " + trace + " --results " + golden)
          .status,
      0);
  const emo::test::ShellResult r =
      shell(std::string(EMOCOSIM_BINARY) + " run --trace " + trace +
            " --stream compact --table-depth 4 --no-progress --results " + out + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("FALLBACK from compact: more than 4 distinct parameter tuples"),
            std::string::npos)
      << r.output;
  const nlohmann::json cycles = emo::test::report_cycles(emo::test::read_json_report(json));
  ASSERT_EQ(cycles.size(), 4u);
  for (const nlohmann::json& c : cycles) {
    EXPECT_EQ(c.at("form").get<std::string>(), "paper") << "cycle " << c.at("index");
    EXPECT_NE(c.at("fallback").get<std::string>().find("more than 4 distinct parameter tuples"),
              std::string::npos)
        << "cycle " << c.at("index");
  }
  EXPECT_EQ(slurp(out), slurp(golden));
}

}  // namespace
