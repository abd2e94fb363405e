// SPDX-License-Identifier: Apache-2.0
// This machine's multicore emotional processor as columns of the comparison: each scenario's
// agent cycles run periodically on 1, 2, ... pinned cores, their emotions evaluated by the scalar
// golden model and by the vectorised kernel, MOPS = contributions / t_e.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "multicore/multicore_processor.hpp"
#include "paper/scenario.hpp"

namespace emo::evaluation {

struct MulticoreMeasurement {
  std::string scenario;
  std::size_t cores = 0;
  std::string kernel = "scalar";  // multicore::kernel_name: "scalar" or "vector"
  std::string vector_target;  // the vector kernel's Highway target ("AVX3", ...); empty for scalar
  double median_t_e_s = 0;    // over the cycles
  double median_mops = 0;
  double min_mops = 0;
  bool states_equal_golden = false;  // every cycle's states equal emo::golden_results bit for bit
  bool pinned = false, realtime = false;
  std::string setup_note;  // core 0's pinning and priority, as granted
  std::uint64_t seed = 0;  // the agent simulator's, which made the cycles
  unsigned cycles = 0;     // periodic cycles measured
};

// Generates `cycles` closed-loop agent cycles of each scenario (seed, full size unless
// contributions > 0), runs them at the scenario's Ta on each core count with each kernel and
// checks the states. `progress` gets one line per scenario.
std::vector<MulticoreMeasurement> measure_multicore(
    const std::vector<paper::Scenario>& scenarios, const std::vector<std::size_t>& core_counts,
    const std::vector<multicore::EmotionKernel>& kernels, std::uint64_t seed, unsigned cycles,
    std::uint64_t contributions, bool realtime, void (*progress)(const std::string&));

// The measurements as CSV (scenario,cores,kernel,vector_target,median_t_e_s,median_mops,min_mops,
// states_equal_golden,pinned,realtime,setup_note,seed,cycles), so that a report can be redrawn
// without measuring again.
std::string multicore_measurements_csv(const std::vector<MulticoreMeasurement>& measurements);
// Throws std::runtime_error naming the file and line on a malformed row.
std::vector<MulticoreMeasurement> read_multicore_measurements_csv(const std::string& path);

}  // namespace emo::evaluation
