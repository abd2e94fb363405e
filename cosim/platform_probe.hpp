// SPDX-License-Identifier: Apache-2.0
// What the platform carries into the processor's waveform dump: the meaning of each probe word
// (verilated::ProbeVector, verilated/sv/emo_processor_probe.sv's probe_i[index]).
// waves/platform.gtkw names the words by these indices; keep the two in step (tests/test_waves.cpp
// reads them back).
#pragma once

#include <cstddef>

#include "verilated/processor_driver.hpp"

namespace emo::cosim {

enum class PlatformProbe : std::size_t {
  AttentionCycle,   // index of the attention cycle in flight
  CycleActive,      // 1 from the cycle's first byte to its answer
  LinkBusy,         // 1 while the downstream wire carries bits
  LinkInFlight,     // bytes sent downstream, not yet arrived
  RxLevel,          // the stream engine's buffer, bytes
  BeatsDelivered,   // beats the stream engine handed to FIFO-in
  ResultsWritten,   // results the result engine wrote to the host
  MboxCmdStatus,    // the command mailbox's Status register
  MboxCmdCommand,   // the command mailbox's command word
  MboxRespStatus,   // the response mailbox's Status register
  MboxRespCommand,  // the response mailbox's command word
  FwState,          // the firmware's state (core/emo_regs.h)
  FwCommand,        // the command the firmware is working on
  Count             // the number of words: verilated::ProbeWords
};

constexpr std::size_t probe_index(PlatformProbe word) { return static_cast<std::size_t>(word); }

static_assert(probe_index(PlatformProbe::Count) == verilated::ProbeWords,
              "every probe word of the processor's dump has a meaning on the platform");

}  // namespace emo::cosim
