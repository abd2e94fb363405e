// SPDX-License-Identifier: Apache-2.0
// The memory the cores share (paper §4.3's blackboard) for one attention cycle: the appraisals
// and parameters the belief processes wrote, the Worst Fit partition of the emotion processes,
// and the emotional states the processes write back.
//
// Each core writes only its own region of states (its processes' results, in the order Worst
// Fit gave them to it), never an array shared with another core: with processes assigned
// alternately, a shared array in emotion order would have two cores writing the same cache
// lines all the time, and that false sharing, not the emotion model, would set the 2-core figure.
//
// In the same way each core reads its own region of appraisals and parameters: the belief
// processes write each emotion's into the region of the core its emotion process went to, in
// that core's Worst Fit order (made here, with the partition, before the cycle's release). A core
// then streams its region; reading its processes out of one array in emotion order, it would pull
// nearly every cache line of the whole cycle, the other core's half included, and memory rather
// than the emotion model would set the figures of the vector kernel (docs/design.md §8).
//
// A region is full (each contribution's six words, 24 bytes) or compact, as the paper's §4.3 has
// it: an emotion process holds its own parameters (the agent's character), so a core's region
// holds per contribution only the appraisal and a u8 index into the cycle's table of distinct
// (x0, dx, y0, dy, w) (5 bytes, 19 entries for an agent cycle), the table built here with the
// regions. A cycle of more distinct tuples than the table holds gets full regions.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/attention_cycle.hpp"
#include "golden/vector_kernel.hpp"
#include "multicore/worst_fit.hpp"

namespace emo::multicore {

enum class RegionForm {
  Full,     // every contribution's six words (what the scalar model reads)
  Compact,  // appraisals and table indices, full when the cycle's tuples overflow the table
};

class CycleBlackboard {
 public:
  // Partitions the cycle's emotion processes over `cores` by Worst Fit on their contributions
  // and fills each core's region in `form`, so that nothing is allocated while the cores run.
  CycleBlackboard(const AttentionCycle& cycle, std::size_t cores,
                  RegionForm form = RegionForm::Full);

  const AttentionCycle& cycle() const { return *cycle_; }
  // Whether the regions are compact (asked for, and the cycle's tuples fit the table).
  bool compact() const { return compact_; }
  // Core c's processes' contributions, emotion k being its k-th process (partition's order);
  // empty when the regions are compact.
  const AttentionCycle& appraisals_of_core(std::size_t core) const {
    return appraisals_of_core_[core];
  }
  // The same, compact (only when compact()): the table is the cycle's, shared by the cores.
  golden::CompactRegion compact_region_of_core(std::size_t core) const;
  // The cycle's distinct tuples (size 0 unless compact()).
  const golden::CompactParameterTable& parameter_table() const { return *table_; }
  const CorePartition& partition() const { return partition_; }
  std::vector<std::uint32_t>& states_of_core(std::size_t core) { return states_of_core_[core]; }
  const std::vector<std::uint32_t>& states_of_core(std::size_t core) const {
    return states_of_core_[core];
  }

  // Every emotion's state in the cycle's emotion order (read by the behaviour processes).
  std::vector<std::uint32_t> states_in_emotion_order() const;

 private:
  const AttentionCycle* cycle_;
  CorePartition partition_;
  std::vector<AttentionCycle> appraisals_of_core_;
  std::vector<std::vector<std::uint32_t>> states_of_core_;
  struct CompactCoreRegion {
    std::vector<std::uint32_t> a;
    std::vector<std::uint8_t> index;
    std::vector<std::uint32_t> begins;
  };
  bool compact_ = false;
  std::unique_ptr<golden::CompactParameterTable> table_;
  std::vector<CompactCoreRegion> compact_of_core_;
  bool fill_compact_regions();
};

}  // namespace emo::multicore
