// SPDX-License-Identifier: Apache-2.0
// How the platform's processor thread paces the Verilated processor.
#pragma once

#include <cstdint>

#include "verilated/rtl_constants.hpp"

namespace emo::cosim {

// Once this many cycles have passed since the last contribution entered, nothing is left in
// flight (the processor's latency in the slower, compact form and its two FIFO handshakes).
inline std::uint64_t processor_idle_cycles() {
  return verilated::compact_processor_latency_cycles() + 2;
}
// Once every input has arrived the processor thread yields to SystemC this often, so that the
// rest of the platform (and a progress bar) sees time pass.
inline constexpr std::uint64_t FreeRunCycles = 4096;

}  // namespace emo::cosim
