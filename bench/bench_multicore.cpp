// The multicore emotional processor's throughput on this machine beside the paper's i7-980X
// figures (§5: 25 MOPS single core, 46 dual, 91 quad). A plain program rather than a Google
// Benchmark: the processor releases its cycles periodically (every Ta), and what is measured is
// each cycle's t_e from its release, which a benchmark loop would not respect.
#include <cstdio>
#include <string>
#include <vector>

#include "golden/emotion_model.hpp"
#include "multicore/core_affinity.hpp"
#include "multicore/multicore_processor.hpp"
#include "paper/scenario.hpp"
#include "workload/workload_source.hpp"

using namespace emo;

int main() {
  const char* scenario_name = "complex/relaxed/2.0";
  const std::uint64_t seed = 1;
  const unsigned cycles = 5;
  const paper::Scenario scenario = paper::parse_scenario(scenario_name);
  std::printf("bench_multicore: %u closed-loop cycles of %s (seed %llu, full size), released every Ta = %.1f ms\n",
              cycles, scenario_name, static_cast<unsigned long long>(seed), scenario.attention_cycle_s() * 1e3);
  const std::vector<AttentionCycle> all = workload::load_workload(workload::WorkloadRequest::from_scenario(scenario_name, seed, cycles)).cycles;
  const std::size_t cpus = multicore::allowed_cpus().size();
  struct PaperFigure {
    std::size_t cores;
    double mops;
  };
  const PaperFigure paper[] = {{1, 25}, {2, 46}, {4, 91}};
  std::printf("  %-6s %-16s %-12s %-22s %s\n", "cores", "MOPS here", "lowest", "paper, i7-980X 3.33 GHz", "setup");
  double single = 0;
  for (const auto& p : paper) {
    if (p.cores > cpus) {
      std::printf("  %-6zu %-16s %-12s %-22.0f (this machine has %zu CPUs)\n", p.cores, "-", "-", p.mops, cpus);
      continue;
    }
    multicore::MulticoreConfig config;
    config.cores = p.cores;
    config.period_s = scenario.attention_cycle_s();
    const multicore::MulticoreRun run = multicore::run_periodic(config, all);
    bool equal = true;
    for (std::size_t k = 0; k < all.size(); ++k) equal = equal && run.states[k] == golden::golden_results(all[k]);
    if (p.cores == 1) single = run.median_mops();
    char here[64];
    std::snprintf(here, sizeof here, "%.1f (x%.2f)", run.median_mops(), single > 0 ? run.median_mops() / single : 1.0);
    std::string setup;
    for (const auto& c : run.cores) setup += (setup.empty() ? "" : " | ") + c.note;
    std::printf("  %-6zu %-16s %-12.1f %-22.0f %s; states %s\n", p.cores, here, run.min_mops(), p.mops, setup.c_str(),
                equal ? "equal to the golden model" : "DIFFER from the golden model");
  }
  return 0;
}
