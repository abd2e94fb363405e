#include "multicore/blackboard.hpp"

namespace emo::multicore {

namespace {
std::vector<std::uint64_t> contribution_loads(const AttentionCycle& cycle) {
  std::vector<std::uint64_t> loads(cycle.emotion_count());
  for (std::size_t e = 0; e < loads.size(); ++e) loads[e] = cycle.contribution_count(e);
  return loads;
}
}  // namespace

CycleBlackboard::CycleBlackboard(const AttentionCycle& cycle, std::size_t cores)
    : cycle_(&cycle),
      partition_(partition_worst_fit(contribution_loads(cycle), cores)),
      appraisals_of_core_(cores),
      states_of_core_(cores) {
  for (std::size_t c = 0; c < cores; ++c) {
    const std::vector<std::uint32_t>& processes = partition_.processes_of_core[c];
    appraisals_of_core_[c].reserve(processes.size(), partition_.load_of_core[c]);
    for (const std::uint32_t e : processes) {
      appraisals_of_core_[c].add_emotion(e, cycle.contributions_of(e), cycle.contribution_count(e));
    }
    states_of_core_[c].assign(processes.size(), 0);
  }
}

std::vector<std::uint32_t> CycleBlackboard::states_in_emotion_order() const {
  std::vector<std::uint32_t> states(cycle_->emotion_count());
  for (std::size_t e = 0; e < states.size(); ++e) {
    states[e] = states_of_core_[partition_.core_of_process[e]][partition_.slot_of_process[e]];
  }
  return states;
}

}  // namespace emo::multicore
