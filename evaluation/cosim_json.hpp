// SPDX-License-Identifier: Apache-2.0
// The figures a sweep or report point needs from `emocosim run --json`'s report.
#pragma once

#include <cstdint>
#include <string>

namespace emo::evaluation {

struct CosimPoint {
  std::string scenario, device, link;
  int replicas = 0;
  std::string stream = "paper";  // the form asked for (reports made before the compact form: paper)
  std::string form = "paper";    // the form cycle 0 ran in (a compact cycle may fall back)
  bool seeded = false;           // a generated workload (false: a trace file's run)
  std::uint64_t seed = 0;        // the agent simulator's, when seeded
  double fmax_mhz = 0;
  bool fmax_extrapolated = false;
  double link_ceiling_mops = 0;          // the link preset's contribution rate at 24 B
  double compact_link_ceiling_mops = 0;  // and at the compact stream's bytes (0 in older reports)
  bool ok = false;                       // every result matched, every latency check passed
  std::string error;                     // the platform's fault, if any
  // Cycle 0 (the points run one cycle each):
  std::uint64_t emotions = 0, contributions = 0, beats = 0, stream_bytes = 0;
  std::uint64_t processor_cycles = 0, mismatched = 0;
  double t_e_s = 0, budget_s = 0, mops = 0;
  bool budget_met = false;
  double slot_utilization = 0, scheduler_utilization = 0, link_utilization = 0;
  double wall_s = 0;
};

// Throws std::runtime_error, one line naming the file, when it cannot be read, is not JSON, lacks
// a key the figures need, holds a value of another type than the report writes (a count must be
// a whole number, a figure a number, a flag true or false), or has no cycle.
CosimPoint read_cosim_json(const std::string& path);

// What a reused report must have been made with: it is refused (std::invalid_argument naming the
// file, the setting, what it has and what the run asks for) when any differs, so that --reuse
// never mixes measurements of other settings into a table.
struct CosimSettings {
  std::string scenario, device, link;
  int replicas = 0;
  std::uint64_t seed = 0;
  std::string stream = "paper";
};
CosimPoint read_reused_cosim_json(const std::string& path, const CosimSettings& expected);

}  // namespace emo::evaluation
