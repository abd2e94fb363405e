// SPDX-License-Identifier: Apache-2.0
#include "host/cycle_plan.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "core/crc32.hpp"
#include "host/link_stream.hpp"

namespace emo::host {

CyclePlan plan_cycle(const AttentionCycle& cycle, int replicas, std::uint32_t sequence,
                     const StreamChoice& choice, const ParameterTable* loaded) {
  if (choice.table_depth < 1 || choice.table_depth > MaxTableDepth)
    throw std::invalid_argument("a table depth must be 1 to " + std::to_string(MaxTableDepth) +
                                ", got " + std::to_string(choice.table_depth));
  Schedule schedule = make_schedule(cycle, replicas);
  ParameterTable table;
  bool load = false;
  std::optional<std::vector<std::uint16_t>> indices;
  std::string fallback;
  if (choice.form == StreamForm::Compact) {
    // The loaded table serves if it holds every tuple of the cycle (it may not grow: that would
    // be a load); else the cycle's own distinct tuples, if they fit.
    if (loaded && loaded->size() <= choice.table_depth) {
      ParameterTable kept = *loaded;
      indices = index_cycle(cycle, kept, kept.size());
      if (indices) table = std::move(kept);
    }
    if (!indices) {
      ParameterTable fresh;
      indices = index_cycle(cycle, fresh, choice.table_depth);
      if (indices) {
        table = std::move(fresh);
        load = true;
      } else {
        fallback = "more than " + std::to_string(choice.table_depth) +
                   " distinct parameter tuples for a table of " +
                   std::to_string(choice.table_depth) + " entries";
      }
    }
  }
  std::vector<std::uint8_t> stream =
      pack_stream(cycle, schedule, sequence, indices ? &*indices : nullptr);
  const std::uint32_t crc = crc32(stream.data(), stream.size());
  ResultMapper results(cycle, schedule);
  const StreamForm form = indices ? StreamForm::Compact : StreamForm::Paper;
  return {sequence,           std::move(schedule),
          std::move(stream),  crc,
          std::move(results), form,
          std::move(table),   load,
          std::move(fallback)};
}

std::array<std::uint32_t, EMO_DESC_WORDS> CyclePlan::descriptor(
    std::size_t emotions, std::uint64_t host_result_base) const {
  std::array<std::uint32_t, EMO_DESC_WORDS> d{};
  d[EMO_DESC_SEQUENCE] = sequence;
  d[EMO_DESC_REPLICAS] = static_cast<std::uint32_t>(schedule.replicas());
  d[EMO_DESC_BEATS] = static_cast<std::uint32_t>(schedule.beat_count());
  d[EMO_DESC_BYTES] = static_cast<std::uint32_t>(stream.size());
  d[EMO_DESC_CRC] = crc;
  d[EMO_DESC_RESULTS] = static_cast<std::uint32_t>(emotions);
  d[EMO_DESC_HOST_LO] = static_cast<std::uint32_t>(host_result_base);
  d[EMO_DESC_HOST_HI] = static_cast<std::uint32_t>(host_result_base >> 32);
  d[EMO_DESC_FORM] = form == StreamForm::Compact ? EMO_STREAM_FORM_COMPACT : EMO_STREAM_FORM_PAPER;
  return d;
}

std::array<std::uint32_t, EMO_TDESC_WORDS> CyclePlan::table_descriptor(
    std::uint32_t address) const {
  const std::vector<std::uint8_t> bytes = table.bytes();
  std::array<std::uint32_t, EMO_TDESC_WORDS> d{};
  d[EMO_TDESC_ENTRIES] = static_cast<std::uint32_t>(table.size());
  d[EMO_TDESC_ADDRESS] = address;
  d[EMO_TDESC_CRC] = crc32(bytes.data(), bytes.size());
  return d;
}

}  // namespace emo::host
