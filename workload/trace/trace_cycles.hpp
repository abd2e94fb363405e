// SPDX-License-Identifier: Apache-2.0
// Every cycle of a trace file, whichever its form, for the tools that walk a trace from end to end.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/attention_cycle.hpp"
#include "workload/trace/trace_error.hpp"
#include "workload/trace/trace_header.hpp"

namespace emo::workload {

// Calls `visit(index, cycle)` for each cycle of a .bin or .csv trace in order; a binary trace is
// read one cycle at a time, so a trace of full-size cycles never has to fit in memory at once.
// Returns the binary trace's header; a CSV trace has none, so its header says only "1 cycle".
// Throws TraceError as the readers do.
TraceHeader for_each_trace_cycle(
    const std::string& path, ReadOptions options,
    const std::function<void(std::uint32_t index, const AttentionCycle& cycle)>& visit);

}  // namespace emo::workload
