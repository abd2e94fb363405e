// SPDX-License-Identifier: Apache-2.0
#include "cosim/report.hpp"

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "golden/fp_bits.hpp"

namespace emo::cosim {

CycleReport account_cycle(const AttentionCycle& cycle, const CycleRecord& record,
                          const tb::ResultChecker& checker, const ProcessorStats& processor,
                          int replicas, double budget_s, double required_mops) {
  CycleReport rep;
  rep.index = record.index;
  rep.emotions = cycle.emotion_count();
  rep.contributions = cycle.contribution_count();
  rep.budget_s = required_mops > 0 ? 0 : budget_s;
  rep.required_mops = required_mops;
  rep.beats = record.plan.schedule.beat_count();
  rep.scheduler_utilization = record.plan.schedule.utilization();
  rep.stream_bytes = record.plan.stream.size();
  rep.form = record.plan.form;
  rep.fallback = record.plan.fallback;
  rep.table_entries = record.plan.form == StreamForm::Compact ? record.plan.table.size() : 0;
  rep.table_load_bytes = record.table_load_bytes;
  rep.table_load_s = record.table_load_time.to_seconds();
  rep.error = record.error;

  const tb::EmotionScoreboard& board = checker.scoreboard();
  rep.results = checker.results();
  rep.matched = board.matched();
  rep.mismatched = board.mismatched();
  rep.missing = board.missing();
  rep.unexpected = board.unexpected();
  rep.problems = board.problems();

  rep.t_e_s = (record.end - record.start).to_seconds();
  rep.host_prep_wall_s = record.host_prep_wall_s;
  rep.host_prep_counted_s = (record.first_byte - record.start).to_seconds();
  rep.mops = rep.t_e_s > 0 ? static_cast<double>(rep.contributions) / rep.t_e_s / 1e6 : 0;
  // A full cycle is held against its budget; a reduced one against the throughput the budget
  // stands for (Mopc / budget), since its t_e says nothing about the full cycle's.
  rep.budget_met =
      rep.error.empty() && (rep.required_mops > 0 ? rep.mops >= rep.required_mops
                                                  : rep.budget_s > 0 && rep.t_e_s <= rep.budget_s);
  rep.link_utilization = rep.t_e_s > 0 ? record.link_busy.to_seconds() / rep.t_e_s : 0;

  rep.processor_cycles = processor.cycles;
  rep.evaluated_cycles = processor.evaluated_cycles;
  rep.stall_cycles = processor.stall_cycles;
  rep.slot_utilization = processor.beats_taken == 0
                             ? 0.0
                             : static_cast<double>(processor.slots_used) /
                                   (static_cast<double>(processor.beats_taken) * replicas);
  return rep;
}

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// The report's doubles carry 9 significant digits, as the report has always printed them (%.9g),
// so that a figure read back is the same double whichever version wrote it; the JSON library
// then prints the shortest text that reads back as that double.
double report_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return std::strtod(buf, nullptr);
}

// The diagnoses of a cycle's first wrong results (docs/design.md §6, "When a result is wrong");
// nothing for a cycle whose results all match.
void print_diagnoses(std::ostream& out, const CycleReport& c) {
  for (std::size_t i = 0; i < c.diagnoses.size(); ++i) {
    const std::vector<std::string> lines = tb::diagnosis_lines(c.diagnoses[i]);
    out << "    diagnosis " << (i + 1) << ": " << lines.front() << "\n";
    for (std::size_t k = 1; k < lines.size(); ++k) out << "    " << lines[k] << "\n";
  }
  if (!c.diagnoses.empty() && c.mismatched > c.diagnoses.size()) {
    out << "    diagnosed the first " << c.diagnoses.size() << " of " << c.mismatched
        << " wrong results (--diagnose N for more)\n";
  }
}

std::string hex_text(std::uint32_t bits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", bits);
  return text;
}

nlohmann::ordered_json diagnosis_json(const tb::MismatchDiagnosis& d) {
  using Json = nlohmann::ordered_json;
  const tb::EmotionMismatch& m = d.mismatch;
  Json contributions = Json::array();
  for (const Contribution& c : m.contributions) {
    Json one = Json::object();
    const char* names[] = {"a", "x0", "dx", "y0", "dy", "w"};
    for (std::size_t i = 0; i < 6; ++i) {
      const std::uint32_t bits = c.*ContributionWords[i];
      one[names[i]] = {{"bits", hex_text(bits)}, {"value", report_number(golden::float_of(bits))}};
    }
    contributions.push_back(std::move(one));
  }
  const std::optional<std::uint64_t> ulps = tb::ulp_distance(m.received, m.expected);
  Json j = {
      {"emotion_id", m.emotion_id},
      {"emotion_index", m.emotion},
      {"replica", m.replica},
      {"lane", m.lane},
      {"tag", m.tag},
      {"es", hex_text(m.received)},
      {"golden", hex_text(m.expected)},
      {"ulps", ulps ? Json(*ulps) : Json(nullptr)},
      {"result_cycle", m.result_cycle ? Json(*m.result_cycle) : Json(nullptr)},
      {"result_time_s", m.result_time_s ? Json(report_number(*m.result_time_s)) : Json(nullptr)},
      {"contributions", std::move(contributions)},
      {"replayed", d.replayed}};
  if (!d.replayed) j["why_not_replayed"] = d.why_not_replayed;
  if (d.replayed) {
    j["replay_es"] = hex_text(d.replay_es);
    j["replay_lane"] = d.replay_lane;
  }
  if (d.divergence) {
    j["first_difference"] = {{"contribution", d.divergence->contribution + 1},
                             {"tap", tb::stage_tap_name(d.divergence->stage)},
                             {"unit", tb::stage_unit(d.divergence->stage, d.replay_lane)},
                             {"rtl", hex_text(d.divergence->rtl)},
                             {"golden", hex_text(d.divergence->golden)}};
  } else {
    j["first_difference"] = nullptr;
  }
  j["replay_command"] = d.replay_command;
  j["lines"] = tb::diagnosis_lines(d);
  return j;
}

}  // namespace

std::string systemc_report_line(const sc_core::sc_report& report) {
  const sc_core::sc_severity s = report.get_severity();
  const char* severity = s == sc_core::SC_INFO      ? "info"
                         : s == sc_core::SC_WARNING ? "warning"
                         : s == sc_core::SC_ERROR   ? "error"
                                                    : "fatal error";
  std::string line =
      std::string("SystemC ") + severity + " (" + report.get_msg_type() + "): " + report.get_msg();
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return line;
}

void print_report(std::ostream& out, const RunContext& context, const PlatformReport& report) {
  out << "emocosim report\n";
  out << "  input     " << context.source;
  if (context.seeded) out << " (seed " << context.seed << ")";
  out << "\n  platform  " << context.platform << ": " << report.device << " over " << report.link
      << ", " << report.replicas << " replica" << (report.replicas == 1 ? "" : "s") << " at "
      << fixed(report.fmax_mhz, 2) << " MHz"
      << (report.fmax_extrapolated ? " (Fmax extrapolated beyond the paper's measurements)" : "")
      << "\n";
  out << "  ceilings  compute " << fixed(report.replicas * report.fmax_mhz, 1) << " MOPS, link "
      << fixed(report.link_contribution_rate / 1e6, 1) << " MOPS at " << ContributionBytes
      << " B per contribution";
  if (report.stream == StreamForm::Compact) {
    out << ", " << fixed(report.compact_link_contribution_rate / 1e6, 1)
        << " MOPS at the compact form's " << CompactContributionBytes << " B";
  }
  out << "\n  stream    "
      << (report.stream == StreamForm::Compact
              ? "the compact form (appraisal and parameter table index per slot)"
              : "the paper's form (every operand in each slot)")
      << "\n";
  out << "  latencies";
  for (const auto& l : report.latencies) {
    out << " " << l.what << " " << l.measured
        << (l.ok() ? "" : " (EXPECTED " + std::to_string(l.expected) + ")");
    out << (&l == &report.latencies.back() ? "" : ",");
  }
  out << " cycles\n";
  for (const auto& c : report.cycles) {
    out << "  cycle " << c.index << ": " << c.emotions << " emotions, " << c.contributions
        << " contributions, " << c.beats << " beats\n";
    out << "    results   " << c.matched << " match the golden model, " << c.mismatched
        << " mismatch, " << c.missing << " missing, " << c.unexpected << " unexpected\n";
    out << "    t_e       " << fixed(c.t_e_s * 1e3, 3) << " ms";
    if (c.budget_s > 0) {
      out << " against a budget of " << fixed(c.budget_s * 1e3, 3)
          << " ms: " << (c.budget_met ? "met" : "MISSED");
    }
    out << "\n    throughput " << fixed(c.mops, 1) << " MOPS (contributions / t_e)";
    if (c.required_mops > 0) {
      out << " against the scenario's required " << fixed(c.required_mops, 0)
          << " MOPS: " << (c.budget_met ? "met" : "MISSED")
          << " (a reduced cycle: its t_e is not held against the budget)";
    }
    out << "\n    host      preparation (schedule, pack, CRC) "
        << fixed(c.host_prep_wall_s * 1e3, 2) << " ms of this machine's time, ";
    if (c.host_prep_counted_s > 0) {
      out << fixed(c.host_prep_counted_s * 1e3, 3)
          << " ms counted into t_e (from the trace's availability)\n";
    } else {
      out << "not in t_e (t_e runs from the stream's first byte: the host prepares a cycle during "
             "the previous one)\n";
    }
    out << "    processor " << c.processor_cycles << " cycles (" << c.evaluated_cycles
        << " evaluated), " << c.stall_cycles << " stalled, slot utilization "
        << fixed(100 * c.slot_utilization, 2) << " % (schedule "
        << fixed(100 * c.scheduler_utilization, 2) << " %)\n";
    out << "    link      " << fixed(100 * c.link_utilization, 1) << " % busy, " << c.stream_bytes
        << " stream bytes";
    if (c.table_load_bytes > 0) out << " + " << c.table_load_bytes << " of a parameter table load";
    if (c.contributions > 0) {
      out << ", "
          << fixed(static_cast<double>(c.stream_bytes + c.table_load_bytes) /
                       static_cast<double>(c.contributions),
                   3)
          << " B per contribution";
    }
    out << "\n    form      " << stream_form_name(c.form);
    if (c.form == StreamForm::Compact) {
      out << ", parameter table of " << c.table_entries << " entries, ";
      if (c.table_load_bytes > 0) {
        out << "loaded before the run (" << fixed(c.table_load_s * 1e6, 2) << " us of t_e)";
      } else {
        out << "already loaded";
      }
    }
    if (!c.fallback.empty()) out << " (FALLBACK from compact: " << c.fallback << ")";
    out << "\n";
    for (const auto& p : c.problems) out << "    mismatch: " << p << "\n";
    print_diagnoses(out, c);
    if (!c.error.empty()) out << "    ERROR: " << c.error << "\n";
  }
  if (!report.wave_path.empty()) out << "  waves     " << report.wave_path << "\n";
  if (report.systemc_warnings || report.systemc_errors) {
    out << "  systemc   " << report.systemc_warnings << " warning"
        << (report.systemc_warnings == 1 ? "" : "s") << ", " << report.systemc_errors << " error"
        << (report.systemc_errors == 1 ? "" : "s") << " reported\n";
  }
  if (!report.firmware_error.empty()) out << "  ERROR: " << report.firmware_error << "\n";
  out << "  verdict   " << (report.ok() ? "PASS" : "FAIL") << " (wall time "
      << fixed(report.wall_s, 2) << " s)\n";
}

std::string report_json(const RunContext& context, const PlatformReport& report) {
  // ordered_json: the keys in the order written here, which is the order the report has always
  // had (its readers look keys up by name and do not depend on it).
  using Json = nlohmann::ordered_json;
  Json latencies = Json::array();
  for (const auto& l : report.latencies)
    latencies.push_back({{"module", l.what}, {"expected", l.expected}, {"measured", l.measured}});
  Json cycles = Json::array();
  for (const auto& c : report.cycles) {
    cycles.push_back({{"index", c.index},
                      {"emotions", c.emotions},
                      {"contributions", c.contributions},
                      {"beats", c.beats},
                      {"stream_bytes", c.stream_bytes},
                      {"form", stream_form_name(c.form)},
                      {"fallback", c.fallback},
                      {"table_entries", c.table_entries},
                      {"table_load_bytes", c.table_load_bytes},
                      {"table_load_s", report_number(c.table_load_s)},
                      {"t_e_s", report_number(c.t_e_s)},
                      {"budget_s", report_number(c.budget_s)},
                      {"budget_met", c.budget_met},
                      {"required_mops", report_number(c.required_mops)},
                      {"host_prep_wall_s", report_number(c.host_prep_wall_s)},
                      {"host_prep_counted_s", report_number(c.host_prep_counted_s)},
                      {"mops", report_number(c.mops)},
                      {"processor_cycles", c.processor_cycles},
                      {"evaluated_cycles", c.evaluated_cycles},
                      {"stall_cycles", c.stall_cycles},
                      {"slot_utilization", report_number(c.slot_utilization)},
                      {"scheduler_utilization", report_number(c.scheduler_utilization)},
                      {"link_utilization", report_number(c.link_utilization)},
                      {"matched", c.matched},
                      {"mismatched", c.mismatched},
                      {"missing", c.missing},
                      {"unexpected", c.unexpected},
                      {"error", c.error}});
    // Only a cycle with wrong results has the key, so a clean run's report is as it was.
    if (!c.diagnoses.empty()) {
      Json diagnoses = Json::array();
      for (const auto& d : c.diagnoses) diagnoses.push_back(diagnosis_json(d));
      cycles.back()["diagnoses"] = std::move(diagnoses);
    }
  }
  Json j = {
      {"source", context.source},
      {"scenario", context.scenario},
      {"platform", context.platform},
      {"device", report.device},
      {"link", report.link},
      {"replicas", report.replicas},
      {"seed", context.seeded ? Json(context.seed) : Json(nullptr)},
      {"fmax_mhz", report_number(report.fmax_mhz)},
      {"fmax_extrapolated", report.fmax_extrapolated},
      {"link_ceiling_mops", report_number(report.link_contribution_rate / 1e6)},
      {"stream", stream_form_name(report.stream)},
      {"compact_link_ceiling_mops", report_number(report.compact_link_contribution_rate / 1e6)},
      {"compute_ceiling_mops", report_number(report.replicas * report.fmax_mhz)},
      {"latencies", std::move(latencies)},
      {"cycles", std::move(cycles)},
      {"error", report.firmware_error},
      {"systemc_warnings", report.systemc_warnings},
      {"systemc_errors", report.systemc_errors},
      {"ok", report.ok()},
      {"wall_s", report_number(report.wall_s)}};
  // A path that is not UTF-8 is written with U+FFFD in place of its stray bytes rather than
  // failing the run after the fact.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace emo::cosim
