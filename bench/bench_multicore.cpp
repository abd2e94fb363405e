// SPDX-License-Identifier: Apache-2.0
// The multicore emotional processor's throughput on this machine, its cores evaluating emotions
// with the scalar golden model and with the vectorised kernel (the dispatched Highway target), on
// full regions of the blackboard and on compact ones (the default), in the same run, beside the
// paper's i7-980X figures (§5: 25 MOPS single core, 46 dual, 91 quad). A plain program rather than
// a Google Benchmark: the processor releases its cycles periodically (every Ta), and what is
// measured is each cycle's t_e from its release, which a benchmark loop would not respect.
#include <algorithm>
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
  std::printf(
      "bench_multicore: %u closed-loop cycles of %s (seed %llu, full size), released every Ta = "
      "%.1f ms;\n"
      "  vector kernel on Highway target %s\n",
      cycles, scenario_name, static_cast<unsigned long long>(seed),
      scenario.attention_cycle_s() * 1e3, golden::dispatched_vector_kernel().name);
  const std::vector<AttentionCycle> all =
      workload::load_workload(workload::WorkloadRequest::from_scenario(scenario_name, seed, cycles))
          .cycles;
  std::vector<std::vector<std::uint32_t>> golden;
  for (const AttentionCycle& cycle : all) golden.push_back(golden::golden_results(cycle));
  const std::size_t cpus = multicore::allowed_cpus().size();
  struct PaperFigure {
    std::size_t cores;
    double mops;
  };
  const PaperFigure paper[] = {{1, 25}, {2, 46}, {4, 91}};
  std::printf("  %-6s %-13s %-16s %-10s %-12s %-24s %-9s %s\n", "cores", "kernel", "MOPS here",
              "lowest", "vs scalar", "paper, i7-980X 3.33 GHz", "prep ms", "setup");
  // The scalar model (full regions), the vector kernel on full regions (24 bytes a contribution)
  // and on compact ones (the default: appraisal and table index, 5 bytes), in the same run.
  struct Mode {
    multicore::EmotionKernel kernel;
    bool compact;
  };
  const Mode modes[] = {{multicore::EmotionKernel::Scalar, false},
                        {multicore::EmotionKernel::Vector, false},
                        {multicore::EmotionKernel::Vector, true}};
  double single[3] = {0, 0, 0};
  std::string notes;
  for (const auto& p : paper) {
    if (p.cores > cpus) {
      std::printf("  %-6zu %-13s %-16s %-10s %-12s %-24.0f %-9s (this machine has %zu CPUs)\n",
                  p.cores, "-", "-", "-", "-", p.mops, "-", cpus);
      continue;
    }
    double scalar_mops = 0;
    for (int which = 0; which < 3; ++which) {
      multicore::MulticoreConfig config;
      config.cores = p.cores;
      config.period_s = scenario.attention_cycle_s();
      config.kernel = modes[which].kernel;
      config.compact_blackboard = modes[which].compact;
      const multicore::MulticoreRun run = multicore::run_periodic(config, all);
      const bool equal = run.states == golden;
      const double mops = run.median_mops();
      if (p.cores == 1) single[which] = mops;
      if (which == 0) scalar_mops = mops;
      char here[64], ratio[32], prep[32];
      std::snprintf(here, sizeof here, "%.1f (x%.2f)", mops,
                    single[which] > 0 ? mops / single[which] : 1.0);
      std::snprintf(ratio, sizeof ratio, which ? "x%.1f" : "-",
                    scalar_mops > 0 ? mops / scalar_mops : 0.0);
      std::snprintf(prep, sizeof prep, "%.0f", run.partition_s * 1e3);
      std::string kernel =
          which == 0 ? "scalar" : run.vector_target + (which == 1 ? " full" : " compact");
      if (which == 2 && run.compact_cycles() != run.cycles.size()) kernel += "*";
      std::string setup;
      for (const auto& c : run.cores) setup += (setup.empty() ? "" : " | ") + c.note;
      std::printf("  %-6zu %-13s %-16s %-10.1f %-12s %-24.0f %-9s %s; states %s\n", p.cores,
                  kernel.c_str(), here, run.min_mops(), ratio, p.mops, prep, setup.c_str(),
                  equal ? "equal to the golden model" : "DIFFER from the golden model");
      if (which == 2 && p.cores == 1) {
        std::size_t entries = 0;
        for (const auto& c : run.cycles) entries = std::max(entries, c.parameter_entries);
        notes = "  compact: " + std::to_string(run.compact_cycles()) + " of " +
                std::to_string(run.cycles.size()) + " cycles in compact regions (tables of up to " +
                std::to_string(entries) + " entries)";
        if (run.compact_cycles() != run.cycles.size()) {
          notes += "; * the others had more than " + std::to_string(golden::CompactTableEntries) +
                   " distinct parameter tuples and were read from full regions";
        }
      }
    }
  }
  std::printf(
      "%s\n  full: 24 bytes a contribution (a, x0, dx, y0, dy, w); compact: the appraisal and a u8 "
      "index into\n"
      "  the cycle's parameter table (5 bytes); prep ms: every cycle's Worst Fit, regions and "
      "tables, made\n"
      "  before the first release and not in t_e\n",
      notes.c_str());
  return 0;
}
