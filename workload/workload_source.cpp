// SPDX-License-Identifier: Apache-2.0
#include "workload/workload_source.hpp"

#include <stdexcept>

#include "paper/scenario.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"

namespace emo::workload {

namespace {

// The readers take an empty trace or cycle, as the format allows, but nothing can be run on one:
// the firmware would refuse the descriptor of an empty cycle, and no cycles is no run at all.
void refuse_empty(const std::vector<AttentionCycle>& cycles, const std::string& path) {
  if (cycles.empty()) throw TraceError(path, "header", "no attention cycles: nothing to run");
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    if (cycles[k].emotion_count() != 0) continue;
    if (is_csv_path(path))
      throw TraceError(path, "line 2", "no emotions: the header is the only line");
    throw TraceError(path, "cycle " + std::to_string(k), "no emotions: nothing to run");
  }
}

}  // namespace

void check_request(const WorkloadRequest& request) {
  if (request.trace.empty() == request.scenario.empty())
    throw RequestError("give exactly one of --trace FILE and --scenario NAME");
  if (!request.scenario.empty()) {
    if (request.cycles == 0) throw RequestError("--cycles must be at least 1");
  }
}

Workload load_workload(const WorkloadRequest& request) {
  check_request(request);
  Workload w;
  if (!request.trace.empty()) {
    w.source = request.trace;
    const ReadOptions options{request.allow_non_finite};
    if (is_csv_path(request.trace)) {
      w.cycles.push_back(read_csv_trace(request.trace, options));
    } else {
      TraceHeader header;
      w.cycles = read_binary_trace(request.trace, &header, options);
      w.scenario = header.scenario;
      w.seed = header.seed;
      w.seeded = true;
      w.budget_s = header.budget_s;
      w.attention_cycle_s = header.attention_cycle_s;
    }
    refuse_empty(w.cycles, request.trace);
    return w;
  }
  const paper::Scenario scenario = paper::parse_scenario(request.scenario);
  w.source = "scenario " + scenario.name();
  w.scenario = scenario.name();
  w.seed = request.seed;
  w.seeded = true;
  w.budget_s = scenario.budget_s();
  w.attention_cycle_s = scenario.attention_cycle_s();
  w.required_mops = scenario.required_mops();
  w.reduced =
      request.contributions > 0 && request.contributions < scenario.contributions_per_cycle();
  AgentSimulator agent(scenario, default_character(), request.seed, request.contributions);
  w.cycles = agent.record_cycles(request.cycles);
  return w;
}

}  // namespace emo::workload
