#include "multicore_capacity.hpp"

#include <algorithm>
#include <cstdio>

#include "agent_simulator.hpp"
#include "multicore_processor.hpp"

namespace emo::evaluation {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

std::vector<MulticoreMeasurement> measure_multicore(const std::vector<Scenario>& scenarios,
                                                    const std::vector<std::size_t>& core_counts,
                                                    std::uint64_t seed, unsigned cycles,
                                                    std::uint64_t contributions, bool realtime,
                                                    void (*progress)(const std::string&)) {
  std::vector<MulticoreMeasurement> out;
  for (const Scenario& scenario : scenarios) {
    // The agent runs before the measurement, never beside it: it would compete for the cores.
    AgentSimulator agent(scenario, default_character(), seed, contributions);
    std::vector<AttentionCycle> all;
    std::vector<std::vector<std::uint32_t>> golden;
    for (unsigned k = 0; k < std::max(1u, cycles); ++k) {
      if (k > 0) agent.advance();
      all.push_back(agent.cycle());
      golden.push_back(golden_results(all.back()));
    }
    std::string line = scenario.name() + ":";
    for (std::size_t cores : core_counts) {
      multicore::MulticoreConfig config;
      config.cores = cores;
      config.period_s = scenario.attention_cycle_s();
      config.realtime = realtime;
      const multicore::MulticoreRun run = multicore::run_periodic(config, all);
      MulticoreMeasurement m;
      m.scenario = scenario.name();
      m.cores = cores;
      std::vector<double> t_e;
      for (const auto& c : run.cycles) t_e.push_back(c.t_e_s);
      m.median_t_e_s = median(t_e);
      m.median_mops = run.median_mops();
      m.min_mops = run.min_mops();
      m.states_equal_golden = run.states == golden;
      m.pinned = run.all_pinned();
      m.realtime = run.all_realtime();
      std::string cpus;
      for (const auto& c : run.cores) cpus += (cpus.empty() ? "" : ", ") + std::to_string(c.cpu);
      m.setup_note = std::string(m.pinned ? "pinned to CPU " : "NOT all pinned, CPUs ") + cpus +
                     (m.realtime ? ", SCHED_FIFO granted" : ", normal priority (SCHED_FIFO refused or not asked)");
      char buf[160];
      std::snprintf(buf, sizeof buf, " %zu core%s %.1f MOPS (t_e %.2f ms)%s", cores, cores == 1 ? "" : "s",
                    m.median_mops, m.median_t_e_s * 1e3, m.states_equal_golden ? "" : " STATES DIFFER");
      line += buf;
      out.push_back(std::move(m));
    }
    if (progress) progress(line);
  }
  return out;
}

}  // namespace emo::evaluation
