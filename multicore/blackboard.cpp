// SPDX-License-Identifier: Apache-2.0
#include "multicore/blackboard.hpp"

#include <optional>

#include "core/parameter_table.hpp"

namespace emo::multicore {

namespace {

std::vector<std::uint64_t> contribution_loads(const AttentionCycle& cycle) {
  std::vector<std::uint64_t> loads(cycle.emotion_count());
  for (std::size_t e = 0; e < loads.size(); ++e) loads[e] = cycle.contribution_count(e);
  return loads;
}

}  // namespace

CycleBlackboard::CycleBlackboard(const AttentionCycle& cycle, std::size_t cores, RegionForm form)
    : cycle_(&cycle),
      partition_(partition_worst_fit(contribution_loads(cycle), cores)),
      appraisals_of_core_(cores),
      states_of_core_(cores),
      table_(std::make_unique<golden::CompactParameterTable>()) {
  for (std::size_t c = 0; c < cores; ++c)
    states_of_core_[c].assign(partition_.processes_of_core[c].size(), 0);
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
  static_assert(golden::CompactTableEntries == MaxTableDepth,
                "the kernel's table is the CC's parameter table");
  const std::size_t cores = partition_.processes_of_core.size();
  compact_of_core_.resize(cores);
  ParameterTable table;
  ParameterIndexer indexer(table, golden::CompactTableEntries);
  for (std::size_t c = 0; c < cores; ++c) {
    const std::vector<std::uint32_t>& processes = partition_.processes_of_core[c];
    CompactCoreRegion& region = compact_of_core_[c];
    region.a.resize(partition_.load_of_core[c]);
    region.index.resize(partition_.load_of_core[c]);
    region.begins.resize(processes.size() + 1);
    std::size_t filled = 0;
    for (std::size_t k = 0; k < processes.size(); ++k) {
      region.begins[k] = static_cast<std::uint32_t>(filled);
      const Contribution* from = cycle_->contributions_of(processes[k]);
      const std::size_t n = cycle_->contribution_count(processes[k]);
      for (std::size_t i = 0; i < n; ++i) {
        const std::optional<std::uint16_t> index = indexer.index_of(from[i]);
        if (!index) {
          // More distinct tuples than the table holds: full regions instead.
          compact_of_core_.clear();
          return false;
        }
        region.a[filled] = from[i].a;
        region.index[filled] = static_cast<std::uint8_t>(*index);
        ++filled;
      }
    }
    region.begins[processes.size()] = static_cast<std::uint32_t>(filled);
  }
  // The kernel reads the table as columns.
  for (const ParameterTuple& t : table.entries()) {
    const std::size_t i = table_->size++;
    table_->x0[i] = t.x0;
    table_->dx[i] = t.dx;
    table_->y0[i] = t.y0;
    table_->dy[i] = t.dy;
    table_->w[i] = t.w;
  }
  compact_ = true;
  return true;
}

golden::CompactRegion CycleBlackboard::compact_region_of_core(std::size_t core) const {
  const CompactCoreRegion& region = compact_of_core_.at(core);
  return {region.a.data(), region.index.data(), region.begins.data(), region.begins.size() - 1,
          table_.get()};
}

std::vector<std::uint32_t> CycleBlackboard::states_in_emotion_order() const {
  std::vector<std::uint32_t> states(cycle_->emotion_count());
  for (std::size_t e = 0; e < states.size(); ++e) {
    states[e] = states_of_core_[partition_.core_of_process[e]][partition_.slot_of_process[e]];
  }
  return states;
}

}  // namespace emo::multicore
