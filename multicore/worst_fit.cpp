// SPDX-License-Identifier: Apache-2.0
#include "multicore/worst_fit.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace emo::multicore {

CorePartition partition_worst_fit(const std::vector<std::uint64_t>& loads, std::size_t cores) {
  if (cores < 1 || cores > std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument("Worst Fit needs 1 to 65535 cores, got " + std::to_string(cores));
  }
  if (loads.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("Worst Fit: too many processes (" + std::to_string(loads.size()) +
                                ")");
  }
  CorePartition partition;
  partition.processes_of_core.resize(cores);
  partition.load_of_core.assign(cores, 0);
  partition.core_of_process.resize(loads.size());
  partition.slot_of_process.resize(loads.size());
  for (auto& list : partition.processes_of_core) list.reserve(loads.size() / cores + 1);
  // A linear scan for the least-loaded core: the paper's machines have 1 to 4 emotion cores,
  // where a scan is cheaper than keeping a heap.
  for (std::size_t p = 0; p < loads.size(); ++p) {
    std::size_t least = 0;
    for (std::size_t c = 1; c < cores; ++c) {
      if (partition.load_of_core[c] < partition.load_of_core[least]) least = c;
    }
    partition.core_of_process[p] = static_cast<std::uint16_t>(least);
    partition.slot_of_process[p] =
        static_cast<std::uint32_t>(partition.processes_of_core[least].size());
    partition.processes_of_core[least].push_back(static_cast<std::uint32_t>(p));
    partition.load_of_core[least] += loads[p];
  }
  return partition;
}

}  // namespace emo::multicore
