// SPDX-License-Identifier: Apache-2.0
// The whole FPGA platform and the CC, wired (docs/design.md §6):
//
//   HostCc --link(downstream)--> Avalon interconnect --> on-chip RAM, mailboxes, stream engine
//                                       ^                 regs, result engine regs, sys regs,
//   NiosCpu (firmware) ----------------/                  stream engine receive window
//   StreamEngine --> ProcessorModel (Verilated emo_processor) --> ResultEngine
//   ResultEngine --link(upstream)--> HostMemory
//
// run_platform() elaborates it, runs every attention cycle, and returns the report. SystemC
// elaborates once per process, so call it at most once per process (tests fork for more).
#pragma once

#include <vector>

#include "core/attention_cycle.hpp"
#include "cosim/platform_config.hpp"

namespace emo::cosim {

PlatformReport run_platform(const PlatformConfig& config,
                            const std::vector<AttentionCycle>& cycles);

}  // namespace emo::cosim
