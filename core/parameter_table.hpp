// The parameter table of the compact stream (docs/design.md §6, "The compact stream"): the
// distinct (x0, dx, y0, dy, w) of the contributions the CC sends, each a contribution type of the
// agent's character. The CC loads it into the processor's table (hdl/emo_param_table) through the
// firmware's LOAD_TABLE command, and a compact beat names an entry by its index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/contribution.hpp"

namespace emo {

struct ParameterTuple {
  std::uint32_t x0 = 0, dx = 0, y0 = 0, dy = 0, w = 0;
};

inline bool operator==(const ParameterTuple& l, const ParameterTuple& r) {
  return l.x0 == r.x0 && l.dx == r.dx && l.y0 == r.y0 && l.dy == r.dy && l.w == r.w;
}
inline bool operator!=(const ParameterTuple& l, const ParameterTuple& r) { return !(l == r); }

inline ParameterTuple parameters_of(const Contribution& c) { return {c.x0, c.dx, c.y0, c.dy, c.w}; }

// An entry's bytes in a table load: x0, dx, y0, dy, w as u32 little-endian.
inline constexpr std::size_t ParameterEntryBytes = 20;
// The processor's table as built (hdl/emo_pkg.sv's DefaultTableDepth, checked at compile time in
// verilated/rtl_constants.cpp), and the bytes of an index in a compact slot.
inline constexpr std::size_t MaxTableDepth = 256;
inline constexpr std::size_t TableIndexBytes = 1;
static_assert(MaxTableDepth <= (std::size_t{1} << (8 * TableIndexBytes)), "an index must fit its bytes");

class ParameterTable {
 public:
  ParameterTable() = default;
  explicit ParameterTable(std::vector<ParameterTuple> entries);

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const std::vector<ParameterTuple>& entries() const { return entries_; }
  std::optional<std::uint16_t> index_of(const ParameterTuple& tuple) const;
  // The load's bytes: every entry in index order, ParameterEntryBytes each.
  std::vector<std::uint8_t> bytes() const;

  // Appends `tuple` if it is new; returns its index.
  std::uint16_t add(const ParameterTuple& tuple);

  friend bool operator==(const ParameterTable& l, const ParameterTable& r) { return l.entries_ == r.entries_; }

 private:
  struct TupleHash {
    std::size_t operator()(const ParameterTuple& t) const;
  };
  std::vector<ParameterTuple> entries_;
  std::unordered_map<ParameterTuple, std::uint16_t, TupleHash> index_;
};

// Every contribution's table index, in the cycle's contribution order, when `table` holds every
// tuple of the cycle; nullopt otherwise.
std::optional<std::vector<std::uint16_t>> table_indices(const AttentionCycle& cycle, const ParameterTable& table);

// The cycle's distinct tuples in the order they first appear, or nullopt when there are more than
// `depth`.
std::optional<ParameterTable> distinct_parameters(const AttentionCycle& cycle, std::size_t depth);

}  // namespace emo
