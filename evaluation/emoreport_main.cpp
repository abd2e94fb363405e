// emoreport: the paper's platform comparison (§5, Figs. 18-26) made by measurement. Runs this
// machine's multicore processor on every scenario, co-simulates Stratix III / Ethernet and
// Stratix IV / PCIe (emocosim, two processes at a time), and writes the Markdown and CSV tables
// and the figure.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "core/atomic_file.hpp"
#include "evaluation/comparison_figure.hpp"
#include "evaluation/comparison_table.hpp"
#include "evaluation/cosim_json.hpp"
#include "evaluation/job_pool.hpp"
#include "evaluation/machine_info.hpp"
#include "evaluation/multicore_capacity.hpp"
#include "paper/scenario.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace emo;
using namespace emo::evaluation;

namespace {

struct CosimPlatform {
  std::string key, label, preset;
  paper::PaperPlatform stands_for;
  int replicas;
  // Full-size runs of all 27 scenarios, or of one per complexity applied to its 9. Stratix III
  // behind 10 GbE simulates 11 M processor cycles of 7 replicas for a 2 M cycle (about 150 s
  // here), so all 27 would take it past 20 minutes on its own.
  bool every_scenario;
};

// The paper's two FPGA platforms, at the replica counts the paper synthesized.
const std::vector<CosimPlatform>& cosim_platforms() {
  static const std::vector<CosimPlatform> platforms = {
      {"stratix3-cosim", "Stratix III / 10GbE (co-sim, R=7)", "stratix3-ethernet", paper::PaperPlatform::StratixIII, 7, false},
      {"stratix4-cosim", "Stratix IV / PCIe (co-sim, R=8)", "stratix4-pcie", paper::PaperPlatform::StratixIV, 8, true},
  };
  return platforms;
}

// The scenario of `complexity` whose requirement is nearest the platform's Table 9 capacity:
// where a measured capacity a few percent off the paper's could turn the verdict, so the one
// worth a full-size run (Stratix III: simple/relaxed/2.0's 51, normal/normal/2.0's 33,
// complex/stressed/2.0's 39).
std::size_t representative_scenario(const std::vector<paper::Scenario>& scenarios, paper::Complexity complexity,
                                    paper::PaperPlatform platform) {
  const double capacity = paper::paper_platform(platform).capacity_mops;
  std::size_t best = scenarios.size();
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    if (scenarios[s].complexity != complexity) continue;
    if (best == scenarios.size() ||
        std::abs(scenarios[s].required_mops() - capacity) < std::abs(scenarios[best].required_mops() - capacity)) {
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
  return static_cast<double>(s.contributions_per_cycle()) * slow_link;
}

int run(int argc, char** argv) {
  std::string out_dir = "build/report", emocosim, command_label;
  bool quick = false, reuse = false, no_realtime = false;
  unsigned jobs = 2, multicore_cycles = 0;
  std::uint64_t seed = 1;
  po::options_description opts("emoreport: the platform comparison of the paper's §5, measured. Options");
  cli::add_help(opts);
  opts.add_options()
      ("out", po::value(&out_dir)->default_value(out_dir), "output folder")
      ("quick", po::bool_switch(&quick),
       "co-simulate one scenario per complexity and platform on an eighth-size cycle and apply its throughput to "
       "the other 8; 2 multicore cycles per scenario")
      ("jobs", po::value(&jobs)->default_value(2), "co-simulations at a time (at most 2 on this machine)")
      ("seed", po::value(&seed)->default_value(1), "the agent simulator's seed for every scenario")
      ("multicore-cycles", po::value(&multicore_cycles)->default_value(0), "periodic cycles per scenario (0: 3, quick 2)")
      ("no-realtime", po::bool_switch(&no_realtime), "do not ask SCHED_FIFO for the multicore workers")
      ("emocosim", po::value(&emocosim), "the emocosim binary (default: beside emoreport)")
      ("reuse", po::bool_switch(&reuse), "reuse co-simulation JSON reports already in OUT/cosim")
      ("command", po::value(&command_label), "how the report says it was made (default: this command line)");
  if (!cli::parse(opts, argc, argv)) return cli::ExitOk;
  if (jobs < 1) throw po::error("--jobs must be at least 1");
  if (multicore_cycles == 0) multicore_cycles = quick ? 2 : 3;
  if (emocosim.empty()) emocosim = executable_directory() + "/emocosim";
  if (command_label.empty()) {
    for (int i = 0; i < argc; ++i) command_label += (i ? " " : "") + std::string(argv[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(out_dir + "/cosim");
  const std::vector<paper::Scenario> scenarios = paper::all_scenarios();
  const std::string machine = machine_description();
  std::printf("emoreport: %s, seed %llu, %s; output in %s\n", quick ? "QUICK" : "full size", static_cast<unsigned long long>(seed),
              machine.c_str(), out_dir.c_str());

  // 1. The multicore processor, alone on the machine (the co-simulations come after it).
  const std::vector<std::size_t> core_counts = {1, 2};
  const std::string multicore_csv = out_dir + "/multicore.csv";
  std::vector<MulticoreMeasurement> multicore;
  bool reused_any = false;
  if (reuse && fs::exists(multicore_csv)) {
    std::printf("multicore: reusing %s\n", multicore_csv.c_str());
    multicore = read_multicore_measurements_csv(multicore_csv);
    reused_any = true;
    if (multicore.size() != scenarios.size() * core_counts.size()) {
      throw std::runtime_error(multicore_csv + ": " + std::to_string(multicore.size()) + " rows, expected " +
                               std::to_string(scenarios.size() * core_counts.size()));
    }
  } else {
    std::printf("multicore: %u periodic cycle(s) of each scenario at its Ta on 1 and 2 pinned cores\n",
                multicore_cycles);
    std::fflush(stdout);
    multicore = measure_multicore(scenarios, core_counts, seed, multicore_cycles, 0, !no_realtime, print_line);
    write_text_file(multicore_csv, multicore_measurements_csv(multicore));
  }
  bool multicore_equal = true;
  for (const auto& m : multicore) multicore_equal = multicore_equal && m.states_equal_golden;

  // 2. The co-simulated FPGA platforms.
  struct PointRef {
    std::size_t platform, scenario;
    std::string json;
  };
  std::vector<PointRef> points;
  std::vector<Job> job_list;
  for (std::size_t p = 0; p < cosim_platforms().size(); ++p) {
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      const paper::Scenario& sc = scenarios[s];
      const CosimPlatform& cp = cosim_platforms()[p];
      const bool every = cp.every_scenario && !quick;
      if (!every && s != representative_scenario(scenarios, sc.complexity, cp.stands_for)) continue;
      const std::uint64_t contributions = quick ? sc.contributions_per_cycle() / QuickFraction : 0;
      std::string stem = cp.preset + "_" + sc.name() + (quick ? "_quick" : "");
      for (char& c : stem) c = c == '/' ? '_' : c;
      const std::string json = out_dir + "/cosim/" + stem + ".json";
      points.push_back({p, s, json});
      if (reuse && fs::exists(json)) {
        reused_any = true;
        continue;
      }
      job_list.push_back({cp.preset + " " + sc.name(),
                          {emocosim, "run", "--scenario", sc.name(), "--seed", std::to_string(seed), "--contributions",
                           std::to_string(contributions), "--platform", cp.preset, "--replicas",
                           std::to_string(cp.replicas), "--json", json, "--no-progress"},
                          out_dir + "/cosim/" + stem + ".log", relative_cost(cp, sc)});
    }
  }
  std::printf("co-simulation: %zu run(s) of one %s cycle, %u at a time (%s)\n", job_list.size(),
              quick ? "eighth-size" : "full-size", jobs, emocosim.c_str());
  std::fflush(stdout);
  std::size_t finished = 0;
  const auto results = run_jobs(job_list, jobs, [&](std::size_t i, const JobResult& r) {
    std::printf("  [%zu/%zu] %s: %s in %.1f s\n", ++finished, job_list.size(), r.name.c_str(),
                r.failure.empty() ? (r.exit_status == 0 ? "ok" : ("exit " + std::to_string(r.exit_status)).c_str())
                                  : r.failure.c_str(),
                r.wall_s);
    (void)i;
    std::fflush(stdout);
  });
  bool cosim_ok = true;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].exit_status != 0) {
      std::fprintf(stderr, "emoreport: %s failed (%s); see %s\n", results[i].name.c_str(),
                   results[i].failure.empty() ? ("exit " + std::to_string(results[i].exit_status)).c_str()
                                              : results[i].failure.c_str(),
                   job_list[i].log_path.c_str());
      cosim_ok = false;
    }
  }
  if (!cosim_ok) return cli::ExitFail;

  // 3. The columns.
  ComparisonReport report;
  report.scenarios = scenarios;
  report.machine = machine;
  report.command = command_label;
  if (reused_any) report.provenance = "redrawn with --reuse from measurements an earlier run left in " + out_dir;
  auto paper = [&](paper::PaperPlatform p) { return paper_column(paper::paper_platform(p), scenarios.size()); };
  std::vector<CapacityColumn> cosim_columns;
  for (std::size_t p = 0; p < cosim_platforms().size(); ++p) {
    const CosimPlatform& cp = cosim_platforms()[p];
    CapacityColumn c;
    c.key = cp.key;
    c.label = cp.label;
    c.measured = true;
    c.stands_for = cp.stands_for;
    c.capacity_mops.assign(scenarios.size(), 0);
    c.t_e_s.assign(scenarios.size(), 0);
    c.measured_on.assign(scenarios.size(), "");
    std::map<paper::Complexity, std::pair<CosimPoint, std::string>> by_complexity;
    for (const auto& pr : points) {
      if (pr.platform != p) continue;
      const CosimPoint point = read_cosim_json(pr.json);
      if (!point.ok || point.mismatched != 0) {
        std::fprintf(stderr, "emoreport: %s reports a failure (%s)\n", pr.json.c_str(), point.error.c_str());
        return cli::ExitFail;
      }
      const std::string on = cp.preset + " R=" + std::to_string(cp.replicas) + " " + scenarios[pr.scenario].name() +
                             " seed " + std::to_string(seed) +
                             (quick ? " (" + std::to_string(point.contributions) + " contributions)" : "");
      c.capacity_mops[pr.scenario] = point.mops;
      // A reduced cycle's t_e says nothing against the full cycle's budget.
      c.t_e_s[pr.scenario] = quick ? 0.0 : point.t_e_s;
      c.measured_on[pr.scenario] = on;
      by_complexity[scenarios[pr.scenario].complexity] = {point, on};
    }
    {
      for (std::size_t s = 0; s < scenarios.size(); ++s) {
        if (!c.measured_on[s].empty()) continue;
        const auto& [point, on] = by_complexity.at(scenarios[s].complexity);
        c.capacity_mops[s] = point.mops;
        c.t_e_s[s] = quick ? 0.0 : point.t_e_s;
        c.measured_on[s] = on + " (same complexity, applied)";
      }
    }
    const bool every = cp.every_scenario && !quick;
    c.source = "co-simulated by `emocosim run --scenario S --seed " + std::to_string(seed) + " --platform " + cp.preset +
               " --replicas " + std::to_string(cp.replicas) + "`: one attention cycle (cycle 0" +
               (quick ? ", an eighth of the scenario's Mopc: QUICK" : ", full size") + ") of " +
               (every ? std::string("every scenario")
                      : std::string("one scenario per complexity, the one whose requirement is nearest the paper's ") +
                            std::to_string(static_cast<int>(paper::paper_platform(cp.stands_for).capacity_mops)) +
                            " MOPS, its MOPS applied to the 9 scenarios of that complexity (a link-bound t_e depends on "
                            "the cycle's size, not on its appraisals; the Stratix IV column, run on all 27 in the "
                            "full report, shows how little it varies within a complexity)") +
               "; capacity = contributions / t_e, every result checked bit for bit against the golden model.";
    cosim_columns.push_back(std::move(c));
  }
  std::vector<CapacityColumn> multicore_columns;
  for (std::size_t cores : core_counts) {
    CapacityColumn c;
    c.key = "multicore-" + std::to_string(cores);
    c.label = "this machine, " + std::to_string(cores) + " core" + (cores == 1 ? "" : "s") + " (measured)";
    c.measured = true;
    std::string note;
    for (const auto& m : multicore) {
      if (m.cores != cores) continue;
      c.capacity_mops.push_back(m.median_mops);
      c.t_e_s.push_back(m.median_t_e_s);
      c.measured_on.push_back("emomulticore --scenario " + m.scenario + " --seed " + std::to_string(seed) +
                              " --cycles " + std::to_string(multicore_cycles) + " --cores " + std::to_string(cores));
      note = m.setup_note;
    }
    c.source = "this machine's multicore emotional processor (multicore/): each scenario's first " +
               std::to_string(multicore_cycles) + " agent cycles (seed " + std::to_string(seed) +
               ", full size) released every Ta, Worst Fit over " + std::to_string(cores) +
               " worker(s) (" + note + "); capacity = contributions / t_e, the median over the cycles; "
               "states " + (multicore_equal ? "equal" : "NOT equal") + " to the golden model's bit for bit.";
    multicore_columns.push_back(std::move(c));
  }
  report.columns = {paper(paper::PaperPlatform::SingleCore), paper(paper::PaperPlatform::StratixIII), cosim_columns[0],
                    paper(paper::PaperPlatform::DualCore),   paper(paper::PaperPlatform::QuadCore),   paper(paper::PaperPlatform::StratixIV),
                    cosim_columns[1],                 multicore_columns[0],             multicore_columns[1]};
  report.method.push_back("Multicore: SCHED_FIFO is asked for and used when granted (the note above says which); "
                          "the machine was shared with other work, so its figures are those of a busy 2-core host.");
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.run_time_s = elapsed;

  // 4. The outputs.
  write_text_file(out_dir + "/comparison.md", comparison_markdown(report, "comparison.png"));
  write_text_file(out_dir + "/comparison.csv", comparison_csv(report));
  const std::vector<FigureBar> bars = {
      {"single", "Single (paper)", "#7f7f7f"},        {"stratix3", "S III (paper)", "#2ca02c"},
      {"stratix3-cosim", "S III (co-sim)", "#2ca02c"}, {"dual", "Dual (paper)", "#9467bd"},
      {"quad", "Quad (paper)", "#8c564b"},             {"stratix4", "S IV (paper)", "#1f77b4"},
      {"stratix4-cosim", "S IV (co-sim)", "#1f77b4"},  {"multicore-1", "here, 1 core", "#ff7f0e"},
      {"multicore-2", "here, 2 cores", "#e377c2"}};
  const std::string png = out_dir + "/comparison.png", svg = out_dir + "/comparison.svg";
  const std::string gp = out_dir + "/comparison_figure.gp";
  write_text_file(gp, comparison_figure_gnuplot(report, bars, png + ".tmp", svg + ".tmp"));
  const auto plot = run_jobs({{"gnuplot", {"gnuplot", gp}, out_dir + "/comparison_figure.log"}}, 1);
  if (plot[0].exit_status != 0) {
    std::fprintf(stderr, "emoreport: gnuplot failed; see %s/comparison_figure.log\n", out_dir.c_str());
    return cli::ExitFail;
  }
  fs::rename(png + ".tmp", png);
  fs::rename(svg + ".tmp", svg);

  std::printf("summary (solved of 27, strict rule):\n");
  for (const auto& c : report.columns) {
    const SolvedCount n = report.solved(c);
    std::printf("  %-40s %2d/27 (%.1f %%)\n", c.label.c_str(), n.solved, n.percent());
  }
  std::printf("disagreements with the paper's text: %zu (listed in comparison.md)\n", find_disagreements(report).size());
  std::printf("wrote %s/comparison.md, comparison.csv, comparison.png, comparison.svg\n", out_dir.c_str());
  std::printf("emoreport: run time %s\n", run_time_text(elapsed).c_str());
  return multicore_equal ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emoreport", "emoreport --help"}, [&] { return run(argc, argv); });
}
