// SPDX-License-Identifier: Apache-2.0
// A wrong result through the whole platform (docs/design.md §6, "When a result is wrong"), made by
// the result engine flipping a bit of one result (--inject-fault result-flip:N) while the RTL is
// right: emocosim counts it, diagnoses it in the report and the JSON (with its lane, clock cycle
// and time), says that alone the emotion is right, dumps its window for the views, and prints a
// replay command that runs and agrees. (Real RTL bugs: tests/rtl_diagnosis_mutation.sh.)
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tb/vcd_reader.hpp"
#include "tests/report_json.hpp"
#include "tests/shell_command.hpp"
#include "verilated/processor_driver.hpp"

namespace emo {
namespace {

const std::string Source = EMO_SOURCE_DIR;
const std::string Trace = Source + "/workload/traces/agent_simple_stressed_0.1.bin";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string line_starting(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find(prefix);
  if (at == std::string::npos) return "";
  const std::size_t end = text.find('\n', at);
  return text.substr(at + prefix.size(), end - at - prefix.size());
}

TEST(Triage, AWrongResultIsDiagnosedDumpedAndReplayed) {
  const std::string dir =
      ::testing::TempDir() + "emocosim_triage." + std::to_string(getpid()) + "/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string results = dir + "r.csv", json = dir + "r.json", wave = dir + "w.fst";
  const test::ShellResult run = test::run_shell(
      std::string(EMOCOSIM_BINARY) + " run --no-progress --trace " + Trace +
      " --platform stratix4-pcie --replicas 2 --inject-fault result-flip:100 --results " + results +
      " --json " + json + " --wave-on-mismatch " + wave + " 2>" + dir + "err.txt");
  ASSERT_EQ(run.status, 1) << run.output;

  // The report: the mismatch counted, and its diagnosis below it.
  EXPECT_NE(run.output.find("0 missing"), std::string::npos);
  EXPECT_NE(run.output.find(" 1 mismatch,"), std::string::npos) << run.output;
  const std::string first = line_starting(run.output, "    diagnosis 1: ");
  EXPECT_NE(first.find(", 1 ulp apart; alone (lane "), std::string::npos) << run.output;
  EXPECT_NE(first.find("it gives the golden result"), std::string::npos) << first;
  EXPECT_NE(run.output.find("its result left the processor at clock cycle "), std::string::npos);
  EXPECT_NE(run.output.find("      contribution 1: a 0x"), std::string::npos);

  // The JSON: the diagnosis in the cycle that has it, and no key in the others.
  const nlohmann::json cycles = test::report_cycles(test::read_json_report(json));
  ASSERT_GE(cycles.size(), 2u);
  const nlohmann::json& d = cycles.at(0).at("diagnoses").at(0);
  const int replica = d.at("replica").get<int>();
  const int tag = d.at("tag").get<int>();
  EXPECT_GE(d.at("lane").get<int>(), 0);
  EXPECT_LT(d.at("lane").get<int>(), 14);
  EXPECT_GT(d.at("result_cycle").get<std::uint64_t>(), 133u);
  EXPECT_GT(d.at("result_time_s").get<double>(), 0.0);
  EXPECT_EQ(d.at("ulps").get<int>(), 1);
  EXPECT_TRUE(d.at("replayed").get<bool>());
  EXPECT_TRUE(d.at("first_difference").is_null());
  EXPECT_EQ(d.at("replay_es").get<std::string>(), d.at("golden").get<std::string>());
  for (std::size_t k = 1; k < cycles.size(); ++k) EXPECT_FALSE(cycles.at(k).contains("diagnoses"));

  // The dump: every signal the views name, and the emotion's (right) result leaving its replica.
  const std::string err = read_file(dir + "err.txt");
  EXPECT_EQ(err.rfind("emocosim: waves of the first wrong emotion", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;  // the rerun's own lines: none
  ASSERT_TRUE(std::filesystem::exists(wave)) << err;
  ASSERT_EQ(test::run_shell("fst2vcd -f " + wave + " -o " + dir + "w.vcd >/dev/null 2>&1").status,
            0);
  const tb::VcdDump dump = tb::VcdDump::read(dir + "w.vcd");
  for (const char* view : {"processor.gtkw", "platform.gtkw"}) {
    for (const std::string& s : tb::gtkw_signals(Source + "/waves/" + view))
      EXPECT_TRUE(dump.has(s)) << view << " names " << s << ", which the dump lacks";
  }
  const std::string op = verilated::operator_ports_scope(replica) + ".";
  bool shown = false;
  for (const tb::VcdChange& c : dump.changes(op + "valid_o")) {
    shown = shown ||
            (c.value == "1" &&
             dump.value_at(op + "tag_o", c.time) == static_cast<std::uint64_t>(tag) && "0x" + [&] {
               char hex[16];
               std::snprintf(hex, sizeof hex, "%08X",
                             static_cast<unsigned>(dump.value_at(op + "es_o", c.time)));
               return std::string(hex);
             }() == d.at("golden").get<std::string>());
  }
  EXPECT_TRUE(shown) << "replica " << replica << " tag " << tag << " not seen leaving in the dump";

  // The replay command: it runs, finds the emotion right alone and the run's result wrong.
  const std::string command = d.at("replay_command").get<std::string>();
  EXPECT_NE(command.find(" replay --trace "), std::string::npos) << command;
  EXPECT_NE(command.find(" --results "), std::string::npos) << command;
  const test::ShellResult replay = test::run_shell(command + " 2>&1");
  EXPECT_EQ(replay.status, 1) << replay.output;
  EXPECT_NE(replay.output.find("the failure needs what ran beside it"), std::string::npos)
      << replay.output;
  std::filesystem::remove_all(dir);
}

// --diagnose 0 replays nothing, but --wave-on-mismatch still finds the first wrong result's window.
TEST(Triage, NoDiagnosisStillDumpsTheFirstWrongResult) {
  const std::string dir =
      ::testing::TempDir() + "emocosim_triage_quiet." + std::to_string(getpid()) + "/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const test::ShellResult run = test::run_shell(
      std::string(EMOCOSIM_BINARY) + " run --no-progress --trace " + Trace +
      " --replicas 2 --inject-fault result-flip:7 --diagnose 0 --wave-on-mismatch " + dir +
      "w.fst 2>/dev/null");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(" 1 mismatch,"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("diagnosis"), std::string::npos) << run.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "w.fst"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace emo
