#include "core/parameter_table.hpp"

#include <stdexcept>
#include <string>

#include "core/byte_order.hpp"

namespace emo {

std::size_t ParameterTable::TupleHash::operator()(const ParameterTuple& t) const {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::uint32_t v : {t.x0, t.dx, t.y0, t.dy, t.w}) h = (h ^ v) * 0x100000001B3ull;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

ParameterTable::ParameterTable(std::vector<ParameterTuple> entries) {
  for (const ParameterTuple& t : entries) {
    if (index_.count(t)) throw std::invalid_argument("a parameter table holds each tuple once");
    add(t);
  }
}

std::uint16_t ParameterTable::add(const ParameterTuple& tuple) {
  const auto found = index_.find(tuple);
  if (found != index_.end()) return found->second;
  if (entries_.size() >= MaxTableDepth)
    throw std::length_error("a parameter table holds at most " + std::to_string(MaxTableDepth) + " entries");
  const auto index = static_cast<std::uint16_t>(entries_.size());
  entries_.push_back(tuple);
  index_.emplace(tuple, index);
  return index;
}

std::optional<std::uint16_t> ParameterTable::index_of(const ParameterTuple& tuple) const {
  const auto found = index_.find(tuple);
  if (found == index_.end()) return std::nullopt;
  return found->second;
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

std::optional<std::vector<std::uint16_t>> table_indices(const AttentionCycle& cycle, const ParameterTable& table) {
  std::vector<std::uint16_t> indices(cycle.contribution_count());
  // Contributions of one type come in runs (an emotion's structure repeats): remember the last hit.
  std::optional<ParameterTuple> last;
  std::uint16_t last_index = 0;
  const std::vector<Contribution>& contributions = cycle.contributions();
  for (std::size_t i = 0; i < contributions.size(); ++i) {
    const ParameterTuple t = parameters_of(contributions[i]);
    if (!last || t != *last) {
      const auto index = table.index_of(t);
      if (!index) return std::nullopt;
      last = t;
      last_index = *index;
    }
    indices[i] = last_index;
  }
  return indices;
}

std::optional<ParameterTable> distinct_parameters(const AttentionCycle& cycle, std::size_t depth) {
  ParameterTable table;
  std::optional<ParameterTuple> last;
  for (const Contribution& c : cycle.contributions()) {
    const ParameterTuple t = parameters_of(c);
    if (last && t == *last) continue;
    last = t;
    if (table.index_of(t)) continue;
    if (table.size() == depth) return std::nullopt;
    table.add(t);
  }
  return table;
}

}  // namespace emo
