// SPDX-License-Identifier: Apache-2.0
#include "core/parameter_table.hpp"

#include <stdexcept>
#include <string>

#include "core/byte_order.hpp"

namespace emo {

std::size_t ParameterTable::slot_of(const ParameterTuple& tuple) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::uint32_t v : {tuple.x0, tuple.dx, tuple.y0, tuple.dy, tuple.w})
    h = (h ^ v) * 0x100000001B3ull;
  std::size_t slot = static_cast<std::size_t>(h ^ (h >> 29)) & (Slots - 1);
  // At most a quarter full, so an empty slot always ends the probe.
  while (slots_[slot] != 0 && entries_[slots_[slot] - 1u] != tuple) slot = (slot + 1) & (Slots - 1);
  return slot;
}

std::optional<std::uint16_t> ParameterTable::index_of(const ParameterTuple& tuple) const {
  const std::uint16_t held = slots_[slot_of(tuple)];
  if (held == 0) return std::nullopt;
  return static_cast<std::uint16_t>(held - 1u);
}

std::optional<std::uint16_t> ParameterTable::find_or_add(const ParameterTuple& tuple,
                                                         std::size_t depth) {
  const std::size_t slot = slot_of(tuple);
  if (slots_[slot] != 0) return static_cast<std::uint16_t>(slots_[slot] - 1u);
  if (entries_.size() >= depth || entries_.size() >= MaxTableDepth) return std::nullopt;
  entries_.push_back(tuple);
  slots_[slot] = static_cast<std::uint16_t>(entries_.size());
  return static_cast<std::uint16_t>(entries_.size() - 1);
}

std::uint16_t ParameterTable::add(const ParameterTuple& tuple) {
  const std::optional<std::uint16_t> index = find_or_add(tuple);
  if (!index)
    throw std::length_error("a parameter table holds at most " + std::to_string(MaxTableDepth) +
                            " entries");
  return *index;
}

std::vector<std::uint8_t> ParameterTable::bytes() const {
  std::vector<std::uint8_t> out(entries_.size() * ParameterEntryBytes);
  std::uint8_t* p = out.data();
  for (const ParameterTuple& t : entries_) {
    for (std::uint32_t v : {t.x0, t.dx, t.y0, t.dy, t.w}) {
      le::store_u32(p, v);
      p += 4;
    }
  }
  return out;
}

std::optional<std::vector<std::uint16_t>> index_cycle(const AttentionCycle& cycle,
                                                      ParameterTable& table, std::size_t depth) {
  std::vector<std::uint16_t> indices(cycle.contribution_count());
  ParameterIndexer indexer(table, depth);
  const std::vector<Contribution>& contributions = cycle.contributions();
  for (std::size_t i = 0; i < contributions.size(); ++i) {
    const std::optional<std::uint16_t> index = indexer.index_of(contributions[i]);
    if (!index) return std::nullopt;
    indices[i] = *index;
  }
  return indices;
}

}  // namespace emo
