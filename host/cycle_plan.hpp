// What the CC prepares for one attention cycle before its first byte leaves: the schedule, the
// link stream and its CRC-32, the command descriptor the firmware reads, and the map that turns a
// result's (replica, tag) back into its emotion (docs/design.md §5, §6).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/emo_regs.h"
#include "host/stream_scheduler.hpp"

namespace emo::host {

struct CyclePlan {
  std::uint32_t sequence = 0;
  Schedule schedule;
  std::vector<std::uint8_t> stream;
  std::uint32_t crc = 0;
  ResultMapper results;  // consumed by whoever checks what comes back

  // The RUN1 descriptor (core/emo_regs.h, EMO_DESC_*), results to go to `host_result_base`.
  std::array<std::uint32_t, EMO_DESC_WORDS> descriptor(std::size_t emotions, std::uint64_t host_result_base) const;
};

// Throws std::invalid_argument for a replica count outside 1..MaxReplicas.
CyclePlan plan_cycle(const AttentionCycle& cycle, int replicas, std::uint32_t sequence);

}  // namespace emo::host
