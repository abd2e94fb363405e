// SPDX-License-Identifier: Apache-2.0
// Worst Fit partitioning of the emotion processes over the cores (paper §4.3): each process, in
// the order it was registered, goes to the core that is least loaded so far.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace emo::multicore {

struct CorePartition {
  // processes_of_core[c]: the processes core c runs, in the order they were assigned to it.
  std::vector<std::vector<std::uint32_t>> processes_of_core;
  // load_of_core[c]: the sum of its processes' loads.
  std::vector<std::uint64_t> load_of_core;
  // core_of_process[p] and slot_of_process[p]: where process p went and its place in that
  // core's list (which is also where its result sits in that core's region of the blackboard).
  std::vector<std::uint16_t> core_of_process;
  std::vector<std::uint32_t> slot_of_process;

  std::size_t cores() const { return processes_of_core.size(); }
};

// Processes are taken in index order (registration order, as the agent's agenda built them,
// not sorted by load: the paper's WF "assigns the process to the less loaded core"); ties go to
// the lowest-numbered core, so the partition is a pure function of the loads. With loads of
// 1 to 6 contributions the cores end at most one process's load apart.
// Throws std::invalid_argument for cores < 1 or more cores than a core index can hold.
CorePartition partition_worst_fit(const std::vector<std::uint64_t>& loads, std::size_t cores);

}  // namespace emo::multicore
