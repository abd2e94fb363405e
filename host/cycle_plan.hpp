// SPDX-License-Identifier: Apache-2.0
// What the CC prepares for one attention cycle before its first byte leaves: the schedule, the
// link stream and its CRC-32, the command descriptor the firmware reads, and the map that turns a
// result's (replica, tag) back into its emotion (docs/design.md §5, §6). In the compact form also
// the parameter table the stream's indices name, and whether it must be loaded first.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/emo_regs.h"
#include "core/link_stream_layout.hpp"
#include "core/parameter_table.hpp"
#include "host/stream_scheduler.hpp"

namespace emo::host {

// The form the CC is asked to send, and how many table entries it may use (1..MaxTableDepth).
struct StreamChoice {
  StreamForm form = StreamForm::Paper;
  std::size_t table_depth = MaxTableDepth;
};

struct CyclePlan {
  std::uint32_t sequence = 0;
  Schedule schedule;
  std::vector<std::uint8_t> stream;
  std::uint32_t crc = 0;
  ResultMapper results;  // consumed by whoever checks what comes back
  StreamForm form = StreamForm::Paper;
  ParameterTable table;     // what a compact stream's indices name; empty in the paper's form
  bool load_table = false;  // the table is not the one loaded: load it before the run
  std::string fallback;     // why a cycle asked to be compact is packed in the paper's form

  // The RUN1 descriptor (core/emo_regs.h, EMO_DESC_*), results to go to `host_result_base`.
  std::array<std::uint32_t, EMO_DESC_WORDS> descriptor(std::size_t emotions,
                                                       std::uint64_t host_result_base) const;
  // The TBL1 descriptor (EMO_TDESC_*) of `table`, its entries at `address` in on-chip RAM.
  std::array<std::uint32_t, EMO_TDESC_WORDS> table_descriptor(std::uint32_t address) const;
};

// `loaded`: the table the processor holds now, if any; it is kept when it serves the cycle, so a
// table is loaded only when it changes. Throws std::invalid_argument for a replica count outside
// 1..MaxReplicas or a table depth outside 1..MaxTableDepth.
CyclePlan plan_cycle(const AttentionCycle& cycle, int replicas, std::uint32_t sequence,
                     const StreamChoice& choice = {}, const ParameterTable* loaded = nullptr);

}  // namespace emo::host
