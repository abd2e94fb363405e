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
#pragma once

#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "multicore/worst_fit.hpp"

namespace emo::multicore {

class CycleBlackboard {
 public:
  // Partitions the cycle's emotion processes over `cores` by Worst Fit on their contributions
  // and sizes each core's region, so that nothing is allocated while the cores run.
  CycleBlackboard(const AttentionCycle& cycle, std::size_t cores);

  const AttentionCycle& cycle() const { return *cycle_; }
  // Core c's processes' contributions, emotion k being its k-th process (partition's order).
  const AttentionCycle& appraisals_of_core(std::size_t core) const { return appraisals_of_core_[core]; }
  const CorePartition& partition() const { return partition_; }
  std::vector<std::uint32_t>& states_of_core(std::size_t core) { return states_of_core_[core]; }
  const std::vector<std::uint32_t>& states_of_core(std::size_t core) const { return states_of_core_[core]; }

  // Every emotion's state in the cycle's emotion order (read by the behaviour processes).
  std::vector<std::uint32_t> states_in_emotion_order() const;

 private:
  const AttentionCycle* cycle_;
  CorePartition partition_;
  std::vector<AttentionCycle> appraisals_of_core_;
  std::vector<std::vector<std::uint32_t>> states_of_core_;
};

}  // namespace emo::multicore
