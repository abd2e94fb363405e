// SPDX-License-Identifier: Apache-2.0
// cli/: the replica list every tool reads, the exit code and the one stderr line each kind of
// failure gets, and --help.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "core/beat.hpp"
#include "workload/trace/trace_error.hpp"

namespace emo {
namespace {

namespace po = boost::program_options;

TEST(ReplicaList, TakesACountARangeAListAndAMix) {
  EXPECT_EQ(cli::parse_replica_list("--replicas", "8"), (std::vector<int>{8}));
  EXPECT_EQ(cli::parse_replica_list("--replicas", "1..4"), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(cli::parse_replica_list("--replicas", "1,4,8"), (std::vector<int>{1, 4, 8}));
  EXPECT_EQ(cli::parse_replica_list("--replicas", "1..3,8,12"), (std::vector<int>{1, 2, 3, 8, 12}));
  EXPECT_EQ(cli::parse_replica_list("--replicas", "16"), (std::vector<int>{MaxReplicas}));
}

// The message of what parse_replica_list throws for `text`, or "" when it accepts it.
std::string refusal(const std::string& text, const std::string& option = "--replicas") {
  try {
    cli::parse_replica_list(option, text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ReplicaList, RefusesWithOneLineNamingTheOptionAndTheText) {
  for (const std::string text :
       {"", "abc", "8x", " 8", "-1", "1,,2", "1,", "1..", "..4", "1...4", "1..2..3", "+3"}) {
    const std::string message = refusal(text);
    EXPECT_EQ(message, "--replicas '" + text + "': expected N, A..B or A,B,C") << text;
  }
  EXPECT_EQ(refusal("0"), "--replicas '0': 0 is not in 1..16");
  EXPECT_EQ(refusal("1..17"), "--replicas '1..17': 17 is not in 1..16");
  EXPECT_EQ(refusal("4,99999999999"), "--replicas '4,99999999999': 99999999999 is not in 1..16");
  EXPECT_EQ(refusal("8..2"), "--replicas '8..2': 8..2 is empty");
  // Refused from its bounds: expanded first, this range would be 2^31 counts.
  EXPECT_EQ(refusal("1..2147483647"), "--replicas '1..2147483647': 2147483647 is not in 1..16");
  EXPECT_EQ(refusal("x", "--counts"), "--counts 'x': expected N, A..B or A,B,C");
}

TEST(Unsigned, TakesOnlyAWholeNumberThatFits) {
  EXPECT_EQ(cli::parse_unsigned("--n", "keep:0", "0"), 0u);
  EXPECT_EQ(cli::parse_unsigned("--n", "keep:18446744073709551615", "18446744073709551615"),
            ~std::uint64_t{0});
  for (const std::string number :
       {"", "-1", "+1", " 1", "1 ", "12x", "0x10", "1e3", "18446744073709551616"}) {
    try {
      cli::parse_unsigned("--n", "keep:" + number, number);
      ADD_FAILURE() << "accepted '" << number << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "--n 'keep:" + number + "': '" + number +
                                           "' is not a whole number in 0..18446744073709551615");
    }
  }
}

TEST(OutputPath, RefusesAFolderOrAnUnwritablePlaceAndLeavesNothing) {
  const std::string dir = ::testing::TempDir() + "output_path_check";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_NO_THROW(cli::check_output_path("--out", dir + "/fine.csv"));
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "the probe is removed, the target not made";
  const auto refusal = [](const std::string& path) -> std::string {
    try {
      cli::check_output_path("--out", path);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal(dir), "--out " + dir + ": is a folder, not a file");
  EXPECT_EQ(
      refusal(dir + "/missing/x.csv").rfind("--out " + dir + "/missing/x.csv: cannot create ", 0),
      0u)
      << refusal(dir + "/missing/x.csv");
  EXPECT_EQ(refusal(""), "--out: an empty path");
}

// What run_tool wrote on stderr and returned for a body that throws `thrown`.
template <typename Thrown>
std::pair<int, std::string> run_throwing(const cli::Tool& tool, const Thrown& thrown) {
  testing::internal::CaptureStderr();
  const int status = cli::run_tool(tool, [&]() -> int { throw thrown; });
  return {status, testing::internal::GetCapturedStderr()};
}

TEST(RunTool, MapsEachFailureToItsExitCodeAndOneLine) {
  const cli::Tool tool{"emotest"};
  EXPECT_EQ(
      run_throwing(tool, po::error("--jobs must be at least 1")),
      std::make_pair(cli::ExitUsage,
                     std::string("emotest: --jobs must be at least 1 (--help for the options)\n")));
  EXPECT_EQ(run_throwing(tool, workload::TraceError("a.bin", "cycle 0", "truncated")),
            std::make_pair(cli::ExitUsage, std::string("emotest: a.bin: cycle 0: truncated\n")));
  EXPECT_EQ(run_throwing(tool, std::invalid_argument("unknown scenario 'x'")),
            std::make_pair(cli::ExitUsage, std::string("emotest: unknown scenario 'x'\n")));
  EXPECT_EQ(run_throwing(tool, std::runtime_error("cannot write out.csv")),
            std::make_pair(cli::ExitFail, std::string("emotest: cannot write out.csv\n")));
  EXPECT_EQ(run_throwing(cli::Tool{"emotest", "emotest --help"}, po::error("bad")).second,
            "emotest: bad (emotest --help)\n");
  EXPECT_EQ(run_throwing(cli::Tool{"emotest go", ""}, po::error("bad")).second,
            "emotest go: bad\n");
  EXPECT_EQ(cli::run_tool(tool, [] { return cli::ExitFail; }), cli::ExitFail);
  EXPECT_EQ(cli::run_tool(tool, [] { return cli::ExitOk; }), cli::ExitOk);
}

TEST(Parse, HelpPrintsTheOptionsAndTellsTheCallerToStop) {
  int n = 0;
  po::options_description first("caption");
  cli::add_help(first);
  first.add_options()("n", po::value(&n)->required(), "a number");
  testing::internal::CaptureStdout();
  EXPECT_FALSE(cli::parse(first, {"--help"}, {"head\n", "foot\n"}));
  const std::string help_first = testing::internal::GetCapturedStdout();
  EXPECT_EQ(help_first.rfind("head\ncaption:\n  -h [ --help ]", 0), 0u) << help_first;
  EXPECT_LT(help_first.find("--help"), help_first.find("--n"));
  EXPECT_EQ(help_first.substr(help_first.size() - 5), "foot\n");

  po::options_description last("options");
  last.add_options()("n", po::value(&n)->required(), "a number");
  testing::internal::CaptureStdout();
  EXPECT_FALSE(cli::parse(last, {"-h"}, cli::subcommand_help("emotest go", "goes")));
  const std::string help_last = testing::internal::GetCapturedStdout();
  EXPECT_EQ(help_last.rfind("emotest go: goes\n\noptions:\n", 0), 0u) << help_last;
  EXPECT_GT(help_last.find("--help"), help_last.find("--n"));
}

TEST(Parse, StoresAndNotifies) {
  int n = 0;
  po::options_description options("options");
  options.add_options()("n", po::value(&n)->required(), "a number");
  EXPECT_TRUE(cli::parse(options, {"--n", "7"}));
  EXPECT_EQ(n, 7);
  po::options_description again("options");
  again.add_options()("n", po::value(&n)->required(), "a number");
  EXPECT_THROW(cli::parse(again, std::vector<std::string>{}), po::required_option);
  char name[] = "tool", flag[] = "--n", value[] = "9";
  char* argv[] = {name, flag, value};
  po::options_description from_main("options");
  from_main.add_options()("n", po::value(&n)->required(), "a number");
  EXPECT_TRUE(cli::parse(from_main, 3, argv));
  EXPECT_EQ(n, 9);
}

}  // namespace
}  // namespace emo
