// SPDX-License-Identifier: Apache-2.0
// emoregress (make regress) on a stand-in suite: a script that writes a gtest XML report and fails
// one testcase under one seed. The table, the JUnit file with each testcase's seed, the replay
// command for the failure and the exit status must say exactly that.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "tests/shell_command.hpp"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct ToolRun {
  int status;
  std::string out;
};

ToolRun run_tool(const std::string& args) {
  const emo::test::ShellResult r =
      emo::test::run_shell(std::string(EMOREGRESS_BINARY) + " " + args + " 2>&1");
  return {r.status, r.output};
}

// A suite that passes Math.Adds always and fails Math.Flips when EMOCOSIM_SEED is 2
// (tests/regress_stand_in_suite.sh, shared with the Slurm launcher's test).
std::string write_stand_in_suite(const std::string& dir) {
  const std::string path = dir + "/fake_suite.sh";
  std::filesystem::copy_file(STAND_IN_SUITE, path,
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  return path;
}

// The words of the table row that starts with `name`.
std::string table_row(const std::string& out, const std::string& name) {
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first, rest, w;
    words >> first;
    if (first != name) continue;
    while (words >> w) rest += (rest.empty() ? "" : " ") + w;
    return rest;
  }
  return "(no row " + name + ")";
}

}  // namespace

TEST(Regress, TheTableTheJunitAndTheReplayCommandSayWhichSeedFailed) {
  const std::string dir = ::testing::TempDir() + "/regress_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string suite = write_stand_in_suite(dir);
  std::ofstream(dir + "/suites.txt") << "fake " << suite << "\n";
  const ToolRun r =
      run_tool("--seeds 3 --jobs 2 --suites " + dir + "/suites.txt --out " + dir + "/out");
  EXPECT_EQ(r.status, 1) << r.out;
  // The table: seed 1 and 3 pass both, seed 2 one of two.
  EXPECT_EQ(table_row(r.out, "fake"), "2/2 1/2 2/2") << r.out;
  EXPECT_NE(r.out.find("FAILED Math.Flips seed 2; replay: EMOCOSIM_SEED=2 " + suite +
                       " --gtest_filter=Math.Flips"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("FAILED Math.Adds"), std::string::npos) << r.out;
  const std::string junit = slurp(dir + "/out/junit.xml");
  EXPECT_NE(junit.find("tests=\"6\" failures=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"Math.Flips [seed 2]\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<property name=\"seed\" value=\"3\"/>"), std::string::npos) << junit;
  EXPECT_NE(junit.find("<failure message=\"flipped under seed 2\"/>"), std::string::npos) << junit;

  // Every seed passing: exit 0.
  const ToolRun ok =
      run_tool("--seeds 1 --first-seed 5 --suites " + dir + "/suites.txt --out " + dir + "/out5");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("every test passed with every seed"), std::string::npos) << ok.out;
}

TEST(Regress, ASuiteThatWritesNoReportIsAnErrorNotAPass) {
  const std::string dir = ::testing::TempDir() + "/regress_crash";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/suites.txt") << "crash /bin/false\n";
  const ToolRun r = run_tool("--seeds 1 --suites " + dir + "/suites.txt --out " + dir + "/out");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(table_row(r.out, "crash"), "ERROR") << r.out;
  EXPECT_NE(r.out.find("FAILED crash seed 1: "), std::string::npos) << r.out;
  // Bad options: one line, exit 2.
  EXPECT_EQ(run_tool("--seeds 0 --suites " + dir + "/suites.txt").status, 2);
  EXPECT_EQ(run_tool("--seeds 1 --suites " + dir + "/missing.txt").status, 2);
}
