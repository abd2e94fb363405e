// The multicore emotional processor's throughput on this machine, its cores evaluating emotions
// with the scalar golden model and with the vectorised kernel (the dispatched Highway target) in
// the same run, beside the paper's i7-980X figures (§5: 25 MOPS single core, 46 dual, 91 quad).
// A plain program rather than a Google Benchmark: the processor releases its cycles periodically
// (every Ta), and what is measured is each cycle's t_e from its release, which a benchmark loop
// would not respect.
#include <cstdio>
#include <string>
#include <vector>

#include "golden/emotion_model.hpp"
#include "golden/vector_kernel.hpp"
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
  std::printf("bench_multicore: %u closed-loop cycles of %s (seed %llu, full size), released every Ta = %.1f ms;\n"
              "  vector kernel on Highway target %s\n",
              cycles, scenario_name, static_cast<unsigned long long>(seed), scenario.attention_cycle_s() * 1e3,
              golden::dispatched_vector_kernel().name);
  const std::vector<AttentionCycle> all =
      workload::load_workload(workload::WorkloadRequest::from_scenario(scenario_name, seed, cycles)).cycles;
  std::vector<std::vector<std::uint32_t>> golden;
  for (const AttentionCycle& cycle : all) golden.push_back(golden::golden_results(cycle));
  const std::size_t cpus = multicore::allowed_cpus().size();
  struct PaperFigure {
    std::size_t cores;
    double mops;
  };
  const PaperFigure paper[] = {{1, 25}, {2, 46}, {4, 91}};
  std::printf("  %-6s %-8s %-16s %-10s %-12s %-24s %s\n", "cores", "kernel", "MOPS here", "lowest", "vs scalar",
              "paper, i7-980X 3.33 GHz", "setup");
  double single[2] = {0, 0};
  for (const auto& p : paper) {
    if (p.cores > cpus) {
      std::printf("  %-6zu %-8s %-16s %-10s %-12s %-24.0f (this machine has %zu CPUs)\n", p.cores, "-", "-", "-", "-",
                  p.mops, cpus);
      continue;
    }
    double scalar_mops = 0;
    for (const multicore::EmotionKernel kernel : {multicore::EmotionKernel::Scalar, multicore::EmotionKernel::Vector}) {
      const int which = kernel == multicore::EmotionKernel::Vector;
      multicore::MulticoreConfig config;
      config.cores = p.cores;
      config.period_s = scenario.attention_cycle_s();
      config.kernel = kernel;
      const multicore::MulticoreRun run = multicore::run_periodic(config, all);
      const bool equal = run.states == golden;
      const double mops = run.median_mops();
      if (p.cores == 1) single[which] = mops;
      if (!which) scalar_mops = mops;
      char here[64], ratio[32];
      std::snprintf(here, sizeof here, "%.1f (x%.2f)", mops, single[which] > 0 ? mops / single[which] : 1.0);
      std::snprintf(ratio, sizeof ratio, which ? "x%.1f" : "-", scalar_mops > 0 ? mops / scalar_mops : 0.0);
      std::string setup;
      for (const auto& c : run.cores) setup += (setup.empty() ? "" : " | ") + c.note;
      std::printf("  %-6zu %-8s %-16s %-10.1f %-12s %-24.0f %s; states %s\n", p.cores,
                  which ? run.vector_target.c_str() : "scalar", here, run.min_mops(), ratio, p.mops, setup.c_str(),
                  equal ? "equal to the golden model" : "DIFFER from the golden model");
    }
  }
  return 0;
}
