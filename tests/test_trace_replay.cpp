// SPDX-License-Identifier: Apache-2.0
// The committed traces (workload/traces/): their golden results match the committed digests, the
// agent regenerates them byte for byte, and the scheduler's stream is right on every cycle for
// every replica count. The fuzz corpus (workload/trace/fuzz/corpus/) replayed through the fuzz
// target and the readers. The emotrace and emosched tools' output, one-line errors and exit status
// (2 for bad input, cli/).
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/digest.hpp"
#include "golden/emotion_model.hpp"
#include "tests/scheduler_checks.hpp"
#include "tests/trace_test_files.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace emo {
namespace {

const std::string Root = EMOCOSIM_SOURCE_DIR;

using test::CommittedTrace;

std::vector<CommittedTrace> committed_traces() {
  return test::committed_traces(Root + "/workload/traces");
}

std::vector<AttentionCycle> load(const std::string& path, workload::TraceHeader* header = nullptr) {
  if (workload::is_csv_path(path)) return {workload::read_csv_trace(path)};
  return workload::read_binary_trace(path, header);
}

std::string hex64(std::uint64_t v) {
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

TEST(TraceReplay, CommittedTracesAreListed) {
  const auto traces = committed_traces();
  EXPECT_GE(traces.size(), 4u);
  std::size_t binary = 0, csv = 0;
  for (const auto& t : traces) (workload::is_csv_path(t.file) ? csv : binary) += 1;
  EXPECT_GE(binary, 3u);
  EXPECT_GE(csv, 1u);
}

TEST(TraceReplay, GoldenResultsMatchTheCommittedDigests) {
  for (const CommittedTrace& t : committed_traces()) {
    const auto cycles = load(Root + "/workload/traces/" + t.file);
    EXPECT_EQ(cycles.size(), t.cycles) << t.file;
    ResultsDigest digest;
    for (const AttentionCycle& c : cycles) digest.add(golden::golden_results(c));
    EXPECT_EQ(hex64(digest.value()), t.digest) << t.file;
  }
}

TEST(TraceReplay, TheAgentRegeneratesEachCommittedTraceByteForByte) {
  for (const CommittedTrace& t : committed_traces()) {
    if (workload::is_csv_path(t.file)) continue;
    const std::string path = Root + "/workload/traces/" + t.file;
    const workload::TraceHeader h = workload::BinaryTraceReader(path).header();
    workload::AgentSimulator agent(paper::parse_scenario(h.scenario),
                                   workload::Character::from_entries(h.character), h.seed,
                                   h.target_contributions);
    const std::string again = test::scratch_path("regenerated.bin");
    workload::BinaryTraceWriter writer(again, agent.trace_header());
    for (std::uint32_t k = 0; k < h.cycle_count; ++k) {
      if (k > 0) agent.advance();
      writer.write_cycle(agent.cycle());
    }
    writer.finish();
    EXPECT_TRUE(test::read_file(again) == test::read_file(path))
        << t.file << " differs from what the agent makes now with its recorded scenario and seed";
    std::remove(again.c_str());
  }
}

TEST(TraceReplay, StreamIsRightOnEveryCommittedCycleForOneToEightReplicas) {
  for (const CommittedTrace& t : committed_traces()) {
    const auto cycles = load(Root + "/workload/traces/" + t.file);
    for (std::size_t k = 0; k < cycles.size(); ++k)
      for (int r = 1; r <= 8; ++r) {
        SCOPED_TRACE(t.file + " cycle " + std::to_string(k) + " R=" + std::to_string(r));
        const host::Schedule schedule = host::make_schedule(cycles[k], r);
        const std::vector<Beat> beats = host::emit_all_beats(cycles[k], schedule);
        const test::StreamCheck check = test::check_stream(cycles[k], beats, r);
        EXPECT_EQ(check.emotions_seen, cycles[k].emotion_count());
        test::check_results_map_back(cycles[k], schedule, beats);
      }
  }
}

std::vector<std::string> corpus_files() {
  std::vector<std::string> files;
  const std::string dir = Root + "/workload/trace/fuzz/corpus";
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* entry = readdir(d))
      if (entry->d_name[0] != '.') files.push_back(entry->d_name);
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The corpus names its verdicts: every good_* file reads to its end with the reader of its
// extension, every bad_* file is refused by it with one TraceError line naming the file; and the
// fuzz target, which runs both readers both ways, lets nothing else escape on any of them.
void read_corpus_file(const std::string& path) {
  const workload::ReadOptions options{false};
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0) {
    workload::CsvTraceReader reader(std::make_unique<std::ifstream>(path, std::ios::binary), path,
                                    options);
    std::uint64_t id;
    std::vector<Contribution> contributions;
    while (reader.next_emotion(id, contributions)) {}
  } else {
    workload::BinaryTraceReader reader(std::make_unique<std::ifstream>(path, std::ios::binary),
                                       path, options);
    AttentionCycle cycle;
    while (reader.read_cycle(cycle)) {}
  }
}

TEST(TraceFuzzCorpus, GoodFilesReadBadFilesAreRefusedInOneLineAndTheFuzzTargetHoldsOnAll) {
  const auto files = corpus_files();
  ASSERT_GE(files.size(), 20u);
  std::size_t good = 0, bad = 0;
  for (const std::string& f : files) {
    const std::string path = Root + "/workload/trace/fuzz/corpus/" + f;
    const bool expect_good = f.rfind("good_", 0) == 0;
    ASSERT_TRUE(expect_good || f.rfind("bad_", 0) == 0) << f << ": named neither good_ nor bad_";
    std::string error;
    try {
      read_corpus_file(path);
    } catch (const workload::TraceError& e) {
      error = e.what();
    }
    if (expect_good) {
      ++good;
      EXPECT_EQ(error, "") << f;
    } else {
      ++bad;
      EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << f << ": " << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << f << ": " << error;
    }
    const std::string bytes = test::read_file(path);
    EXPECT_NO_THROW(
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()))
        << f;
  }
  EXPECT_GE(good, 3u);
  EXPECT_GE(bad, 15u);
}

// The corpus names say what its files are: good_* read, bad_* are refused with a TraceError
// naming the file.
TEST(TraceFuzzCorpus, GoodFilesReadAndBadFilesAreRefused) {
  for (const std::string& f : corpus_files()) {
    const std::string path = Root + "/workload/trace/fuzz/corpus/" + f;
    const bool good = f.rfind("good_", 0) == 0;
    ASSERT_TRUE(good || f.rfind("bad_", 0) == 0) << "corpus file without good_/bad_ prefix: " << f;
    try {
      load(path);
      EXPECT_TRUE(good) << f << " was accepted";
    } catch (const workload::TraceError& e) {
      EXPECT_FALSE(good) << f << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
}

struct RunResult {
  int status;
  std::string out, err;
};

RunResult run_tool(const std::string& binary, const std::string& args) {
  const std::string out = test::scratch_path("cli.out"), err = test::scratch_path("cli.err");
  const std::string command = binary + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  RunResult r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, test::read_file(out), test::read_file(err)};
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

RunResult run_emotrace(const std::string& args) { return run_tool(EMOTRACE_PATH, args); }
RunResult run_emosched(const std::string& args) { return run_tool(EMOSCHED_PATH, args); }

TEST(EmotraceTool, BadTraceGivesOneLineNamingFileAndRecordAndExitTwo) {
  const std::string bad = Root + "/workload/trace/fuzz/corpus/bad_zero_contributions.bin";
  const RunResult r = run_emotrace("golden --trace " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(bad + ": cycle 0, chunk 0, emotion 1 (id 101): 0 contributions"),
            std::string::npos)
      << r.err;
  const std::string bad_csv = Root + "/workload/trace/fuzz/corpus/bad_number.csv";
  const RunResult c = run_emotrace("info --trace " + bad_csv);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find(bad_csv + ": line 2: field dy"), std::string::npos) << c.err;
  EXPECT_EQ(run_emotrace("generate --scenario complex/tense/2.0 --out /dev/null").status, 2);
  EXPECT_EQ(run_emotrace("frobnicate").status, 2);
}

TEST(EmotraceTool, GoldenWritesResultsWhoseDigestIsTheCommittedOne) {
  const std::string results = test::scratch_path("results.csv");
  const RunResult r =
      run_emotrace("golden --trace " + Root +
                   "/workload/traces/agent_normal_normal_1.0.bin --results " + results);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::vector<workload::EmotionResult> rows = workload::read_results_csv(results);
  ResultsDigest digest;
  for (const workload::EmotionResult& row : rows) digest.add(row.es);
  std::string expected;
  for (const CommittedTrace& t : committed_traces())
    if (t.file == "agent_normal_normal_1.0.bin") expected = t.digest;
  EXPECT_EQ(hex64(digest.value()), expected);
  EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
  std::remove(results.c_str());
}

TEST(EmotraceTool, GenerateIsDeterministicAndPrintsItsSeed) {
  const std::string a = test::scratch_path("gen_a.bin"), b = test::scratch_path("gen_b.bin");
  const RunResult ra = run_emotrace(
      "generate --scenario simple/relaxed/1.0 --seed 99 --cycles 2 --contributions 3000 --out " +
      a);
  const RunResult rb = run_emotrace(
      "generate --scenario simple/relaxed/1.0 --seed 99 --cycles 2 --contributions 3000 --out " +
      b);
  EXPECT_EQ(ra.status, 0) << ra.err;
  EXPECT_NE(ra.out.find("seed 99"), std::string::npos) << ra.out;
  EXPECT_TRUE(test::read_file(a) == test::read_file(b));
  const std::string csv = test::scratch_path("gen.csv"), back = test::scratch_path("back.bin");
  EXPECT_EQ(run_emotrace("convert --in " + a + " --out " + csv + " --cycle 1").status, 0);
  EXPECT_EQ(run_emotrace("convert --in " + csv + " --out " + back).status, 0);
  EXPECT_TRUE(workload::read_binary_trace(back).at(0) == workload::read_binary_trace(a).at(1));
  for (const std::string& f : {a, b, csv, back}) std::remove(f.c_str());
  EXPECT_EQ(run_emotrace("--help").status, 0);
}

TEST(EmoschedTool, UtilizationNamesEachReplicaCountAndTheWorst) {
  const std::string trace = Root + "/workload/traces/agent_normal_normal_1.0.bin";
  const RunResult r = run_emosched("utilization --trace " + trace + " --replicas 1,4..5,8");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string header = r.out.substr(0, r.out.find('\n'));
  for (const char* column : {"R=1 ", "R=4 ", "R=5 ", "R=8 "})
    EXPECT_NE(header.find(column), std::string::npos) << header;
  EXPECT_EQ(header.find("R=2 "), std::string::npos) << header;
  const std::vector<AttentionCycle> cycles = workload::read_binary_trace(trace);
  double worst = 1;
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    EXPECT_NE(r.out.find("\nagent_normal_normal_1.0.bin #" + std::to_string(k) + " "),
              std::string::npos)
        << r.out;
    for (int replicas : {1, 4, 5, 8})
      worst = std::min(worst, host::make_schedule(cycles[k], replicas).utilization());
  }
  char worst_line[64];
  std::snprintf(worst_line, sizeof worst_line, "\nworst: %.4f%%\n", 100 * worst);
  const std::string tail = r.out.substr(r.out.rfind('\n', r.out.size() - 2));
  EXPECT_EQ(tail, worst_line) << r.out;
}

TEST(EmoschedTool, BadReplicasGiveOneLineAndExitTwo) {
  const std::string trace = Root + "/workload/traces/agent_normal_normal_1.0.bin";
  const RunResult r = run_emosched("utilization --trace " + trace + " --replicas 0..4");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "emosched utilization: --replicas '0..4': 0 is not in 1..16\n");
  EXPECT_EQ(r.out, "");
  const RunResult bad = run_emosched("utilization --trace " + trace + " --replicas 1-8");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "emosched utilization: --replicas '1-8': expected N, A..B or A,B,C\n");
  EXPECT_EQ(run_emosched("frobnicate").status, 2);
  EXPECT_EQ(run_emotrace("utilization --scenario all").status, 2) << "utilization is emosched's";
}

}  // namespace
}  // namespace emo
