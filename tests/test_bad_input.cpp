// SPDX-License-Identifier: Apache-2.0
// The tools on bad input and on failed runs, run as a user runs them: one line on stderr naming the
// file, record or option, exit status 2 for bad input and 1 for a run that failed, never a crash, a
// hang or a file left behind that a later step would take for a real output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "workload/trace/binary_trace.hpp"

#include "tests/report_json.hpp"
#include "tests/shell_command.hpp"

namespace emo {
namespace {

namespace fs = std::filesystem;

const std::string Traces = EMO_SOURCE_DIR "/workload/traces/";
const std::string SmallTrace =
    Traces + "agent_simple_stressed_0.1.bin";  // 3 cycles of ~1500 contributions

struct Outcome {
  int status = -1;  // the exit status; -1 when killed by a signal (an abort, a crash)
  std::string out, err;
};

// `text` as one word for sh, whatever it holds.
std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs `binary args` (args already quoted for sh), its stdout and stderr apart.
Outcome run(const std::string& binary, const std::string& args) {
  const std::string out_path = ::testing::TempDir() + "bad_input_stdout.txt";
  const std::string cmd = binary + " " + args + " 2>&1 >" + quoted(out_path);
  Outcome o;
  const test::ShellResult r = test::run_shell(cmd);
  o.err = r.output;
  o.status = r.status;
  o.out = read_file(out_path);
  return o;
}

Outcome emocosim(const std::string& args) {
  return run(EMOCOSIM_BINARY, "run --no-progress " + args);
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

void expect_refused(const Outcome& o, int status, const std::vector<std::string>& must_say,
                    const std::string& what) {
  EXPECT_EQ(o.status, status) << what << ": " << o.err;
  EXPECT_EQ(lines(o.err), 1u) << what << ": " << o.err;
  for (const std::string& s : must_say)
    EXPECT_NE(o.err.find(s), std::string::npos) << what << ": " << o.err;
}

// A fresh, empty folder of the test's own.
std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "bad_input_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(BadInput, ATraceWithNothingToRunIsRefusedNamingTheFileAndRecord) {
  const std::string dir = fresh_dir("empty_traces");
  const std::string header_only = dir + "/header_only.csv";
  std::ofstream(header_only) << "emotion,a,x0,dx,y0,dy,w\n";
  expect_refused(emocosim("--trace " + header_only), 2, {"header_only.csv: line 2: no emotions"},
                 "header-only CSV");

  const workload::TraceHeader header = workload::BinaryTraceReader(SmallTrace).header();
  const std::string no_cycles = dir + "/no_cycles.bin";
  workload::write_binary_trace(no_cycles, header, {});
  expect_refused(emocosim("--trace " + no_cycles), 2,
                 {"no_cycles.bin: header: no attention cycles"}, "0 cycles");

  const std::string empty_second = dir + "/empty_second.bin";
  workload::write_binary_trace(empty_second, header,
                               {workload::read_binary_trace(SmallTrace).at(0), AttentionCycle()});
  expect_refused(emocosim("--trace " + empty_second), 2, {"empty_second.bin: cycle 1: no emotions"},
                 "an empty second cycle");
}

TEST(BadInput, InjectFaultTakesOnlyAWholeNumberThatFits) {
  for (const std::string fault :
       {"keep:abc", "keep:99999999999999999999999", "keep:18446744073709551616", "keep:-1",
        "keep:5x", "keep:", "flip: 3", "keep", "nios-hang:3", "bogus"}) {
    expect_refused(
        emocosim("--trace " + SmallTrace + " --replicas 1 --inject-fault " + quoted(fault)), 2,
        {"--inject-fault '" + fault + "'"}, fault);
  }
}

TEST(BadInput, WaveBoundsBeyondTheRepresentableRangeAreRefused) {
  const std::string wave = ::testing::TempDir() + "bad_input_bounds.fst";
  for (const std::string bound : {"--wave-from 1e30", "--wave-from 18446744073709551616",
                                  "--wave-to 1e300s", "--wave-to 1e8s", "--wave-from 2e19ps"}) {
    expect_refused(emocosim("--trace " + SmallTrace + " --replicas 1 --wave " + wave + " " + bound),
                   2,
                   {bound.substr(0, bound.find(' ')) + " '" + bound.substr(bound.find(' ') + 1) +
                    "' is beyond"},
                   bound);
  }
  EXPECT_FALSE(fs::exists(wave));
}

TEST(BadInput, AWavePathThatNeedsQuotingIsConvertedToVcd) {
  const std::string dir = fresh_dir("wave_quoting");
  const std::string vcd = dir + "/it's $HOME and \"q\".vcd";
  const Outcome o =
      emocosim("--trace " + SmallTrace + " --replicas 1 --wave " + quoted(vcd) + " --wave-to 300");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_NE(read_file(vcd).find("$enddefinitions"), std::string::npos) << vcd;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{fs::path(vcd).filename().string()})
      << "nothing but the VCD";
}

TEST(BadInput, ReplicaListsAreCheckedBeforeTheyAreExpanded) {
  expect_refused(
      run(EMOSCHED_BINARY, "utilization --trace " + SmallTrace + " --replicas 1..2147483647"), 2,
      {"--replicas '1..2147483647': 2147483647 is not in 1..16"}, "emosched");
  for (const std::string text : {"abc", "1..2147483647", "4,,8", "0"}) {
    expect_refused(run(EMOSWEEP_BINARY, "--plan-only --replicas " + quoted(text)), 2,
                   {"emosweep: --replicas '" + text + "'"}, "emosweep " + text);
  }
}

// emosweep --reuse meeting a point's report that is not what emocosim writes: one line naming
// the file and what is wrong with it, and no point run (the first point's log would be there).
TEST(BadInput, AMalformedReusedReportIsOneLineNamingIt) {
  struct Case {
    std::string what, text, says;
  };
  const std::vector<Case> cases = {
      {"cut short", "{\"device\": \"stratix3\", \"link\": ", "syntax error"},
      {"a count as text",
       "{\"device\": \"stratix3\", \"link\": \"pcie-paper\", \"replicas\": \"1\"}",
       "\"replicas\" is \"1\", not a whole number"},
      {"no cycle's figures",
       "{\"device\": \"stratix3\", \"link\": \"pcie-paper\", \"replicas\": 1, \"seed\": 1, "
       "\"fmax_mhz\": 240.5, \"fmax_extrapolated\": false, \"link_ceiling_mops\": 208.3, "
       "\"ok\": true, \"cycles\": [{\"emotions\": 10}]}",
       "no \"cycles[0].contributions\""}};
  for (const Case& c : cases) {
    const std::string dir = fresh_dir("reuse");
    fs::create_directories(dir + "/points");
    const std::string point = dir + "/points/stratix3_pcie-paper_r1_n20000.json";
    std::ofstream(point) << c.text;
    const Outcome o = run(EMOSWEEP_BINARY,
                          "--quick --replicas 1 --contributions 20000 --seed 1 "
                          "--reuse --out " +
                              dir + " --emocosim " + EMOCOSIM_BINARY);
    expect_refused(o, 1, {"emosweep: " + point + ": not an emocosim JSON report: ", c.says},
                   c.what);
    EXPECT_FALSE(fs::exists(dir + "/points/stratix3_pcie-paper_r1_n20000.log")) << c.what;
  }
}

TEST(BadInput, ConvertMeetingABadCycleLeavesNothingBehind) {
  const std::string dir = fresh_dir("convert");
  std::string bytes = read_file(SmallTrace);
  bytes[bytes.size() - 10] =
      static_cast<char>(bytes[bytes.size() - 10] ^ 0x10);  // in the last cycle's chunk
  const std::string in = ::testing::TempDir() + "bad_input_bad_last_cycle.bin";
  std::ofstream(in, std::ios::binary) << bytes;
  // Cycle 0 is good and is the one asked for; the bad cycle 2 comes after it.
  for (const std::string out : {"/out.csv", "/out.bin"}) {
    expect_refused(
        run(EMOTRACE_BINARY, "convert --in " + in + " --out " + dir + out + " --cycle 0"), 2,
        {"bad_input_bad_last_cycle.bin: cycle 2, chunk 0: checksum mismatch"}, out);
    EXPECT_EQ(files_in(dir), std::vector<std::string>{}) << out;
  }
}

TEST(BadInput, UnwritableOutputsAreRefusedBeforeTheRun) {
  const std::string dir = fresh_dir("outputs");
  const std::string missing = dir + "/no/such/folder/";
  for (const std::string option : {"--results", "--json", "--wave"}) {
    const std::string file = missing + (option == "--wave" ? "w.fst" : "out");
    const Outcome o = emocosim("--trace " + SmallTrace + " --replicas 1 " + option + " " + file);
    expect_refused(o, 2, {option + " " + file + ":"}, option);
    EXPECT_EQ(o.out, "") << option << ": refused after the run, not before it";
    const Outcome folder =
        emocosim("--trace " + SmallTrace + " --replicas 1 " + option + " " + dir);
    expect_refused(folder, 2, {option + " " + dir + ": is a folder"}, option + " a folder");
    EXPECT_EQ(folder.out, "") << option;
  }
  EXPECT_EQ(files_in(dir), std::vector<std::string>{});
}

TEST(BadInput, ResultsOfAFailedRunAreNotWrittenWithGaps) {
  const std::string dir = fresh_dir("results");
  const std::string results = dir + "/results.csv", json = dir + "/report.json";
  // The link loses the stream after 20 000 bytes: cycle 0 times out with results missing.
  const Outcome o =
      emocosim("--trace " + SmallTrace + " --replicas 1 --inject-fault keep:20000 --results " +
               results + " --json " + json);
  expect_refused(o, 1, {"--results " + results + " not written: cycle 0 is missing"}, "keep:20000");
  EXPECT_NE(o.out.find("verdict   FAIL"), std::string::npos) << o.out;
  EXPECT_FALSE(fs::exists(results));
  // The report is written all the same.
  EXPECT_FALSE(test::read_json_report(json).at("ok").get<bool>());
}

TEST(BadInput, SystemcReportsAreCountedAndAnErrorFailsTheRun) {
  const std::string run_small = "--trace " + SmallTrace + " --replicas 1 ";
  const Outcome clean = emocosim(run_small);
  ASSERT_EQ(clean.status, 0) << clean.err;
  EXPECT_EQ(clean.err, "") << "SystemC's info messages only with --verbose";
  EXPECT_EQ(clean.out.find("systemc"), std::string::npos) << clean.out;

  const Outcome verbose = emocosim(run_small + "--verbose");
  EXPECT_EQ(verbose.status, 0) << verbose.err;
  EXPECT_NE(
      verbose.err.find("emocosim: SystemC info (/OSCI/SystemC): Simulation stopped by user.\n"),
      std::string::npos)
      << verbose.err;

  const std::string json = ::testing::TempDir() + "bad_input_systemc.json";
  const Outcome warning = emocosim(run_small + "--inject-fault systemc-warning --json " + json);
  EXPECT_EQ(warning.status, 0) << "a warning does not fail the run: " << warning.err;
  EXPECT_EQ(warning.err,
            "emocosim: SystemC warning (/emocosim/inject-fault): an injected warning\n");
  EXPECT_NE(warning.out.find("systemc   1 warning, 0 errors reported"), std::string::npos)
      << warning.out;
  const nlohmann::json report = test::read_json_report(json);
  EXPECT_EQ(report.at("systemc_warnings").get<int>(), 1);
  EXPECT_EQ(report.at("systemc_errors").get<int>(), 0);

  for (const std::string kind : {"error", "fatal"}) {
    const Outcome failed = emocosim(run_small + "--inject-fault systemc-" + kind);
    const std::string severity = kind == "fatal" ? "fatal error" : "error";
    expect_refused(failed, 1,
                   {"emocosim: SystemC " + severity + " (/emocosim/inject-fault): an injected"},
                   kind);
    EXPECT_NE(failed.out.find("systemc   0 warnings, 1 error reported"), std::string::npos)
        << failed.out;
    EXPECT_NE(failed.out.find("verdict   FAIL"), std::string::npos) << failed.out;
  }

  const Outcome info = emocosim(run_small + "--inject-fault systemc-info");
  EXPECT_EQ(info.status, 0);
  EXPECT_EQ(info.err, "");
  const Outcome info_verbose = emocosim(run_small + "--inject-fault systemc-info --verbose");
  EXPECT_NE(info_verbose.err.find(
                "emocosim: SystemC info (/emocosim/inject-fault): an injected info report\n"),
            std::string::npos)
      << info_verbose.err;
}

// emocosim replay (docs/design.md §6, "When a result is wrong") on input it cannot use: an emotion
// the trace does not have, a results file that is another trace's, a lane that does not exist;
// and --wave-on-mismatch on a run where nothing mismatched writes nothing and says so.
TEST(BadInput, AReplayOfWhatIsNotThereIsOneLineNamingIt) {
  const auto replay = [](const std::string& args) {
    return run(EMOCOSIM_BINARY, "replay --trace " + quoted(SmallTrace) + " " + args);
  };
  expect_refused(
      replay("--emotion 99999999"), 2,
      {"--emotion 99999999: no such emotion in cycle 0", "agent_simple_stressed_0.1.bin"},
      "an emotion not in the trace");
  expect_refused(replay("--emotion 1 --cycle 7"), 2, {"--cycle 7", "3 cycle(s)"},
                 "a cycle not in the trace");
  expect_refused(replay("--emotion 1 --lane 14"), 2, {"--lane must be 0 to 13"}, "lane 14");
  expect_refused(replay(""), 2, {"--emotion"}, "no emotion");

  // The results of another trace, and of this trace with a row missing.
  const std::string dir = fresh_dir("replay_results");
  const std::string other = Traces + "handmade_edge_cases.results.csv";
  expect_refused(replay("--emotion 1 --results " + quoted(other)), 2,
                 {"handmade_edge_cases.results.csv: record ", "not this trace's results"},
                 "another trace's results");
  const std::string own = dir + "/own.csv";
  ASSERT_EQ(emocosim("--trace " + quoted(SmallTrace) + " --results " + quoted(own)).status, 0);
  std::string text = read_file(own);
  text.erase(text.rfind('\n', text.size() - 2) + 1);  // the last row
  const std::string short_file = dir + "/short.csv";
  std::ofstream(short_file) << text;
  expect_refused(replay("--emotion 1 --results " + quoted(short_file)), 2,
                 {"short.csv: record ", "missing"}, "a results file a row short");
  // The trace's own results: the replay runs and agrees.
  const Outcome agreed = replay("--emotion 1 --lane 3 --results " + quoted(own));
  EXPECT_EQ(agreed.status, 0) << agreed.err;
  EXPECT_NE(agreed.out.find("emotion 1 (cycle 0, lane 3): alone it gives"), std::string::npos)
      << agreed.out;
}

TEST(BadInput, WaveOnMismatchWritesNothingWhenNothingMismatches) {
  const std::string dir = fresh_dir("wave_on_mismatch");
  const Outcome o =
      emocosim("--trace " + quoted(SmallTrace) + " --wave-on-mismatch " + quoted(dir + "/w.fst"));
  EXPECT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(lines(o.err), 1u) << o.err;
  EXPECT_NE(o.err.find("w.fst not written: no result mismatched"), std::string::npos) << o.err;
  EXPECT_TRUE(files_in(dir).empty());
  expect_refused(emocosim("--trace " + quoted(SmallTrace) + " --wave-on-mismatch " +
                          quoted(dir + "/w.fst") + " --wave " + quoted(dir + "/v.fst")),
                 2, {"--wave-on-mismatch and --wave"}, "both dumps");
  expect_refused(emocosim("--trace " + quoted(SmallTrace) + " --diagnose 11"), 2,
                 {"--diagnose must be 0 to 10"}, "--diagnose 11");
  EXPECT_TRUE(files_in(dir).empty());
}

}  // namespace
}  // namespace emo
