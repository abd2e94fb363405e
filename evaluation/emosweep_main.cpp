// emosweep: the replica sweep. For each device and link preset and each replica count,
// one co-simulated attention cycle of complex/relaxed/2.0 (emocosim, two processes at a time),
// beside the compute and link ceilings; writes a CSV and the figure.
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "core/atomic_file.hpp"
#include "evaluation/job_pool.hpp"
#include "evaluation/machine_info.hpp"
#include "evaluation/sweep_plan.hpp"
#include "evaluation/sweep_results.hpp"
#include "paper/platform_presets.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace emo;
using namespace emo::evaluation;

namespace {

const char* SweepScenario = "complex/relaxed/2.0";

// The replica counts emocosim was built with, from `emocosim list`'s last line.
std::vector<int> built_replica_counts(const std::string& emocosim, const std::string& scratch) {
  const auto r = run_jobs({{"emocosim list", {emocosim, "list", "devices"}, scratch}}, 1);
  if (r[0].exit_status != 0) throw std::runtime_error("cannot run " + emocosim + " list");
  std::ifstream in(scratch);
  std::string line;
  std::vector<int> counts;
  const std::string tag = "replica counts built into this binary:";
  while (std::getline(in, line)) {
    if (line.rfind(tag, 0) != 0) continue;
    std::istringstream nums(line.substr(tag.size()));
    int n;
    while (nums >> n) counts.push_back(n);
  }
  return counts;
}

int run(int argc, char** argv) {
  std::string out_dir = "build/sweep", emocosim, command_label, replicas_text;
  bool quick = false, reuse = false, plan_only = false;
  unsigned jobs = 2;
  std::uint64_t seed = 1;
  double cap = 0;
  po::options_description opts("emosweep: the replica sweep. Options");
  cli::add_help(opts);
  opts.add_options()
      ("out", po::value(&out_dir)->default_value(out_dir), "output folder")
      ("quick", po::bool_switch(&quick), "R = 1, 2, 4, 7, 8, 12, 16 and a lower cost cap (a few minutes)")
      ("replicas", po::value(&replicas_text), "replica counts, e.g. 1..16 or 1,4,8 (default 1..16)")
      ("cap", po::value(&cap)->default_value(0),
       "replica-cycles a point may simulate before its cycle is scaled down (0: 5e6, quick 1e6)")
      ("jobs", po::value(&jobs)->default_value(2), "co-simulations at a time (at most 2 on this machine)")
      ("seed", po::value(&seed)->default_value(1), "the agent simulator's seed")
      ("emocosim", po::value(&emocosim), "the emocosim binary (default: beside emosweep)")
      ("reuse", po::bool_switch(&reuse), "reuse JSON reports already in OUT/points")
      ("plan-only", po::bool_switch(&plan_only), "print the points, their sizes and estimated costs, and stop")
      ("command", po::value(&command_label), "how the outputs say they were made");
  if (!cli::parse(opts, argc, argv)) return cli::ExitOk;
  if (jobs < 1) throw po::error("--jobs must be at least 1");
  if (emocosim.empty()) emocosim = executable_directory() + "/emocosim";
  if (command_label.empty()) {
    for (int i = 0; i < argc; ++i) command_label += (i ? " " : "") + std::string(argv[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(out_dir + "/points");

  SweepPlanRule rule;
  rule.devices = {"stratix3", "stratix4"};
  for (const auto& l : paper::link_presets()) rule.links.push_back(l.name);
  if (replicas_text.empty()) replicas_text = quick ? "1,2,4,7,8,12,16" : "1..16";
  rule.replica_counts = cli::parse_replica_list("--replicas", replicas_text);
  // The cost of a point is about 2 us of this machine's time per simulated replica-cycle. Full
  // size: the paper's PCIe figure up to each device's capacity and the paper's Stratix III /
  // Ethernet at 7 replicas, and every point that costs no more than 5e6 replica-cycles (every
  // compute-bound point costs 2e6); the other link-bound points run a cycle scaled to that cost.
  rule.replica_cycle_cap = cap > 0 ? cap : (quick ? 1e6 : 5e6);
  if (!quick) rule.always_full = {{"", "pcie-paper", 0, 1}, {"stratix3", "ethernet-10g", 7, 7}};
  rule.min_contributions = quick ? 30'000 : 100'000;

  const std::vector<int> built = built_replica_counts(emocosim, out_dir + "/points/list.log");
  std::vector<int> skipped;
  std::vector<int> kept;
  for (int r : rule.replica_counts) {
    (std::find(built.begin(), built.end(), r) == built.end() ? skipped : kept).push_back(r);
  }
  rule.replica_counts = kept;
  const std::vector<SweepPoint> plan = plan_sweep(rule);

  double full = 0, reduced = 0, cost = 0;
  for (const auto& p : plan) {
    (p.full_size ? full : reduced) += 1;
    cost += p.estimated_replica_cycles;
  }
  std::printf("emosweep: %s of %s, seed %llu, %zu points (%g full size, %g on reduced cycles; cap %.3g "
              "replica-cycles), %.3g replica-cycles in all, %u at a time on %s\n",
              quick ? "QUICK sweep" : "sweep", SweepScenario, static_cast<unsigned long long>(seed), plan.size(), full,
              reduced, rule.replica_cycle_cap, cost, jobs, machine_description().c_str());
  if (!skipped.empty()) {
    std::printf("  not built into %s, skipped: R =", emocosim.c_str());
    for (int r : skipped) std::printf(" %d", r);
    std::printf(" (EMO_PROCESSOR_REPLICAS)\n");
  }
  if (plan_only) {
    for (const auto& p : plan) {
      std::printf("  %-9s %-14s R=%-2d %8llu contributions%s  %.3g replica-cycles\n", p.device.c_str(), p.link.c_str(),
                  p.replicas, static_cast<unsigned long long>(p.contributions), p.full_size ? " (full)" : "         ",
                  p.estimated_replica_cycles);
    }
    return cli::ExitOk;
  }
  std::fflush(stdout);

  std::vector<Job> job_list;
  std::vector<std::string> json_of(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const SweepPoint& p = plan[i];
    const std::string stem = p.device + "_" + p.link + "_r" + std::to_string(p.replicas) + "_n" +
                             std::to_string(p.contributions);
    json_of[i] = out_dir + "/points/" + stem + ".json";
    if (reuse && fs::exists(json_of[i])) continue;
    job_list.push_back({p.device + " + " + p.link + " R=" + std::to_string(p.replicas) +
                            (p.full_size ? "" : " (" + std::to_string(p.contributions / 1000) + " k contributions)"),
                        {emocosim, "run", "--scenario", SweepScenario, "--seed", std::to_string(seed), "--contributions",
                         p.full_size ? "0" : std::to_string(p.contributions), "--device", p.device, "--link", p.link,
                         "--replicas", std::to_string(p.replicas), "--json", json_of[i], "--no-progress"},
                        out_dir + "/points/" + stem + ".log", p.estimated_replica_cycles});
  }
  std::size_t finished = 0;
  const auto results = run_jobs(job_list, jobs, [&](std::size_t, const JobResult& r) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  [%zu/%zu %5.0f s] %s: %s, %.1f s\n", ++finished, job_list.size(), elapsed, r.name.c_str(),
                r.failure.empty() && r.exit_status == 0 ? "ok" : "FAILED", r.wall_s);
    std::fflush(stdout);
  });
  bool failed = false;
  for (std::size_t j = 0; j < results.size(); ++j) {
    if (results[j].exit_status != 0) {
      std::fprintf(stderr, "emosweep: %s failed; see %s\n", results[j].name.c_str(), job_list[j].log_path.c_str());
      failed = true;
    }
  }
  if (failed) return cli::ExitFail;

  std::vector<SweepResult> sweep;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const CosimPoint measured = read_cosim_json(json_of[i]);
    if (!measured.ok) throw std::runtime_error(json_of[i] + ": the run reports a failure: " + measured.error);
    sweep.push_back(evaluate_sweep_point(plan[i], measured));
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_text_file(out_dir + "/sweep.csv", sweep_csv(sweep));
  const std::string png = out_dir + "/sweep.png", svg = out_dir + "/sweep.svg", gp = out_dir + "/sweep_figure.gp";
  write_text_file(gp, sweep_figure_gnuplot(sweep, png + ".tmp", svg + ".tmp",
                                      std::string(quick ? "QUICK: " : "") + "one cycle of " + SweepScenario + ", seed " +
                                          std::to_string(seed)));
  const auto plot = run_jobs({{"gnuplot", {"gnuplot", gp}, out_dir + "/sweep_figure.log"}}, 1);
  if (plot[0].exit_status != 0) {
    std::fprintf(stderr, "emosweep: gnuplot failed; see %s/sweep_figure.log\n", out_dir.c_str());
    return cli::ExitFail;
  }
  fs::rename(png + ".tmp", png);
  fs::rename(svg + ".tmp", svg);

  // The summary: where each configuration turns link-bound, and how close the points come.
  std::printf("configuration                 link-bound from   MOPS / lower ceiling: full-size points; all points;"
              " / min(compute, the link at the stream's bytes per contribution)\n");
  bool all_under = true;
  for (const auto& device : rule.devices) {
    for (const auto& link : rule.links) {
      int first = 0;
      double lo = 2, hi = 0, all_lo = 2, all_hi = 0, framed_lo = 2, framed_hi = 0;
      for (const auto& r : sweep) {
        if (r.point.device != device || r.point.link != link) continue;
        all_under = all_under && r.under_both();
        if (!first && r.ceilings.bound() == Bound::Link) first = r.point.replicas;
        framed_lo = std::min(framed_lo, r.fraction_of_framed_lower());
        framed_hi = std::max(framed_hi, r.fraction_of_framed_lower());
        all_lo = std::min(all_lo, r.fraction_of_lower());
        all_hi = std::max(all_hi, r.fraction_of_lower());
        if (r.point.full_size) {
          lo = std::min(lo, r.fraction_of_lower());
          hi = std::max(hi, r.fraction_of_lower());
        }
      }
      char full_range[64] = "-", all_range[64] = "-", framed_range[64] = "-";
      if (framed_hi > 0) std::snprintf(framed_range, sizeof framed_range, "%.1f to %.1f %%", framed_lo * 100, framed_hi * 100);
      if (hi > 0) std::snprintf(full_range, sizeof full_range, "%.1f to %.1f %%", lo * 100, hi * 100);
      if (all_hi > 0) std::snprintf(all_range, sizeof all_range, "%.1f to %.1f %%", all_lo * 100, all_hi * 100);
      std::printf("  %-27s %-17s %-20s %-20s %s\n", (device + " + " + link).c_str(),
                  first ? ("R=" + std::to_string(first)).c_str() : "never", full_range, all_range, framed_range);
    }
  }
  std::printf("every point under both ceilings: %s\n", all_under ? "yes" : "NO");
  std::printf("wrote %s/sweep.csv, sweep.png, sweep.svg (%s)\n", out_dir.c_str(), command_label.c_str());
  std::printf("emosweep: run time %s\n", run_time_text(elapsed).c_str());
  return all_under ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emosweep", "emosweep --help"}, [&] { return run(argc, argv); });
}
