// SPDX-License-Identifier: Apache-2.0
// The RTL's figures that C++ relies on, read from hdl/emo_pkg.sv through Verilator (emo_pkg's
// public parameters, in every model that imports it); verilated/rtl_constants.cpp also checks the
// ground floor's contract (core/beat.hpp) against them at compile time, so that a change to the RTL
// that the C++ side does not follow fails the build, not a run. (The Verilated headers stay in that
// one file: they must not meet SystemC's in the platform's translation units.)
#pragma once

#include <cstdint>

namespace emo::verilated {

// emo_processor's latency from FIFO-in to FIFO-out: the operator's 131 and one register stage in
// each FIFO (docs/design.md §4).
std::uint64_t processor_latency_cycles();
// The same for a beat in the compact form, which first reads its slots' parameter table entries
// (emo_pkg::TableReadLatency).
std::uint64_t compact_processor_latency_cycles();

}  // namespace emo::verilated
