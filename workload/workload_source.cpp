#include "workload/workload_source.hpp"

#include <stdexcept>

#include "paper/scenario.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"

namespace emo::workload {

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
    return w;
  }
  const paper::Scenario scenario = paper::parse_scenario(request.scenario);
  w.source = "scenario " + scenario.name();
  w.scenario = scenario.name();
  w.seed = request.seed;
  w.seeded = true;
  w.budget_s = scenario.budget_s();
  w.attention_cycle_s = scenario.attention_cycle_s();
  AgentSimulator agent(scenario, default_character(), request.seed, request.contributions);
  w.cycles = agent.record_cycles(request.cycles);
  return w;
}

}  // namespace emo::workload
