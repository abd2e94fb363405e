// SPDX-License-Identifier: Apache-2.0
// The one way every tool and test turns "a trace file or a scenario" into attention cycles: read a
// recorded trace (.bin or .csv), or run the agent simulator on a Table 4 scenario.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/attention_cycle.hpp"

namespace emo::workload {

struct WorkloadRequest {
  std::string trace;                // a recorded trace, .bin or .csv; or
  std::string scenario;             // a Table 4 scenario, "complex/relaxed/2.0"
  std::uint64_t seed = 1;           // the agent simulator's (with a scenario)
  unsigned cycles = 1;              // cycles to generate (with a scenario)
  std::uint64_t contributions = 0;  // per generated cycle; 0: the scenario's Mopc
  bool allow_non_finite = false;    // accept NaN/inf parameters in a trace

  static WorkloadRequest from_trace(std::string path, bool allow_non_finite = false) {
    WorkloadRequest r;
    r.trace = std::move(path);
    r.allow_non_finite = allow_non_finite;
    return r;
  }
  static WorkloadRequest from_scenario(std::string name, std::uint64_t seed = 1,
                                       unsigned cycles = 1, std::uint64_t contributions = 0) {
    WorkloadRequest r;
    r.scenario = std::move(name);
    r.seed = seed;
    r.cycles = cycles;
    r.contributions = contributions;
    return r;
  }
};

struct Workload {
  std::vector<AttentionCycle> cycles;
  std::string source;    // the trace's path, or "scenario NAME"
  std::string scenario;  // the scenario's name; empty for a CSV trace
  std::uint64_t seed = 0;
  bool seeded = false;  // a generated workload or a binary trace, which records its seed
  double budget_s = 0;  // the t_e budget; 0 when the source does not say
  // A generated cycle smaller than the scenario's Mopc (--contributions): its t_e says nothing
  // against the budget; what the budget stands for is the scenario's required MOPS.
  bool reduced = false;
  double required_mops = 0;
  double attention_cycle_s = 0;  // Ta; 0 when the source does not say
};

// A request that names neither or both sources, or no cycles: a usage error of the tool that made
// it (the command-line helper adds its --help hint, as for any option error).
class RequestError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws RequestError for a request that names neither or both sources, or no cycles.
void check_request(const WorkloadRequest& request);
// check_request, then the cycles; throws std::invalid_argument for an unknown scenario and
// TraceError for a trace that cannot be read or has nothing to run (no cycles, a cycle of no
// emotions).
Workload load_workload(const WorkloadRequest& request);

}  // namespace emo::workload
