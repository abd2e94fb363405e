// SPDX-License-Identifier: Apache-2.0
#include "workload/trace/trace_cycles.hpp"

#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"

namespace emo::workload {

TraceHeader for_each_trace_cycle(
    const std::string& path, ReadOptions options,
    const std::function<void(std::uint32_t index, const AttentionCycle& cycle)>& visit) {
  if (is_csv_path(path)) {
    const AttentionCycle cycle = read_csv_trace(path, options);
    TraceHeader header;
    header.cycle_count = 1;
    visit(0u, cycle);
    return header;
  }
  BinaryTraceReader reader(path, options);
  AttentionCycle cycle;
  CycleInfo info;
  while (reader.read_cycle(cycle, &info)) visit(info.index, cycle);
  return reader.header();
}

}  // namespace emo::workload
