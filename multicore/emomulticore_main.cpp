// SPDX-License-Identifier: Apache-2.0
// emomulticore: the multicore emotional processor on this machine. Replays a trace or generates
// agent cycles, runs them periodically on N pinned cores and prints t_e and MOPS per cycle.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "golden/emotion_model.hpp"
#include "multicore/multicore_processor.hpp"
#include "paper/scenario.hpp"
#include "workload/trace/csv_trace.hpp"
#include "workload/workload_source.hpp"

namespace po = boost::program_options;
using namespace emo;

namespace {

int run(int argc, char** argv) {
  std::string trace, scenario_name, results_path;
  std::uint64_t seed = 1, contributions = 0;
  unsigned cycles = 3;
  std::size_t cores = 1;
  std::string kernel = "vector", blackboard = "compact";
  double period = 0;
  bool no_realtime = false;
  po::options_description opts(
      "emomulticore: the emotional processes of each attention cycle partitioned over N cores by "
      "Worst Fit,\n"
      "each worker pinned (sched_setaffinity) at SCHED_FIFO when granted, released every period;\n"
      "bit-exact golden model. Options");
  cli::add_help(opts);
  opts.add_options()("trace", po::value(&trace), "replay a recorded trace (.bin or .csv)")(
      "scenario", po::value(&scenario_name),
      "or generate cycles of a Table 4 scenario, e.g. complex/relaxed/2.0")(
      "seed", po::value(&seed)->default_value(1), "the agent simulator's seed (with --scenario)")(
      "cycles", po::value(&cycles)->default_value(3),
      "attention cycles to generate (with --scenario)")(
      "contributions", po::value(&contributions)->default_value(0),
      "contributions per generated cycle (0: Mopc)")("cores", po::value(&cores)->default_value(1),
                                                     "emotion cores (worker threads, one per CPU)")(
      "period", po::value(&period)->default_value(0),
      "release period in s (0: the scenario's Ta; 0.1 s for a CSV)")(
      "kernel", po::value(&kernel)->default_value("vector"),
      "how the cores evaluate emotions: vector (the SIMD kernel, best target) or scalar (one at a "
      "time)")("blackboard", po::value(&blackboard)->default_value("compact"),
               "what the vector kernel reads: compact (each core's appraisals and parameter-table "
               "indices, 5 B a "
               "contribution, where a cycle's tuples fit the table) or full (24 B a contribution)")(
      "no-realtime", po::bool_switch(&no_realtime), "do not ask for SCHED_FIFO")(
      "results", po::value(&results_path),
      "write the states as CSV (emotion,es,es_hex), cycles one after another");
  if (!cli::parse(opts, argc, argv)) return cli::ExitOk;
  if (kernel != "vector" && kernel != "scalar") {
    throw po::error("--kernel must be vector or scalar, not '" + kernel + "'");
  }
  if (blackboard != "compact" && blackboard != "full") {
    throw po::error("--blackboard must be compact or full, not '" + blackboard + "'");
  }
  const workload::WorkloadRequest request{trace, scenario_name, seed, cycles, contributions};
  workload::check_request(request);

  double budget = 0, ta = 0.1;
  if (!scenario_name.empty()) {
    std::printf("emomulticore: generating %u cycle(s) of %s with seed %llu\n", cycles,
                paper::parse_scenario(scenario_name).name().c_str(),
                static_cast<unsigned long long>(seed));
    std::fflush(stdout);
  }
  const workload::Workload work = workload::load_workload(request);
  const std::vector<AttentionCycle>& all = work.cycles;
  budget = work.budget_s;
  if (work.attention_cycle_s > 0) ta = work.attention_cycle_s;
  if (!trace.empty() && work.seeded) {
    std::printf("emomulticore: trace %s (%s, seed %llu)\n", trace.c_str(), work.scenario.c_str(),
                static_cast<unsigned long long>(work.seed));
  }

  multicore::MulticoreConfig config;
  config.cores = cores;
  config.period_s = period > 0 ? period : ta;
  config.realtime = !no_realtime;
  config.kernel =
      kernel == "vector" ? multicore::EmotionKernel::Vector : multicore::EmotionKernel::Scalar;
  config.compact_blackboard = blackboard == "compact";
  const multicore::MulticoreRun run = multicore::run_periodic(config, all);

  std::printf(
      "  %zu core(s), %s kernel%s%s, period %.3f ms, Worst Fit and blackboard of every cycle %.1f "
      "ms before the first\n"
      "  release%s\n",
      cores, kernel.c_str(), run.vector_target.empty() ? "" : " on ", run.vector_target.c_str(),
      config.period_s * 1e3, run.partition_s * 1e3,
      run.oversubscribed ? " (more cores than CPUs: oversubscribed)" : "");
  for (std::size_t c = 0; c < run.cores.size(); ++c)
    std::printf("  core %zu: %s\n", c, run.cores[c].note.c_str());
  bool all_equal = true;
  for (std::size_t k = 0; k < run.cycles.size(); ++k) {
    const auto& c = run.cycles[k];
    const bool equal = run.states[k] == golden::golden_results(all[k]);
    all_equal = all_equal && equal;
    std::printf("  cycle %zu: %llu emotions, %llu contributions, t_e %.3f ms", k,
                static_cast<unsigned long long>(c.emotions),
                static_cast<unsigned long long>(c.contributions), c.t_e_s * 1e3);
    if (budget > 0)
      std::printf(" (budget %.3f ms: %s)", budget * 1e3, c.t_e_s <= budget ? "met" : "MISSED");
    std::printf(", %.1f MOPS, deadline Ta %s; per core", c.mops, c.deadline_met ? "met" : "MISSED");
    for (const auto& t : c.cores) {
      std::printf(" [%llu contributions, %.3f ms]",
                  static_cast<unsigned long long>(t.contributions), (t.finish_s - t.start_s) * 1e3);
    }
    std::printf("; states %s the golden model\n", equal ? "equal" : "DIFFER FROM");
  }
  std::printf("  median %.1f MOPS, lowest %.1f MOPS on %zu core(s)", run.median_mops(),
              run.min_mops(), cores);
  if (config.kernel == multicore::EmotionKernel::Vector) {
    std::printf("; compact blackboard in %zu of %zu cycle(s)", run.compact_cycles(),
                run.cycles.size());
  }
  std::printf("\n");

  if (!results_path.empty()) {
    std::vector<std::uint64_t> ids;
    std::vector<std::uint32_t> es;
    for (std::size_t k = 0; k < all.size(); ++k) {
      ids.insert(ids.end(), all[k].emotion_ids().begin(), all[k].emotion_ids().end());
      es.insert(es.end(), run.states[k].begin(), run.states[k].end());
    }
    workload::write_results_csv(results_path, ids, es);
  }
  return all_equal ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emomulticore", "emomulticore --help"}, [&] { return run(argc, argv); });
}
