// SPDX-License-Identifier: Apache-2.0
// The paper's second implementation (§4.3) run for real: the emotional processes of each
// attention cycle partitioned over N cores by Worst Fit, one worker thread per core pinned to
// its CPU with sched_setaffinity, at a SCHED_FIFO priority when the system grants one, released
// periodically every attention cycle Ta; each process evaluates its emotion with the bit-exact
// golden model, either the vectorised kernel (golden/vector_kernel.hpp, a block of the core's
// processes across SIMD lanes) or the scalar model one process at a time, equal bit for bit to
// each other and to the RTL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/attention_cycle.hpp"
#include "golden/vector_kernel.hpp"

namespace emo::multicore {

// How each core evaluates its processes' emotions.
enum class EmotionKernel {
  Vector,  // the vectorised kernel, on the target Highway's dispatch picks (or `vector_kernel`)
  Scalar,  // golden::emotion_value, one process after another (as the paper's processes do)
};

// "vector" or "scalar".
const char* kernel_name(EmotionKernel kernel);

struct MulticoreConfig {
  std::size_t cores = 1;
  // The CPU each core's worker is pinned to; empty: the first `cores` CPUs the process may use
  // (wrapping round when there are fewer, which the run then reports as oversubscribed).
  std::vector<int> cpus;
  double period_s = 0.1;  // the attention cycle Ta: cycle k is released at k x period
  bool realtime = true;   // ask SCHED_FIFO for the workers (refusal is reported, not fatal)
  int realtime_priority = 50;
  EmotionKernel kernel = EmotionKernel::Vector;
  // The vector kernel's target; unset (nullptr functions): the one Highway's dispatch picks.
  golden::VectorKernel vector_kernel;
  // The vector kernel reads compact regions (appraisals and parameter-table indices, 5 bytes a
  // contribution; multicore/blackboard.hpp) where the cycle's tuples fit the table; false: full
  // regions (24 bytes a contribution). The scalar model always reads full regions.
  bool compact_blackboard = true;
};

struct CoreCycleTiming {
  double start_s = 0;   // after the release (wake-up latency included)
  double finish_s = 0;  // the core's last emotional state written
  std::uint64_t emotions = 0, contributions = 0;
};

struct CycleTiming {
  double release_s = 0;               // nominal release, from the run's start
  double t_e_s = 0;                   // release to the last core's finish
  double mops = 0;                    // contributions / t_e, millions per second
  bool deadline_met = false;          // t_e <= period (the job finished before the next release)
  bool compact = false;               // the cores read compact regions
  std::size_t parameter_entries = 0;  // the compact regions' table entries (0 when full)
  std::uint64_t emotions = 0, contributions = 0;
  std::vector<CoreCycleTiming> cores;
};

struct CoreSetup {
  int cpu = -1;
  bool pinned = false;
  bool realtime = false;
  std::string note;  // what was asked and what was granted
};

struct MulticoreRun {
  std::vector<CycleTiming> cycles;
  std::vector<std::vector<std::uint32_t>> states;  // per cycle, in emotion order
  std::vector<CoreSetup> cores;
  // Every cycle's Worst Fit and blackboard (regions, and parameter tables when compact), made
  // before the first release.
  double partition_s = 0;
  bool oversubscribed = false;  // more cores than CPUs to pin them to
  std::string vector_target;  // the vector kernel's Highway target ("AVX3", ...); empty for scalar

  // Cycles whose cores read compact regions (the others, of more distinct tuples than the
  // table holds, or run with full regions, read full ones).
  std::size_t compact_cycles() const;
  double median_mops() const;
  double min_mops() const;
  bool all_pinned() const;
  bool all_realtime() const;
};

// Runs every cycle once, cycle k released at k x period after a common start. Throws
// std::invalid_argument for cores < 1 or a non-positive period.
MulticoreRun run_periodic(const MulticoreConfig& config, const std::vector<AttentionCycle>& cycles);

}  // namespace emo::multicore
