// SPDX-License-Identifier: Apache-2.0
// workload/traces/handmade_edge_cases.results.csv, the committed results of the hand-made edge
// cases, is what `emotrace golden --trace workload/traces/handmade_edge_cases.csv --results FILE`
// writes: recomputed here through the golden model and through emotrace, it must come out byte for
// byte, and every value must lie within its rounding-error bound of eqs. 2-4 in double precision
// (tests/emotion_formula.hpp), so the file is held to the mathematics and not only to the model
// that wrote it. (test_cosim holds `emocosim run --results` on the same trace to the same file.)
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"
#include "tests/emotion_formula.hpp"
#include "tests/hex_text.hpp"
#include "workload/trace/csv_trace.hpp"

namespace emo {
namespace {

const std::string Traces = std::string(EMOCOSIM_SOURCE_DIR) + "/workload/traces/";
const std::string Trace = Traces + "handmade_edge_cases.csv";
const std::string Committed = Traces + "handmade_edge_cases.results.csv";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "committed_results_" + std::to_string(::getpid()) + "_" + name;
}

// The first line where two texts differ, for a failure message that shows it.
std::string first_difference(const std::string& got, const std::string& want) {
  std::istringstream g(got), w(want);
  std::string gl, wl;
  for (int line = 1;; ++line) {
    const bool more_g = static_cast<bool>(std::getline(g, gl));
    const bool more_w = static_cast<bool>(std::getline(w, wl));
    if (!more_g && !more_w) return "(same lines; line ends differ)";
    if (gl != wl || more_g != more_w)
      return "line " + std::to_string(line) + ": got '" + (more_g ? gl : "(end)") +
             "', committed '" + (more_w ? wl : "(end)") + "'";
  }
}

TEST(CommittedResults, TheGoldenModelRecomputesTheHandmadeResultsBitForBit) {
  const AttentionCycle cycle = workload::read_csv_trace(Trace);
  const std::vector<std::uint32_t> results = golden::golden_results(cycle);
  const std::vector<workload::EmotionResult> committed = workload::read_results_csv(Committed);
  ASSERT_EQ(committed.size(), cycle.emotion_count());
  for (std::size_t e = 0; e < committed.size(); ++e) {
    EXPECT_EQ(committed[e].emotion, cycle.emotion_id(e)) << "row " << e + 2;
    EXPECT_EQ(test::hex(committed[e].es), test::hex(results[e]))
        << "emotion " << cycle.emotion_id(e);
  }
  // Written the way emotrace writes it: the same bytes, so the committed file is that writer's.
  const std::string path = scratch("golden.csv");
  workload::write_results_csv(path, cycle.emotion_ids(), results);
  const std::string written = read_bytes(path), want = read_bytes(Committed);
  EXPECT_EQ(written.size(), want.size());
  EXPECT_TRUE(written == want) << first_difference(written, want);
  std::remove(path.c_str());
}

TEST(CommittedResults, EmotraceGoldenWritesTheCommittedFileByteForByte) {
  const std::string path = scratch("emotrace.csv");
  const std::string command = std::string(EMOTRACE_PATH) + " golden --trace " + Trace +
                              " --results " + path + " > /dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  const std::string written = read_bytes(path), want = read_bytes(Committed);
  EXPECT_GT(want.size(), 100u);
  EXPECT_TRUE(written == want) << first_difference(written, want);
  std::remove(path.c_str());
}

// The edge cases (dx = 0 and 1e30, a subnormal appraisal, -0 weight, a difference that overflows,
// saturation both ways, six contributions) against the mathematics, each within its bound. A
// difference a - x0 that overflows binary32 makes the bound infinite: that case is held to the
// exact value instead, since both the clamp and tanh give exactly 1 there.
TEST(CommittedResults, TheHandmadeResultsAgreeWithTheFormula) {
  const AttentionCycle cycle = workload::read_csv_trace(Trace);
  const std::vector<workload::EmotionResult> committed = workload::read_results_csv(Committed);
  ASSERT_EQ(committed.size(), cycle.emotion_count());
  std::size_t bounded = 0;
  for (std::size_t e = 0; e < committed.size(); ++e) {
    const Contribution* cs = cycle.contributions_of(e);
    const std::size_t n = cycle.contribution_count(e);
    const double exact = test::emotion_formula(cs, n);
    const double bound = test::emotion_bound(cs, n);
    const double es = static_cast<double>(golden::float_of(committed[e].es));
    if (std::isinf(bound)) {
      EXPECT_EQ(es, exact) << "emotion " << committed[e].emotion;
      continue;
    }
    ++bounded;
    EXPECT_LE(std::fabs(es - exact), bound + test::ReferenceSlack)
        << "emotion " << committed[e].emotion << ": " << test::hex(committed[e].es) << " = " << es
        << ", exact " << exact;
  }
  EXPECT_GE(bounded, committed.size() - 1);
}

}  // namespace
}  // namespace emo
