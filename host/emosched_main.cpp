// SPDX-License-Identifier: Apache-2.0
// emosched: the host's stream scheduler measured on agent cycles: its slot utilization for a list
// of replica counts, on recorded traces or on cycles the agent simulator generates.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "host/stream_scheduler.hpp"
#include "paper/scenario.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/trace_cycles.hpp"

namespace po = boost::program_options;
using namespace emo;

namespace {

constexpr const char* Overview = R"(emosched: the host's stream scheduler on agent cycles

usage: emosched <command> [options]        emosched <command> --help for its options

commands:
  utilization   the stream scheduler's slot utilization for 1..8 replicas

examples:
  emosched utilization --scenario all --replicas 1..8
  emosched utilization --trace workload/traces/agent_complex_relaxed_2.0.bin --replicas 1,4,8
)";

int command_utilization(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::vector<std::string> traces;
  std::string scenario_name, replicas_text;
  std::uint64_t seed = 0, contributions = 0;
  opts.add_options()("trace", po::value(&traces)->multitoken(),
                     "trace file(s): every cycle is scheduled")(
      "scenario", po::value(&scenario_name),
      "generate cycle 0 of this scenario instead, or 'all' for the 27")(
      "seed", po::value(&seed)->default_value(1), "seed for --scenario")(
      "contributions", po::value(&contributions)->default_value(0),
      "contributions per generated cycle; 0 = the scenario's Mopc")(
      "replicas", po::value(&replicas_text)->default_value("1..8"),
      "replica counts: N, A..B or A,B,C");
  if (!cli::parse(opts, args,
                  cli::subcommand_help(
                      "emosched utilization",
                      "slot utilization = contributions / (beats x R) of the stream scheduler")))
    return cli::ExitOk;
  const std::vector<int> replicas = cli::parse_replica_list("--replicas", replicas_text);
  if (traces.empty() == scenario_name.empty())
    throw std::invalid_argument("give either --trace or --scenario");
  std::printf("%-34s %10s", "cycle", "contribs");
  for (int r : replicas) std::printf("   R=%-4d", r);
  std::printf("\n");
  double worst = 1.0;
  auto row = [&](const std::string& label, const AttentionCycle& c) {
    std::printf("%-34s %10zu", label.c_str(), c.contribution_count());
    for (int r : replicas) {
      const double u = host::make_schedule(c, r).utilization();
      worst = std::min(worst, u);
      std::printf(" %8.4f%%", 100.0 * u);
    }
    std::printf("\n");
    std::fflush(stdout);
  };
  if (!scenario_name.empty()) {
    std::printf("(seed %llu)\n", static_cast<unsigned long long>(seed));
    std::vector<paper::Scenario> scenarios;
    if (scenario_name == "all") scenarios = paper::all_scenarios();
    else scenarios.push_back(paper::parse_scenario(scenario_name));
    for (const paper::Scenario& s : scenarios) {
      workload::AgentSimulator agent(s, workload::default_character(), seed, contributions);
      row(s.name(), agent.cycle());
    }
  }
  for (const std::string& t : traces)
    workload::for_each_trace_cycle(
        t, workload::ReadOptions{}, [&](std::uint32_t index, const AttentionCycle& c) {
          row(t.substr(t.find_last_of('/') + 1) + " #" + std::to_string(index), c);
        });
  std::printf("worst: %.4f%%\n", 100.0 * worst);
  return cli::ExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_subcommand("emosched", Overview, {{"utilization", command_utilization}}, argc,
                             argv);
}
