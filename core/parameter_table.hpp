// SPDX-License-Identifier: Apache-2.0
// The parameter table of the compact stream (docs/design.md §6, "The compact stream"): the
// distinct (x0, dx, y0, dy, w) of the contributions the CC sends, each a contribution type of the
// agent's character. The CC loads it into the processor's table (hdl/emo_param_table) through the
// firmware's LOAD_TABLE command, and a compact beat names an entry by its index.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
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
static_assert(MaxTableDepth <= (std::size_t{1} << (8 * TableIndexBytes)),
              "an index must fit its bytes");

// Looked up by open addressing in a fixed array four times the largest table: the CC and the
// multicore blackboard ask it for every contribution of a cycle, millions of times.
class ParameterTable {
 public:
  ParameterTable() { slots_.fill(0); }

  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const std::vector<ParameterTuple>& entries() const { return entries_; }
  std::optional<std::uint16_t> index_of(const ParameterTuple& tuple) const;
  // The load's bytes: every entry in index order, ParameterEntryBytes each.
  std::vector<std::uint8_t> bytes() const;

  // The tuple's index, appended if it is new and the table has fewer than `depth` entries;
  // nullopt when it is new and the table is full.
  std::optional<std::uint16_t> find_or_add(const ParameterTuple& tuple,
                                           std::size_t depth = MaxTableDepth);
  // The same; throws std::length_error when the table is full.
  std::uint16_t add(const ParameterTuple& tuple);

  friend bool operator==(const ParameterTable& l, const ParameterTable& r) {
    return l.entries_ == r.entries_;
  }

 private:
  static constexpr std::size_t Slots = 4 * MaxTableDepth;
  // The slot that holds the tuple, or the empty one where it would go.
  std::size_t slot_of(const ParameterTuple& tuple) const;

  std::vector<ParameterTuple> entries_;
  std::array<std::uint16_t, Slots> slots_;  // 0: empty; else the entry's index + 1
};

// Indexes contributions one after another into `table`, appending new tuples while it has fewer
// than `depth` entries. The last tuple is remembered: contributions of one type come in runs (an
// emotion's structure repeats), so most contributions cost a comparison, not a lookup.
class ParameterIndexer {
 public:
  ParameterIndexer(ParameterTable& table, std::size_t depth) : table_(table), depth_(depth) {}
  // nullopt: the contribution's tuple is new and the table full.
  std::optional<std::uint16_t> index_of(const Contribution& c) {
    const ParameterTuple tuple = parameters_of(c);
    if (!has_last_ || tuple != last_) {
      const std::optional<std::uint16_t> index = table_.find_or_add(tuple, depth_);
      if (!index) return std::nullopt;
      has_last_ = true;
      last_ = tuple;
      last_index_ = *index;
    }
    return last_index_;
  }

 private:
  ParameterTable& table_;
  std::size_t depth_;
  bool has_last_ = false;
  ParameterTuple last_;
  std::uint16_t last_index_ = 0;
};

// Every contribution's index into `table`, in the cycle's contribution order, appending the
// cycle's new tuples while the table has fewer than `depth` entries (a table of `depth` equal to
// its size only serves, it does not grow); nullopt, the table partly grown, when they do not fit.
std::optional<std::vector<std::uint16_t>> index_cycle(const AttentionCycle& cycle,
                                                      ParameterTable& table, std::size_t depth);

}  // namespace emo
