// The RTL's figures the platform model relies on (hdl/emo_pkg.sv), in one place.
#pragma once

#include <cstdint>

#include "core/beat.hpp"

namespace emo::cosim {

// emo_processor's latency from FIFO-in to FIFO-out (emo_pkg::ProcessorLatency); once this many
// cycles have passed since the last contribution entered, nothing is left in flight.
inline constexpr std::uint64_t ProcessorLatencyCycles = 133;
inline constexpr std::uint64_t ProcessorIdleCycles = ProcessorLatencyCycles + 2;
// Once every input has arrived the processor thread yields to SystemC this often, so that the
// rest of the platform (and a progress bar) sees time pass.
inline constexpr std::uint64_t FreeRunCycles = 4096;

}  // namespace emo::cosim
