// SPDX-License-Identifier: Apache-2.0
// emoreport: the paper's platform comparison (§5, Figs. 18-26) made by measurement. Runs this
// machine's multicore processor on every scenario, co-simulates Stratix III / Ethernet and
// Stratix IV / PCIe (emocosim, two processes at a time), and writes the Markdown and CSV tables
// and the figure.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "core/atomic_file.hpp"
#include "evaluation/comparison_figure.hpp"
#include "evaluation/comparison_table.hpp"
#include "evaluation/cosim_json.hpp"
#include "evaluation/gnuplot_figure.hpp"
#include "evaluation/jobs/job_pool.hpp"
#include "evaluation/jobs/launcher.hpp"
#include "evaluation/jobs/machine_info.hpp"
#include "evaluation/multicore_capacity.hpp"
#include "golden/vector_kernel.hpp"
#include "paper/platform_presets.hpp"
#include "paper/scenario.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace emo;
using namespace emo::evaluation;

namespace {

struct CosimPlatform {
  std::string key, label, preset;
  std::optional<paper::PaperPlatform>
      stands_for;                // the paper's platform it re-measures; none beyond the paper
  paper::PaperPlatform nearest;  // whose Table 9 capacity picks a QUICK report's scenario
  int replicas;
  std::string stream = "paper";
};

// The paper's two FPGA platforms, at the replica counts the paper synthesized, in the paper's
// stream form; then beyond the paper, the same devices with the compact stream and its parameter
// table (docs/design.md §6), and Stratix III over jumbo-frame 10 GbE.
const std::vector<CosimPlatform>& cosim_platforms() {
  using paper::PaperPlatform;
  static const std::vector<CosimPlatform> platforms = {
      {"stratix3-cosim", "Stratix III / 10GbE (co-sim, R=7)", "stratix3-ethernet",
       PaperPlatform::StratixIII, PaperPlatform::StratixIII, 7},
      {"stratix4-cosim", "Stratix IV / PCIe (co-sim, R=8)", "stratix4-pcie",
       PaperPlatform::StratixIV, PaperPlatform::StratixIV, 8},
      {"stratix3-compact", "Stratix III / 10GbE, compact stream (co-sim, R=7)", "stratix3-ethernet",
       std::nullopt, PaperPlatform::StratixIII, 7, "compact"},
      {"stratix3-jumbo-compact", "Stratix III / 10GbE jumbo, compact stream (co-sim, R=7)",
       "stratix3-ethernet-jumbo", std::nullopt, PaperPlatform::StratixIII, 7, "compact"},
      {"stratix4-compact", "Stratix IV / PCIe, compact stream (co-sim, R=8)", "stratix4-pcie",
       std::nullopt, PaperPlatform::StratixIV, 8, "compact"},
  };
  return platforms;
}

// The scenario of `complexity` whose requirement is nearest the platform's Table 9 capacity:
// where a measured capacity a few percent off the paper's could turn the verdict, so the one a
// QUICK report runs (Stratix III: simple/relaxed/2.0's 51, normal/normal/2.0's 33,
// complex/stressed/2.0's 39).
std::size_t representative_scenario(const std::vector<paper::Scenario>& scenarios,
                                    paper::Complexity complexity, paper::PaperPlatform platform) {
  const double capacity = paper::paper_platform(platform).capacity_mops;
  std::size_t best = scenarios.size();
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (scenarios[s].complexity != complexity) continue;
    if (best == scenarios.size() || std::abs(scenarios[s].required_mops() - capacity) <
                                        std::abs(scenarios[best].required_mops() - capacity)) {
      best = s;
    }
  }
  return best;
}

// QUICK runs a cycle of an eighth of the scenario's Mopc: enough for a link-bound throughput
// (t_e is milliseconds against microseconds of fixed latency), not for a t_e against the budget.
constexpr std::uint64_t QuickFraction = 8;

void print_line(const std::string& line) {
  std::printf("  %s\n", line.c_str());
  std::fflush(stdout);
}

// The runs' relative cost, only to start the longest first so that the two job slots finish
// together: the Verilated processor is clocked through the whole t_e, and behind 10 GbE t_e is
// five times PCIe's for the same cycle, at 7 replicas against 8.
double relative_cost(const CosimPlatform& p, const paper::Scenario& s) {
  const double slow_link = p.preset == "stratix3-ethernet" ? 5.2 * 7.0 / 8.0 : 1.0;
  const double stream =
      p.stream == "compact" ? 0.25 : 1.0;  // a t_e about a fifth as long, busier cycles
  return static_cast<double>(s.contributions_per_cycle()) * slow_link * stream;
}

struct ReportOptions {
  std::string out_dir = "build/report", emocosim, command_label;
  bool quick = false, reuse = false, no_realtime = false;
  unsigned jobs = 2, multicore_cycles = 0;
  std::uint64_t seed = 1;
  LauncherOptions launcher;
};

// False when --help was asked for (it is printed).
bool read_options(int argc, char** argv, ReportOptions& o) {
  po::options_description opts(
      "emoreport: the platform comparison of the paper's §5, measured. Options");
  cli::add_help(opts);
  opts.add_options()("out", po::value(&o.out_dir)->default_value(o.out_dir), "output folder")(
      "quick", po::bool_switch(&o.quick),
      "co-simulate one scenario per complexity and platform on an eighth-size cycle and apply its "
      "throughput to "
      "the other 8; 2 multicore cycles per scenario")(
      "jobs", po::value(&o.jobs)->default_value(2),
      "co-simulations at a time (at most 2 on this machine)")(
      "seed", po::value(&o.seed)->default_value(1),
      "the agent simulator's seed for every scenario")(
      "multicore-cycles", po::value(&o.multicore_cycles)->default_value(0),
      "periodic cycles per scenario (0: 3, quick 2)")(
      "no-realtime", po::bool_switch(&o.no_realtime),
      "do not ask SCHED_FIFO for the multicore workers")(
      "emocosim", po::value(&o.emocosim), "the emocosim binary (default: beside emoreport)")(
      "reuse", po::bool_switch(&o.reuse), "reuse co-simulation JSON reports already in OUT/cosim")(
      "command", po::value(&o.command_label),
      "how the report says it was made (default: this command line)");
  add_launcher_options(opts, o.launcher);
  if (!cli::parse(opts, argc, argv)) return false;
  if (o.jobs < 1) throw po::error("--jobs must be at least 1");
  check_launcher_options(o.launcher);
  if (o.multicore_cycles == 0) o.multicore_cycles = o.quick ? 2 : 3;
  if (o.emocosim.empty()) o.emocosim = executable_directory() + "/emocosim";
  if (o.command_label.empty()) o.command_label = command_line_text(argc, argv);
  return true;
}

// One co-simulated point: a platform on a scenario, and the JSON report its run leaves.
struct CosimRun {
  std::size_t platform, scenario;
  std::string json;
};

// What the report will measure, settled before anything runs, so that the measuring steps only
// run and the assembling step knows which point stands for which scenarios.
struct ReportPlan {
  std::vector<paper::Scenario> scenarios = paper::all_scenarios();
  std::vector<std::size_t> core_counts = {1, 2};
  // The paper's processes evaluated one at a time, and the vectorised kernel beside them.
  std::vector<multicore::EmotionKernel> kernels = {multicore::EmotionKernel::Scalar,
                                                   multicore::EmotionKernel::Vector};
  std::string multicore_csv;
  bool reuse_multicore = false;  // --reuse and an earlier run's multicore.csv is there
  std::vector<CosimRun> points;  // every point a co-simulated column reads
  std::vector<Job> jobs;  // the runs that make the points' JSON (--reuse leaves out those there)

  bool reuses_any() const { return reuse_multicore || jobs.size() < points.size(); }
};

ReportPlan plan_report(const ReportOptions& o) {
  ReportPlan plan;
  plan.multicore_csv = o.out_dir + "/multicore.csv";
  plan.reuse_multicore = o.reuse && fs::exists(plan.multicore_csv);
  for (std::size_t p = 0; p < cosim_platforms().size(); ++p) {
    for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
      const paper::Scenario& sc = plan.scenarios[s];
      const CosimPlatform& cp = cosim_platforms()[p];
      // The full report co-simulates every platform on all 27 scenarios; QUICK one per complexity.
      if (o.quick && s != representative_scenario(plan.scenarios, sc.complexity, cp.nearest))
        continue;
      const std::uint64_t contributions =
          o.quick ? sc.contributions_per_cycle() / QuickFraction : 0;
      std::string stem = cp.preset + (cp.stream == "paper" ? "" : "_" + cp.stream) + "_" +
                         sc.name() + (o.quick ? "_quick" : "");
      for (char& c : stem) c = c == '/' ? '_' : c;
      const std::string json = o.out_dir + "/cosim/" + stem + ".json";
      plan.points.push_back({p, s, json});
      if (o.reuse && fs::exists(json)) {
        // Checked now, before anything runs: a report of other settings is refused, not mixed in.
        const paper::PlatformPreset& preset = paper::find_platform(cp.preset);
        read_reused_cosim_json(
            json, {sc.name(), preset.device, preset.link, cp.replicas, o.seed, cp.stream});
        continue;
      }
      plan.jobs.push_back(
          {cp.preset + (cp.stream == "paper" ? "" : " " + cp.stream) + " " + sc.name(),
           {o.emocosim, "run", "--scenario", sc.name(), "--seed", std::to_string(o.seed),
            "--contributions", std::to_string(contributions), "--platform", cp.preset, "--replicas",
            std::to_string(cp.replicas), "--stream", cp.stream, "--json", json, "--no-progress"},
           o.out_dir + "/cosim/" + stem + ".log",
           relative_cost(cp, sc)});
    }
  }
  return plan;
}

// The multicore processor runs first, alone on the machine: the co-simulations would take its
// cores.
std::vector<MulticoreMeasurement> measure_multicore_columns(const ReportOptions& o,
                                                            const ReportPlan& plan) {
  if (plan.reuse_multicore) {
    std::printf("multicore: reusing %s\n", plan.multicore_csv.c_str());
    std::vector<MulticoreMeasurement> multicore =
        read_multicore_measurements_csv(plan.multicore_csv);
    for (const auto& m : multicore) {
      if (m.seed != o.seed || m.cycles != o.multicore_cycles) {
        throw std::invalid_argument(plan.multicore_csv + ": reused measurements made with seed " +
                                    std::to_string(m.seed) + " and " + std::to_string(m.cycles) +
                                    " cycles, this run asks for seed " + std::to_string(o.seed) +
                                    " and " + std::to_string(o.multicore_cycles) +
                                    " (delete it, or run without --reuse)");
      }
    }
    const std::size_t expected =
        plan.scenarios.size() * plan.core_counts.size() * plan.kernels.size();
    if (multicore.size() != expected) {
      throw std::runtime_error(plan.multicore_csv + ": " + std::to_string(multicore.size()) +
                               " rows, expected " + std::to_string(expected));
    }
    return multicore;
  }
  std::printf(
      "multicore: %u periodic cycle(s) of each scenario at its Ta on 1 and 2 pinned cores, scalar "
      "and "
      "vector kernel (%s)\n",
      o.multicore_cycles, golden::dispatched_vector_kernel().name);
  std::fflush(stdout);
  std::vector<MulticoreMeasurement> multicore =
      measure_multicore(plan.scenarios, plan.core_counts, plan.kernels, o.seed, o.multicore_cycles,
                        0, !o.no_realtime, print_line);
  write_text_file(plan.multicore_csv, multicore_measurements_csv(multicore));
  // The report is made from the measurements as recorded (9 significant digits), so that a later
  // --reuse of the file, which reads them back, gives the same report to the last digit.
  return read_multicore_measurements_csv(plan.multicore_csv);
}

// False when a run failed; each failure has had its line on stderr, and the points that finished
// are left in OUT/cosim for --reuse.
bool run_cosimulations(const ReportOptions& o, const ReportPlan& plan, Launcher& launcher) {
  std::printf("co-simulation: %zu run(s) of one %s cycle, %s (%s)\n", plan.jobs.size(),
              o.quick ? "eighth-size" : "full-size", launcher.description().c_str(),
              o.emocosim.c_str());
  std::fflush(stdout);
  std::size_t finished = 0;
  const auto results = launcher.run(plan.jobs, [&](std::size_t, const JobResult& r) {
    const std::string why = failure_text(r);
    std::printf("  [%zu/%zu] %s: %s in %.1f s\n", ++finished, plan.jobs.size(), r.name.c_str(),
                why.empty() ? "ok" : why.c_str(), r.wall_s);
    std::fflush(stdout);
  });
  return report_failures("emoreport", plan.jobs, results);
}

// A co-simulated platform's column from its points' JSON; a scenario without a point of its own
// (QUICK) takes the point of its complexity.
CapacityColumn cosim_column(const ReportOptions& o, const ReportPlan& plan, std::size_t platform) {
  const std::vector<paper::Scenario>& scenarios = plan.scenarios;
  const CosimPlatform& cp = cosim_platforms()[platform];
  CapacityColumn c;
  c.key = cp.key;
  c.label = cp.label;
  c.measured = true;
  c.stands_for = cp.stands_for;
  c.capacity_mops.assign(scenarios.size(), 0);
  c.t_e_s.assign(scenarios.size(), 0);
  c.measured_on.assign(scenarios.size(), "");
  std::map<paper::Complexity, std::pair<CosimPoint, std::string>> by_complexity;
  for (const auto& pr : plan.points) {
    if (pr.platform != platform) continue;
    const CosimPoint point = read_cosim_json(pr.json);
    if (!point.ok || point.mismatched != 0)
      throw std::runtime_error(pr.json + " reports a failure (" + point.error + ")");
    if (point.form != cp.stream)
      throw std::runtime_error(pr.json + " ran in the " + point.form + " form, the column is " +
                               cp.stream + "'s");
    const std::string on =
        cp.preset + " R=" + std::to_string(cp.replicas) +
        (cp.stream == "paper" ? "" : " --stream " + cp.stream) + " " +
        scenarios[pr.scenario].name() + " seed " + std::to_string(point.seed) +
        (o.quick ? " (" + std::to_string(point.contributions) + " contributions)" : "");
    c.capacity_mops[pr.scenario] = point.mops;
    // A reduced cycle's t_e says nothing against the full cycle's budget.
    c.t_e_s[pr.scenario] = o.quick ? 0.0 : point.t_e_s;
    c.measured_on[pr.scenario] = on;
    by_complexity[scenarios[pr.scenario].complexity] = {point, on};
  }
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (!c.measured_on[s].empty()) continue;
    const auto& [point, on] = by_complexity.at(scenarios[s].complexity);
    c.capacity_mops[s] = point.mops;
    c.t_e_s[s] = o.quick ? 0.0 : point.t_e_s;
    c.measured_on[s] = on + " (same complexity, applied)";
  }
  const bool every = !o.quick;
  c.source =
      "co-simulated by `emocosim run --scenario S --seed " + std::to_string(o.seed) +
      " --platform " + cp.preset + " --replicas " + std::to_string(cp.replicas) +
      (cp.stream == "paper" ? "" : " --stream " + cp.stream) + "`: one attention cycle (cycle 0" +
      (o.quick ? ", an eighth of the scenario's Mopc: QUICK" : ", full size") + ") of " +
      (every
           ? std::string("every scenario")
           : std::string(
                 "one scenario per complexity, the one whose requirement is nearest the paper's ") +
                 std::to_string(static_cast<int>(paper::paper_platform(cp.nearest).capacity_mops)) +
                 " MOPS, its MOPS applied to the 9 scenarios of that complexity (a link-bound t_e "
                 "depends on "
                 "the cycle's size, not on its appraisals; the full report runs all 27)") +
      "; capacity = contributions / t_e, every result checked bit for bit against the golden "
      "model" +
      (cp.stream == "paper"
           ? std::string(".")
           : std::string("; beyond the paper: the compact stream (appraisal and a parameter "
                         "table index per slot, 5 B, the table loaded first and counted in "
                         "t_e)."));
  return c;
}

bool states_equal_golden(const std::vector<MulticoreMeasurement>& multicore) {
  bool equal = true;
  for (const auto& m : multicore) equal = equal && m.states_equal_golden;
  return equal;
}

CapacityColumn multicore_column(const ReportOptions& o,
                                const std::vector<MulticoreMeasurement>& multicore,
                                std::size_t cores, multicore::EmotionKernel kernel) {
  const bool vector = kernel == multicore::EmotionKernel::Vector;
  CapacityColumn c;
  // The scalar columns keep the keys they had before the vector kernel joined them.
  c.key = std::string(vector ? "multicore-vector-" : "multicore-") + std::to_string(cores);
  std::string note, target;
  for (const auto& m : multicore) {
    if (m.cores != cores || m.kernel != multicore::kernel_name(kernel)) continue;
    c.capacity_mops.push_back(m.median_mops);
    c.t_e_s.push_back(m.median_t_e_s);
    c.measured_on.push_back("emomulticore --scenario " + m.scenario + " --seed " +
                            std::to_string(m.seed) + " --cycles " +
                            std::to_string(o.multicore_cycles) + " --cores " +
                            std::to_string(cores) + " --kernel " + m.kernel);
    note = m.setup_note;
    target = m.vector_target;
  }
  c.label = "this machine, " + std::to_string(cores) + " core" + (cores == 1 ? "" : "s") +
            (vector ? ", vector " + target : std::string(", scalar")) + " (measured)";
  c.measured = true;
  c.source = "this machine's multicore emotional processor (multicore/): each scenario's first " +
             std::to_string(o.multicore_cycles) + " agent cycles (seed " + std::to_string(o.seed) +
             ", full size) released every Ta, Worst Fit over " + std::to_string(cores) +
             " worker(s) (" + note + "), each evaluating its processes " +
             (vector ? "with the vectorised kernel on Highway target " + target +
                           " (golden/vector_kernel.hpp)"
                     : std::string("one at a time with the scalar golden model")) +
             "; capacity = contributions / t_e, the median over the cycles; states " +
             (states_equal_golden(multicore) ? "equal" : "NOT equal") +
             " to the golden model's bit for bit.";
  return c;
}

// The columns in the order of the paper's figures: each paper platform's bar, its co-simulation
// beside it, and this machine's multicore processor last.
ComparisonReport assemble_report(const ReportOptions& o, const ReportPlan& plan,
                                 const std::string& machine,
                                 const std::vector<MulticoreMeasurement>& multicore) {
  ComparisonReport report;
  report.scenarios = plan.scenarios;
  report.machine = machine;
  report.command = o.command_label;
  if (plan.reuses_any())
    report.provenance =
        "redrawn with --reuse from measurements an earlier run left in " + o.out_dir;
  auto paper = [&](paper::PaperPlatform p) {
    return paper_column(paper::paper_platform(p), plan.scenarios.size());
  };
  std::vector<CapacityColumn> cosim_columns;
  for (std::size_t p = 0; p < cosim_platforms().size(); ++p)
    cosim_columns.push_back(cosim_column(o, plan, p));
  report.columns = {paper(paper::PaperPlatform::SingleCore),
                    paper(paper::PaperPlatform::StratixIII),
                    cosim_columns[0],
                    paper(paper::PaperPlatform::DualCore),
                    paper(paper::PaperPlatform::QuadCore),
                    paper(paper::PaperPlatform::StratixIV),
                    cosim_columns[1]};
  for (const multicore::EmotionKernel kernel : plan.kernels) {
    for (std::size_t cores : plan.core_counts)
      report.columns.push_back(multicore_column(o, multicore, cores, kernel));
  }
  // Beyond the paper: the compact stream's co-simulations.
  for (std::size_t p = 2; p < cosim_columns.size(); ++p) report.columns.push_back(cosim_columns[p]);
  report.method.push_back(
      "Multicore: SCHED_FIFO is asked for and used when granted (the note above says which); "
      "the machine was shared with other work, so its figures are those of a busy 2-core host.");
  return report;
}

void write_report(const std::string& out_dir, const ComparisonReport& report) {
  write_text_file(out_dir + "/comparison.md", comparison_markdown(report, "comparison.png"));
  write_text_file(out_dir + "/comparison.csv", comparison_csv(report));
  const std::vector<FigureBar> bars = {{"single", "Single (paper)", "#7f7f7f"},
                                       {"stratix3", "S III (paper)", "#2ca02c"},
                                       {"stratix3-cosim", "S III (co-sim)", "#2ca02c"},
                                       {"dual", "Dual (paper)", "#9467bd"},
                                       {"quad", "Quad (paper)", "#8c564b"},
                                       {"stratix4", "S IV (paper)", "#1f77b4"},
                                       {"stratix4-cosim", "S IV (co-sim)", "#1f77b4"},
                                       {"multicore-1", "here, 1 core", "#ff7f0e"},
                                       {"multicore-2", "here, 2 cores", "#e377c2"},
                                       {"multicore-vector-1", "here, 1 core SIMD", "#d62728"},
                                       {"multicore-vector-2", "here, 2 cores SIMD", "#17becf"},
                                       {"stratix3-compact", "S III compact", "#98df8a"},
                                       {"stratix3-jumbo-compact", "S III jumbo compact", "#bcbd22"},
                                       {"stratix4-compact", "S IV compact", "#aec7e8"}};
  draw_figure(out_dir, "comparison", [&](const std::string& png, const std::string& svg) {
    return comparison_figure_gnuplot(report, bars, png, svg);
  });
}

void print_summary(const std::string& out_dir, const ComparisonReport& report) {
  std::printf("summary (solved of 27, strict rule):\n");
  for (const auto& c : report.columns) {
    const SolvedCount n = report.solved(c);
    std::printf("  %-48s %2d/27 (%.1f %%)\n", c.label.c_str(), n.solved, n.percent());
  }
  std::printf("disagreements with the paper's text: %zu (listed in comparison.md)\n",
              find_disagreements(report).size());
  std::printf("wrote %s/comparison.md, comparison.csv, comparison.png, comparison.svg\n",
              out_dir.c_str());
  std::printf("emoreport: run time %s\n", run_time_text(report.run_time_s).c_str());
}

int run(int argc, char** argv) {
  ReportOptions o;
  if (!read_options(argc, argv, o)) return cli::ExitOk;
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(o.out_dir + "/cosim");
  const ReportPlan plan = plan_report(o);
  // Made before the multicore step, so that a missing sbatch refuses the run before its minutes.
  const auto launcher = make_launcher(o.launcher, o.jobs, o.out_dir + "/cosim/slurm", "emoreport");
  const std::string machine = machine_description();
  std::printf("emoreport: %s, seed %llu, %s; output in %s\n", o.quick ? "QUICK" : "full size",
              static_cast<unsigned long long>(o.seed), machine.c_str(), o.out_dir.c_str());

  const std::vector<MulticoreMeasurement> multicore = measure_multicore_columns(o, plan);
  if (!run_cosimulations(o, plan, *launcher)) return cli::ExitFail;

  ComparisonReport report = assemble_report(o, plan, machine, multicore);
  report.run_time_s = seconds_since(start);
  write_report(o.out_dir, report);
  print_summary(o.out_dir, report);
  return states_equal_golden(multicore) ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emoreport", "emoreport --help"}, [&] { return run(argc, argv); });
}
