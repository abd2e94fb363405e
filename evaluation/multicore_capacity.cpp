// SPDX-License-Identifier: Apache-2.0
#include "evaluation/multicore_capacity.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "golden/emotion_model.hpp"
#include "multicore/multicore_processor.hpp"
#include "workload/workload_source.hpp"

namespace emo::evaluation {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

std::vector<MulticoreMeasurement> measure_multicore(
    const std::vector<paper::Scenario>& scenarios, const std::vector<std::size_t>& core_counts,
    const std::vector<multicore::EmotionKernel>& kernels, std::uint64_t seed, unsigned cycles,
    std::uint64_t contributions, bool realtime, void (*progress)(const std::string&)) {
  std::vector<MulticoreMeasurement> out;
  for (const paper::Scenario& scenario : scenarios) {
    // The agent runs before the measurement, never beside it: it would compete for the cores.
    const std::vector<AttentionCycle> all =
        workload::load_workload(workload::WorkloadRequest::from_scenario(
                                    scenario.name(), seed, std::max(1u, cycles), contributions))
            .cycles;
    std::vector<std::vector<std::uint32_t>> golden;
    for (const AttentionCycle& cycle : all) golden.push_back(golden::golden_results(cycle));
    std::string line = scenario.name() + ":";
    for (std::size_t cores : core_counts) {
      for (const multicore::EmotionKernel kernel : kernels) {
        multicore::MulticoreConfig config;
        config.cores = cores;
        config.period_s = scenario.attention_cycle_s();
        config.realtime = realtime;
        config.kernel = kernel;
        const multicore::MulticoreRun run = multicore::run_periodic(config, all);
        MulticoreMeasurement m;
        m.scenario = scenario.name();
        m.cores = cores;
        m.kernel = multicore::kernel_name(kernel);
        m.vector_target = run.vector_target;
        m.seed = seed;
        m.cycles = static_cast<unsigned>(all.size());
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
                       (m.realtime ? ", SCHED_FIFO granted"
                                   : ", normal priority (SCHED_FIFO refused or not asked)");
        // The vector kernel reads compact blackboard regions where a cycle's tuples fit the table.
        if (kernel == multicore::EmotionKernel::Vector) {
          m.setup_note += "; compact blackboard in " + std::to_string(run.compact_cycles()) +
                          " of " + std::to_string(run.cycles.size()) + " cycles";
        }
        char buf[160];
        std::snprintf(buf, sizeof buf, " %zu core%s %s %.1f MOPS (t_e %.2f ms)%s", cores,
                      cores == 1 ? "" : "s",
                      m.vector_target.empty() ? m.kernel.c_str() : m.vector_target.c_str(),
                      m.median_mops, m.median_t_e_s * 1e3,
                      m.states_equal_golden ? "" : " STATES DIFFER");
        line += buf;
        out.push_back(std::move(m));
      }
    }
    if (progress) progress(line);
  }
  return out;
}

std::string multicore_measurements_csv(const std::vector<MulticoreMeasurement>& measurements) {
  std::ostringstream csv;
  csv << "scenario,cores,kernel,vector_target,median_t_e_s,median_mops,min_mops,states_equal_"
         "golden,pinned,realtime,"
         "setup_note,seed,cycles\n";
  for (const auto& m : measurements) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g", m.median_t_e_s, m.median_mops, m.min_mops);
    std::string note = m.setup_note;
    for (char& c : note) c = c == ',' ? ';' : c;  // one field, no quoting needed
    csv << m.scenario << "," << m.cores << "," << m.kernel << "," << m.vector_target << "," << buf
        << "," << m.states_equal_golden << "," << m.pinned << "," << m.realtime << "," << note
        << "," << m.seed << "," << m.cycles << "\n";
  }
  return csv.str();
}

std::vector<MulticoreMeasurement> read_multicore_measurements_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  std::getline(in, line);  // header
  std::vector<MulticoreMeasurement> out;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    // Split on every comma, keeping a trailing empty field (an empty setup note).
    std::vector<std::string> f(1);
    for (char c : line) {
      if (c == ',') f.emplace_back();
      else f.back() += c;
    }
    if (f.size() != 13) {
      throw std::runtime_error(path + ": line " + std::to_string(number) +
                               ": expected 13 fields, found " + std::to_string(f.size()) +
                               " (a file from an older emoreport has no kernel and vector_target, "
                               "or no seed and cycles)");
    }
    MulticoreMeasurement m;
    try {
      m.scenario = f[0];
      m.cores = std::stoul(f[1]);
      m.kernel = f[2];
      m.vector_target = f[3];
      m.median_t_e_s = std::stod(f[4]);
      m.median_mops = std::stod(f[5]);
      m.min_mops = std::stod(f[6]);
      m.states_equal_golden = f[7] == "1";
      m.pinned = f[8] == "1";
      m.realtime = f[9] == "1";
      m.setup_note = f[10];
      m.seed = std::stoull(f[11]);
      m.cycles = static_cast<unsigned>(std::stoul(f[12]));
    } catch (const std::logic_error&) {
      throw std::runtime_error(path + ": line " + std::to_string(number) + ": not a number");
    }
    if (m.kernel != "scalar" && m.kernel != "vector") {
      throw std::runtime_error(path + ": line " + std::to_string(number) + ": kernel '" + m.kernel +
                               "' is neither scalar nor vector");
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace emo::evaluation
