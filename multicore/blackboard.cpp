#include "multicore/blackboard.hpp"

#include <array>

namespace emo::multicore {

namespace {

// The cycle's distinct (x0, dx, y0, dy, w), found by open addressing in a table four times the
// largest parameter table (a 2 M-contribution cycle asks it millions of times).
class TupleIndexer {
 public:
  explicit TupleIndexer(golden::CompactParameterTable& table) : table_(table) { slots_.fill(0); }
  // The tuple's entry, added if new; -1 when the table is full.
  int index_of(const Contribution& c) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (const std::uint32_t v : {c.x0, c.dx, c.y0, c.dy, c.w}) h = (h ^ v) * 0x100000001B3ull;
    std::size_t slot = static_cast<std::size_t>(h ^ (h >> 29)) & (Slots - 1);
    while (slots_[slot] != 0) {
      const std::size_t i = slots_[slot] - 1u;
      if (table_.x0[i] == c.x0 && table_.dx[i] == c.dx && table_.y0[i] == c.y0 && table_.dy[i] == c.dy &&
          table_.w[i] == c.w) {
        return static_cast<int>(i);
      }
      slot = (slot + 1) & (Slots - 1);
    }
    if (table_.size == golden::CompactTableEntries) return -1;
    const std::size_t i = table_.size++;
    table_.x0[i] = c.x0;
    table_.dx[i] = c.dx;
    table_.y0[i] = c.y0;
    table_.dy[i] = c.dy;
    table_.w[i] = c.w;
    slots_[slot] = static_cast<std::uint16_t>(i + 1);
    return static_cast<int>(i);
  }

 private:
  static constexpr std::size_t Slots = 4 * golden::CompactTableEntries;
  golden::CompactParameterTable& table_;
  std::array<std::uint16_t, Slots> slots_;
};

std::vector<std::uint64_t> contribution_loads(const AttentionCycle& cycle) {
  std::vector<std::uint64_t> loads(cycle.emotion_count());
  for (std::size_t e = 0; e < loads.size(); ++e) loads[e] = cycle.contribution_count(e);
  return loads;
}
bool parameters_differ(const Contribution& l, const Contribution& r) {
  return l.x0 != r.x0 || l.dx != r.dx || l.y0 != r.y0 || l.dy != r.dy || l.w != r.w;
}

}  // namespace

CycleBlackboard::CycleBlackboard(const AttentionCycle& cycle, std::size_t cores, RegionForm form)
    : cycle_(&cycle),
      partition_(partition_worst_fit(contribution_loads(cycle), cores)),
      appraisals_of_core_(cores),
      states_of_core_(cores),
      table_(std::make_unique<golden::CompactParameterTable>()) {
  for (std::size_t c = 0; c < cores; ++c) states_of_core_[c].assign(partition_.processes_of_core[c].size(), 0);
  if (form == RegionForm::Compact && fill_compact_regions()) return;
  for (std::size_t c = 0; c < cores; ++c) {
    const std::vector<std::uint32_t>& processes = partition_.processes_of_core[c];
    appraisals_of_core_[c].reserve(processes.size(), partition_.load_of_core[c]);
    for (const std::uint32_t e : processes) {
      appraisals_of_core_[c].add_emotion(e, cycle.contributions_of(e), cycle.contribution_count(e));
    }
  }
}

bool CycleBlackboard::fill_compact_regions() {
  const std::size_t cores = partition_.processes_of_core.size();
  compact_of_core_.resize(cores);
  TupleIndexer indexer(*table_);
  for (std::size_t c = 0; c < cores; ++c) {
    const std::vector<std::uint32_t>& processes = partition_.processes_of_core[c];
    CompactCoreRegion& region = compact_of_core_[c];
    region.a.resize(partition_.load_of_core[c]);
    region.index.resize(partition_.load_of_core[c]);
    region.begins.resize(processes.size() + 1);
    std::size_t filled = 0;
    // Contributions of one type come in runs (an emotion's structure repeats): the last hit first.
    const Contribution* last = nullptr;
    std::uint8_t last_index = 0;
    for (std::size_t k = 0; k < processes.size(); ++k) {
      region.begins[k] = static_cast<std::uint32_t>(filled);
      const Contribution* from = cycle_->contributions_of(processes[k]);
      const std::size_t n = cycle_->contribution_count(processes[k]);
      for (std::size_t i = 0; i < n; ++i) {
        const Contribution& contribution = from[i];
        if (last == nullptr || parameters_differ(contribution, *last)) {
          const int index = indexer.index_of(contribution);
          if (index < 0) {
            // More distinct tuples than the table holds: full regions instead.
            compact_of_core_.clear();
            *table_ = golden::CompactParameterTable{};
            return false;
          }
          last = &contribution;
          last_index = static_cast<std::uint8_t>(index);
        }
        region.a[filled] = contribution.a;
        region.index[filled] = last_index;
        ++filled;
      }
    }
    region.begins[processes.size()] = static_cast<std::uint32_t>(filled);
  }
  compact_ = true;
  return true;
}

golden::CompactRegion CycleBlackboard::compact_region_of_core(std::size_t core) const {
  const CompactCoreRegion& region = compact_of_core_.at(core);
  return {region.a.data(), region.index.data(), region.begins.data(), region.begins.size() - 1, table_.get()};
}

std::vector<std::uint32_t> CycleBlackboard::states_in_emotion_order() const {
  std::vector<std::uint32_t> states(cycle_->emotion_count());
  for (std::size_t e = 0; e < states.size(); ++e) {
    states[e] = states_of_core_[partition_.core_of_process[e]][partition_.slot_of_process[e]];
  }
  return states;
}

}  // namespace emo::multicore
