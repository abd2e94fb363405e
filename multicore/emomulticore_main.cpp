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

// What emomulticore was told.
struct Options {
  workload::WorkloadRequest request;
  std::string results_path;
  std::size_t cores = 1;
  std::string kernel = "vector", blackboard = "compact";
  double period = 0;
  bool no_realtime = false;
};

constexpr unsigned DefaultCycles = 3;

// Parses the command line into `o`; false when --help was asked for. Throws po::error for an
// option out of range.
bool parse_options(int argc, char** argv, Options& o) {
  po::options_description opts(
      "emomulticore: the emotional processes of each attention cycle partitioned over N cores by "
      "Worst Fit,\neach worker pinned (sched_setaffinity) at SCHED_FIFO when granted, released "
      "every period;\nbit-exact golden model. Options");
  cli::add_help(opts);
  cli::add_workload_options(opts, o.request, DefaultCycles);
  opts.add_options()  //
      ("cores", po::value(&o.cores)->default_value(1),
       "emotion cores (worker threads, one per CPU)")  //
      ("period", po::value(&o.period)->default_value(0),
       "release period in s (0: the scenario's Ta; 0.1 s for a CSV)")  //
      ("kernel", po::value(&o.kernel)->default_value("vector"),
       "how the cores evaluate emotions: vector (the SIMD kernel, best target) or scalar (one at "
       "a time)")  //
      ("blackboard", po::value(&o.blackboard)->default_value("compact"),
       "what the vector kernel reads: compact (each core's appraisals and parameter-table "
       "indices, 5 B a contribution, where a cycle's tuples fit the table) or full (24 B a "
       "contribution)")                                                              //
      ("no-realtime", po::bool_switch(&o.no_realtime), "do not ask for SCHED_FIFO")  //
      ("results", po::value(&o.results_path),
       "write the states as CSV (emotion,es,es_hex), cycles one after another");
  if (!cli::parse(opts, argc, argv)) return false;
  if (o.kernel != "vector" && o.kernel != "scalar") {
    throw po::error("--kernel must be vector or scalar, not '" + o.kernel + "'");
  }
  if (o.blackboard != "compact" && o.blackboard != "full") {
    throw po::error("--blackboard must be compact or full, not '" + o.blackboard + "'");
  }
  workload::check_request(o.request);
  return true;
}

// The run's report on stdout; whether every cycle's states equal the golden model's.
bool print_run(const Options& o, const multicore::MulticoreConfig& config,
               const multicore::MulticoreRun& run, const std::vector<AttentionCycle>& all,
               double budget) {
  std::printf(
      "  %zu core(s), %s kernel%s%s, period %.3f ms, Worst Fit and blackboard of every cycle %.1f "
      "ms before the first\n"
      "  release%s\n",
      o.cores, o.kernel.c_str(), run.vector_target.empty() ? "" : " on ", run.vector_target.c_str(),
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
              run.min_mops(), o.cores);
  if (config.kernel == multicore::EmotionKernel::Vector) {
    std::printf("; compact blackboard in %zu of %zu cycle(s)", run.compact_cycles(),
                run.cycles.size());
  }
  std::printf("\n");
  return all_equal;
}

void write_results(const std::string& path, const std::vector<AttentionCycle>& all,
                   const multicore::MulticoreRun& run) {
  std::vector<std::uint64_t> ids;
  std::vector<std::uint32_t> es;
  for (std::size_t k = 0; k < all.size(); ++k) {
    ids.insert(ids.end(), all[k].emotion_ids().begin(), all[k].emotion_ids().end());
    es.insert(es.end(), run.states[k].begin(), run.states[k].end());
  }
  workload::write_results_csv(path, ids, es);
}

int run(int argc, char** argv) {
  Options o;
  if (!parse_options(argc, argv, o)) return cli::ExitOk;
  const workload::WorkloadRequest& request = o.request;
  if (!request.scenario.empty()) {
    std::printf("emomulticore: generating %u cycle(s) of %s with seed %llu\n", request.cycles,
                paper::parse_scenario(request.scenario).name().c_str(),
                static_cast<unsigned long long>(request.seed));
    std::fflush(stdout);
  }
  const workload::Workload work = workload::load_workload(request);
  if (!request.trace.empty() && work.seeded) {
    std::printf("emomulticore: trace %s (%s, seed %llu)\n", request.trace.c_str(),
                work.scenario.c_str(), static_cast<unsigned long long>(work.seed));
  }

  multicore::MulticoreConfig config;
  config.cores = o.cores;
  config.period_s =
      o.period > 0 ? o.period : (work.attention_cycle_s > 0 ? work.attention_cycle_s : 0.1);
  config.realtime = !o.no_realtime;
  config.kernel =
      o.kernel == "vector" ? multicore::EmotionKernel::Vector : multicore::EmotionKernel::Scalar;
  config.compact_blackboard = o.blackboard == "compact";
  const multicore::MulticoreRun run = multicore::run_periodic(config, work.cycles);

  const bool all_equal = print_run(o, config, run, work.cycles, work.budget_s);
  if (!o.results_path.empty()) write_results(o.results_path, work.cycles, run);
  return all_equal ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emomulticore", "emomulticore --help"}, [&] { return run(argc, argv); });
}
