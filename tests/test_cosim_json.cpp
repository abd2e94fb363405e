// SPDX-License-Identifier: Apache-2.0
// emo_comparison's reader of emocosim's JSON report (evaluation/cosim_json): a report as emocosim
// wrote it before it used nlohmann/json (every figure printed with %.9g, so a zero or whole double
// reads as an integer) gives the same figures, which --reuse depends on; keys added later have
// their defaults; and a report that is not what emocosim writes is refused in one line naming the
// file, a value of the wrong type included (Boost.PropertyTree took "8" for 8).
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "evaluation/cosim_json.hpp"

namespace emo::evaluation {
namespace {

// `emocosim run --scenario simple/normal/1.0 --replicas 8 --json` as the string-stream writer made
// it (its latencies cut to one).
const std::string StreamWritten =
    R"({"source": "scenario simple/normal/1.0", "scenario": "simple/normal/1.0", "platform": )"
    R"("stratix4-pcie", "device": "stratix4", "link": "pcie-paper", "replicas": 8, "seed": 1, )"
    R"("fmax_mhz": 230.47, "fmax_extrapolated": false, "link_ceiling_mops": 208.333333, )"
    R"("stream": "paper", "compact_link_ceiling_mops": 975.609756, "compute_ceiling_mops": )"
    R"(1843.76, "latencies": [{"module": "emo_tanh", "expected": 56, "measured": 56}], )"
    R"("cycles": [{"index": 0, "emotions": 125483, "contributions": 500000, "beats": 62538, )"
    R"("stream_bytes": 12063450, "form": "paper", "fallback": "", "table_entries": 0, )"
    R"("table_load_bytes": 0, "table_load_s": 0, "t_e_s": 0.00241537526, "budget_s": 0.0625, )"
    R"("budget_met": true, "required_mops": 0, "host_prep_wall_s": 0.059681873, )"
    R"("host_prep_counted_s": 0, "mops": 207.007171, "processor_cycles": 556230, )"
    R"("evaluated_cycles": 556230, "stall_cycles": 0, "slot_utilization": 1, )"
    R"("scheduler_utilization": 0.999392369, "link_utilization": 0.998891906, "matched": )"
    R"(125483, "mismatched": 0, "missing": 0, "unexpected": 0, "error": ""}], "error": "", )"
    R"("systemc_warnings": 0, "systemc_errors": 0, "ok": true, "wall_s": 3.2724029})";

std::string written(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "cosim_json_" + name + ".json";
  std::ofstream(path) << text;
  return path;
}

// `text` with the first `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(CosimJson, AReportOfTheStringStreamWriterReadsBackExactly) {
  const CosimPoint p = read_cosim_json(written("stream_written", StreamWritten));
  EXPECT_EQ(p.scenario, "simple/normal/1.0");
  EXPECT_EQ(p.device, "stratix4");
  EXPECT_EQ(p.link, "pcie-paper");
  EXPECT_EQ(p.replicas, 8);
  EXPECT_EQ(p.stream, "paper");
  EXPECT_EQ(p.form, "paper");
  EXPECT_TRUE(p.seeded);
  EXPECT_EQ(p.seed, 1u);
  EXPECT_EQ(p.fmax_mhz, 230.47);
  EXPECT_FALSE(p.fmax_extrapolated);
  EXPECT_EQ(p.link_ceiling_mops, 208.333333);
  EXPECT_EQ(p.compact_link_ceiling_mops, 975.609756);
  EXPECT_TRUE(p.ok);
  EXPECT_EQ(p.error, "");
  EXPECT_EQ(p.emotions, 125483u);
  EXPECT_EQ(p.contributions, 500000u);
  EXPECT_EQ(p.beats, 62538u);
  EXPECT_EQ(p.stream_bytes, 12063450u);
  EXPECT_EQ(p.processor_cycles, 556230u);
  EXPECT_EQ(p.mismatched, 0u);
  EXPECT_EQ(p.t_e_s, 0.00241537526);
  EXPECT_EQ(p.budget_s, 0.0625);
  EXPECT_EQ(p.mops, 207.007171);
  EXPECT_TRUE(p.budget_met);
  EXPECT_EQ(p.slot_utilization, 1.0);  // written as the integer 1
  EXPECT_EQ(p.scheduler_utilization, 0.999392369);
  EXPECT_EQ(p.link_utilization, 0.998891906);
  EXPECT_EQ(p.wall_s, 3.2724029);
}

TEST(CosimJson, ATraceFilesRunHasNoSeedAndOlderReportsTheirDefaults) {
  const CosimPoint trace =
      read_cosim_json(written("trace", with(StreamWritten, R"("seed": 1)", R"("seed": null)")));
  EXPECT_FALSE(trace.seeded);
  EXPECT_EQ(trace.seed, 0u);
  // Made before the compact form and the cycle's own error: the paper's form, no compact ceiling.
  std::string older = with(StreamWritten, R"("stream": "paper", )", "");
  older = with(older, R"("compact_link_ceiling_mops": 975.609756, )", "");
  older = with(older, R"("form": "paper", )", "");
  const CosimPoint p = read_cosim_json(written("older", older));
  EXPECT_EQ(p.stream, "paper");
  EXPECT_EQ(p.form, "paper");
  EXPECT_EQ(p.compact_link_ceiling_mops, 0.0);
  // A cycle's error stands for the run's when the run has none of its own.
  const CosimPoint failed = read_cosim_json(
      written("cycle_error",
              with(with(StreamWritten, R"("ok": true)", R"("ok": false)"),
                   R"("unexpected": 0, "error": "")", R"("unexpected": 0, "error": "timed out")")));
  EXPECT_FALSE(failed.ok);
  EXPECT_EQ(failed.error, "timed out");
}

// The message read_cosim_json throws for `text`, which must name the file and be one line.
std::string refusal(const std::string& name, const std::string& text) {
  const std::string path = written(name, text);
  try {
    read_cosim_json(path);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what.substr(path.size() + 2);
  }
  ADD_FAILURE() << name << ": read without complaint";
  return "";
}

TEST(CosimJson, WhatIsNotAnEmocosimReportIsRefusedInOneLineNamingTheFile) {
  EXPECT_EQ(refusal("empty", "").find("not an emocosim JSON report: parse error at line 1"), 0u);
  EXPECT_NE(refusal("cut", StreamWritten.substr(0, 300)).find("syntax error"), std::string::npos);
  EXPECT_NE(refusal("trailing", StreamWritten + "}").find("syntax error"), std::string::npos);
  EXPECT_EQ(refusal("array", "[1, 2]"),
            "not an emocosim JSON report: the document is array, not an object");
  EXPECT_EQ(refusal("no_device", with(StreamWritten, R"("device": "stratix4", )", "")),
            "not an emocosim JSON report: no \"device\"");
  EXPECT_EQ(refusal("replicas_text", with(StreamWritten, R"("replicas": 8)", R"("replicas": "8")")),
            "not an emocosim JSON report: \"replicas\" is \"8\", not a whole number");
  EXPECT_EQ(
      refusal("negative_count", with(StreamWritten, R"("beats": 62538)", R"("beats": -1)")),
      "not an emocosim JSON report: \"cycles[0].beats\" is -1, not a whole number of at least 0");
  EXPECT_EQ(refusal("ok_text", with(StreamWritten, R"("ok": true)", R"("ok": "yes")")),
            "not an emocosim JSON report: \"ok\" is \"yes\", not true or false");
  EXPECT_EQ(
      refusal("t_e_null", with(StreamWritten, R"("t_e_s": 0.00241537526)", R"("t_e_s": null)")),
      "not an emocosim JSON report: \"cycles[0].t_e_s\" is null, not a number");
  EXPECT_EQ(refusal("no_mops", with(StreamWritten, R"("mops": 207.007171, )", "")),
            "not an emocosim JSON report: no \"cycles[0].mops\"");
  const auto cycles = StreamWritten.find("[{\"index\"");
  const auto after = StreamWritten.find("}], \"error\"") + 2;
  EXPECT_EQ(
      refusal("no_cycle", StreamWritten.substr(0, cycles) + "[]" + StreamWritten.substr(after)),
      "the report has no cycle");
  const std::string missing = ::testing::TempDir() + "cosim_json_no_such_file.json";
  try {
    read_cosim_json(missing);
    ADD_FAILURE() << "a missing file read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot be read: No such file or directory");
  }
}

}  // namespace
}  // namespace emo::evaluation
