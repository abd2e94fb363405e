// SPDX-License-Identifier: Apache-2.0
// emosweep: the replica sweep. For each device and link preset and each replica count,
// one co-simulated attention cycle of complex/relaxed/2.0 (emocosim, two processes at a time),
// beside the compute and link ceilings; writes a CSV and the figure.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "core/atomic_file.hpp"
#include "evaluation/cosim_json.hpp"
#include "evaluation/gnuplot_figure.hpp"
#include "evaluation/jobs/job_pool.hpp"
#include "evaluation/jobs/launcher.hpp"
#include "evaluation/jobs/machine_info.hpp"
#include "evaluation/sweep_plan.hpp"
#include "evaluation/sweep_results.hpp"
#include "paper/platform_presets.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace emo;
using namespace emo::evaluation;

namespace {

const char* SweepScenario = "complex/relaxed/2.0";
const char* DefaultReplicas = "1..8,10,12,14,16";

// What `emocosim list` says of its processor models: the replica counts built, and those it runs
// (a count without a model of its own runs on the next larger one, its spare replicas idle).
struct EmocosimModels {
  std::vector<int> built, runs;

  // The model a count runs on, whose every replica costs simulation time.
  int model_for(int replicas) const {
    for (int b : built) {
      if (b >= replicas) return b;
    }
    return replicas;
  }
};

EmocosimModels emocosim_models(const std::string& emocosim, const std::string& scratch) {
  const auto r = run_jobs({{"emocosim list", {emocosim, "list", "devices"}, scratch}}, 1);
  if (r[0].exit_status != 0) throw std::runtime_error("cannot run " + emocosim + " list");
  std::ifstream in(scratch);
  std::string line;
  EmocosimModels models;
  const std::string built_tag = "replica counts built into this binary:";
  const std::string runs_tag =
      "replica counts this binary runs (a count without its own model on the next larger one):";
  while (std::getline(in, line)) {
    for (auto [tag, counts] :
         {std::pair{&built_tag, &models.built}, std::pair{&runs_tag, &models.runs}}) {
      if (line.rfind(*tag, 0) != 0) continue;
      std::istringstream nums(line.substr(tag->size()));
      int n;
      while (nums >> n) counts->push_back(n);
    }
  }
  std::sort(models.built.begin(), models.built.end());
  return models;
}

struct SweepOptions {
  std::string out_dir = "build/sweep", emocosim, command_label, replicas_text,
              streams_text = "paper,compact";
  std::vector<StreamForm> forms;
  std::vector<int> replicas;  // --replicas, or the default for the run's size
  bool quick = false, reuse = false, plan_only = false;
  unsigned jobs = 2;
  std::uint64_t seed = 1;
  std::uint64_t contributions =
      0;  // --contributions: every point's cycle (0: full, quick QuickContributions)
  LauncherOptions launcher;
};

// The QUICK sweep runs every point on an eighth of the full cycle: the link-bound throughput is
// already there (t_e is milliseconds against microseconds of fixed latency), in a few minutes.
constexpr std::uint64_t QuickContributions = 250'000;

// False when --help was asked for (it is printed).
bool read_options(int argc, char** argv, SweepOptions& o) {
  po::options_description opts("emosweep: the replica sweep. Options");
  cli::add_help(opts);
  opts.add_options()("out", po::value(&o.out_dir)->default_value(o.out_dir), "output folder")(
      "quick", po::bool_switch(&o.quick),
      "R = 1, 2, 4, 7, 8, 12, 16 on an eighth-size cycle (a few minutes)")(
      "replicas", po::value(&o.replicas_text),
      "replica counts, e.g. 1..16 or 1,4,8 (default 1..8,10,12,14,16)")(
      "streams", po::value(&o.streams_text)->default_value(o.streams_text),
      "stream forms, a comma-separated list of paper (24 B a contribution, as in the paper) and "
      "compact "
      "(5 B and a parameter table on the chip)")(
      "contributions", po::value(&o.contributions)->default_value(0),
      "contributions in every point's cycle (0: the full 2 M, quick 250 k)")(
      "jobs", po::value(&o.jobs)->default_value(2),
      "co-simulations at a time (at most 2 on this machine)")(
      "seed", po::value(&o.seed)->default_value(1), "the agent simulator's seed")(
      "emocosim", po::value(&o.emocosim), "the emocosim binary (default: beside emosweep)")(
      "reuse", po::bool_switch(&o.reuse), "reuse JSON reports already in OUT/points")(
      "plan-only", po::bool_switch(&o.plan_only),
      "print the points, their sizes and estimated costs, and stop")(
      "command", po::value(&o.command_label), "how the outputs say they were made");
  add_launcher_options(opts, o.launcher);
  if (!cli::parse(opts, argc, argv)) return false;
  if (o.jobs < 1) throw po::error("--jobs must be at least 1");
  check_launcher_options(o.launcher);
  if (o.emocosim.empty()) o.emocosim = executable_directory() + "/emocosim";
  if (o.command_label.empty()) o.command_label = command_line_text(argc, argv);
  // Every count up to the devices' capacities (7 and 8), then every other one to the largest:
  // the odd counts above 8 run on the 16-replica model and would cost a third of the sweep.
  if (o.replicas_text.empty()) o.replicas_text = o.quick ? "1,2,4,7,8,12,16" : DefaultReplicas;
  if (o.contributions == 0 && o.quick) o.contributions = QuickContributions;
  o.replicas = cli::parse_replica_list("--replicas", o.replicas_text);
  std::istringstream streams(o.streams_text);
  for (std::string form; std::getline(streams, form, ',');) {
    const std::optional<StreamForm> f = stream_form_from_name(form);
    if (!f) throw po::error("--streams: '" + form + "' is not a stream form (paper, compact)");
    if (std::find(o.forms.begin(), o.forms.end(), *f) != o.forms.end())
      throw po::error("--streams names " + form + " twice");
    o.forms.push_back(*f);
  }
  if (o.forms.empty()) throw po::error("--streams names no stream form");
  return true;
}

// The sweep's points, settled before anything runs: the measuring step only runs them, and the
// assembling step reads each point's JSON where the plan put it.
struct SweepPlan {
  SweepPlanRule rule;
  std::vector<int> skipped;  // replica counts asked for that emocosim cannot run
  std::vector<SweepPoint> points;
  std::vector<std::string> json;  // each point's report
  std::vector<Job> jobs;          // the runs that make them (--reuse leaves out those there)
};

SweepPlan plan_points(const SweepOptions& o) {
  SweepPlan plan;
  SweepPlanRule& rule = plan.rule;
  rule.devices = {"stratix3", "stratix4"};
  for (const auto& l : paper::link_presets()) rule.links.push_back(l.name);
  rule.forms = o.forms;
  rule.contributions = o.contributions;

  const EmocosimModels models = emocosim_models(o.emocosim, o.out_dir + "/points/list.log");
  for (int r : o.replicas) {
    const bool runs = std::find(models.runs.begin(), models.runs.end(), r) != models.runs.end();
    (runs ? rule.replica_counts : plan.skipped).push_back(r);
  }
  plan.points = plan_sweep(rule);

  for (const SweepPoint& p : plan.points) {
    const std::string form = stream_form_name(p.form);
    const std::string stem = p.device + "_" + p.link + "_r" + std::to_string(p.replicas) + "_n" +
                             std::to_string(p.contributions) +
                             (p.form == StreamForm::Paper ? "" : "_" + form);
    const std::string json = o.out_dir + "/points/" + stem + ".json";
    plan.json.push_back(json);
    if (o.reuse && fs::exists(json)) {
      // Checked before anything runs: a point of other settings is refused, not mixed in.
      read_reused_cosim_json(json, {SweepScenario, p.device, p.link, p.replicas, o.seed, form});
      continue;
    }
    plan.jobs.push_back(
        {p.device + " + " + p.link + (p.form == StreamForm::Paper ? "" : " " + form) +
             " R=" + std::to_string(p.replicas) +
             (p.full_size ? ""
                          : " (" + std::to_string(p.contributions / 1000) + " k contributions)"),
         {o.emocosim, "run", "--scenario", SweepScenario, "--seed", std::to_string(o.seed),
          "--contributions", p.full_size ? "0" : std::to_string(p.contributions), "--device",
          p.device, "--link", p.link, "--replicas", std::to_string(p.replicas), "--stream", form,
          "--json", json, "--no-progress"},
         o.out_dir + "/points/" + stem + ".log",
         p.estimated_replica_cycles / p.replicas * models.model_for(p.replicas)});
  }
  return plan;
}

void print_plan(const SweepOptions& o, const SweepPlan& plan, const Launcher& launcher) {
  double reduced = 0, cost = 0;
  for (const auto& p : plan.points) {
    if (!p.full_size) reduced += 1;
    cost += p.estimated_replica_cycles;
  }
  const auto contributions = static_cast<unsigned long long>(
      plan.points.empty() ? plan.rule.full_contributions : plan.points.front().contributions);
  std::printf(
      "emosweep: %s of %s, seed %llu, %zu points, each on a %s cycle of %llu contributions, "
      "%.3g replica-cycles in all, %s (%s)\n",
      o.quick ? "QUICK sweep" : "sweep", SweepScenario, static_cast<unsigned long long>(o.seed),
      plan.points.size(), reduced == 0 ? "full-size" : "reduced", contributions, cost,
      launcher.description().c_str(), machine_description().c_str());
  if (!plan.skipped.empty()) {
    std::printf("  not run by %s, skipped: R =", o.emocosim.c_str());
    for (int r : plan.skipped) std::printf(" %d", r);
    std::printf(" (EMO_PROCESSOR_REPLICAS)\n");
  }
  if (!o.plan_only) return;
  for (const auto& p : plan.points) {
    std::printf("  %-9s %-18s %-7s R=%-2d %8llu contributions%s  %.3g replica-cycles\n",
                p.device.c_str(), p.link.c_str(), stream_form_name(p.form), p.replicas,
                static_cast<unsigned long long>(p.contributions),
                p.full_size ? " (full)" : "         ", p.estimated_replica_cycles);
  }
}

// False when a run failed; each failure has had its line on stderr.
// A failed point leaves the others' JSON in OUT/points, which --reuse takes up.
bool run_points(const SweepPlan& plan, Launcher& launcher,
                std::chrono::steady_clock::time_point start) {
  std::size_t finished = 0;
  const auto results = launcher.run(plan.jobs, [&](std::size_t, const JobResult& r) {
    std::printf("  [%zu/%zu %5.0f s] %s: %s, %.1f s\n", ++finished, plan.jobs.size(),
                seconds_since(start), r.name.c_str(), failure_text(r).empty() ? "ok" : "FAILED",
                r.wall_s);
    std::fflush(stdout);
  });
  return report_failures("emosweep", plan.jobs, results);
}

std::vector<SweepResult> assemble_sweep(const SweepPlan& plan) {
  std::vector<SweepResult> sweep;
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const CosimPoint measured = read_cosim_json(plan.json[i]);
    if (!measured.ok)
      throw std::runtime_error(plan.json[i] + ": the run reports a failure: " + measured.error);
    sweep.push_back(evaluate_sweep_point(plan.points[i], measured));
  }
  return sweep;
}

void write_sweep(const SweepOptions& o, const std::vector<SweepResult>& sweep) {
  write_text_file(o.out_dir + "/sweep.csv", sweep_csv(sweep));
  const std::string subtitle = std::string(o.quick ? "QUICK: " : "") + "one cycle of " +
                               SweepScenario + ", seed " + std::to_string(o.seed);
  draw_figure(o.out_dir, "sweep", [&](const std::string& png, const std::string& svg) {
    return sweep_figure_gnuplot(sweep, png, svg, subtitle);
  });
}

// "12.3 to 45.6 %", or "-" when no point had a fraction.
std::string percent_range(double lo, double hi) {
  char text[64] = "-";
  if (hi > 0) std::snprintf(text, sizeof text, "%.1f to %.1f %%", lo * 100, hi * 100);
  return text;
}

// Where a device + link configuration turns link-bound, and how close its points come to the
// lower ceiling: the question the sweep is for, in one line.
void print_configuration(const std::string& device, const std::string& link, StreamForm form,
                         const std::vector<SweepResult>& sweep) {
  int first = 0;
  double lo = 2, hi = 0, all_lo = 2, all_hi = 0, framed_lo = 2, framed_hi = 0;
  for (const auto& r : sweep) {
    if (r.point.device != device || r.point.link != link || r.point.form != form) continue;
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
  std::printf("  %-40s %-17s %-20s %-20s %s\n",
              (device + " + " + link + ", " + stream_form_name(form)).c_str(),
              first ? ("R=" + std::to_string(first)).c_str() : "never",
              percent_range(lo, hi).c_str(), percent_range(all_lo, all_hi).c_str(),
              percent_range(framed_lo, framed_hi).c_str());
}

bool every_point_under_both(const std::vector<SweepResult>& sweep) {
  return std::all_of(sweep.begin(), sweep.end(),
                     [](const SweepResult& r) { return r.under_both(); });
}

void print_summary(const SweepOptions& o, const SweepPlanRule& rule,
                   const std::vector<SweepResult>& sweep, double elapsed_s) {
  std::printf(
      "configuration                              link-bound from   MOPS / lower ceiling: "
      "full-size points; all points;"
      " / min(compute, the link at the stream's bytes per contribution)\n");
  for (const auto& device : rule.devices)
    for (const auto& link : rule.links)
      for (StreamForm form : rule.forms) print_configuration(device, link, form, sweep);
  std::printf("every point under both ceilings: %s\n",
              every_point_under_both(sweep) ? "yes" : "NO");
  std::printf("wrote %s/sweep.csv, sweep.png, sweep.svg (%s)\n", o.out_dir.c_str(),
              o.command_label.c_str());
  std::printf("emosweep: run time %s\n", run_time_text(elapsed_s).c_str());
}

int run(int argc, char** argv) {
  SweepOptions o;
  if (!read_options(argc, argv, o)) return cli::ExitOk;
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(o.out_dir + "/points");
  const SweepPlan plan = plan_points(o);
  const auto launcher = make_launcher(o.launcher, o.jobs, o.out_dir + "/points/slurm", "emosweep");
  print_plan(o, plan, *launcher);
  if (o.plan_only) return cli::ExitOk;
  std::fflush(stdout);

  if (!run_points(plan, *launcher, start)) return cli::ExitFail;
  const std::vector<SweepResult> sweep = assemble_sweep(plan);
  const double elapsed_s = seconds_since(start);
  write_sweep(o, sweep);
  print_summary(o, plan.rule, sweep, elapsed_s);
  return every_point_under_both(sweep) ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emosweep", "emosweep --help"}, [&] { return run(argc, argv); });
}
