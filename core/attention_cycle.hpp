// SPDX-License-Identifier: Apache-2.0
// One attention cycle's emotions: the unit the agent produces, a trace stores, the golden model
// evaluates and the scheduler orders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/contribution.hpp"

namespace emo {

// Emotions in compressed-row form, so a 2 M-contribution cycle is three flat arrays rather than
// half a million small vectors: emotion i owns contributions [begin[i], begin[i+1]).
class AttentionCycle {
 public:
  AttentionCycle() = default;

  std::size_t emotion_count() const { return emotion_ids_.size(); }
  std::size_t contribution_count() const { return contributions_.size(); }

  std::uint64_t emotion_id(std::size_t emotion) const { return emotion_ids_[emotion]; }
  std::size_t contribution_count(std::size_t emotion) const {
    return contribution_begin_[emotion + 1] - contribution_begin_[emotion];
  }
  std::size_t first_contribution(std::size_t emotion) const { return contribution_begin_[emotion]; }
  const Contribution* contributions_of(std::size_t emotion) const {
    return contributions_.data() + contribution_begin_[emotion];
  }

  const std::vector<std::uint64_t>& emotion_ids() const { return emotion_ids_; }
  // emotion_count() + 1 offsets: emotion i owns contributions [begins[i], begins[i+1]).
  const std::vector<std::uint32_t>& contribution_begins() const { return contribution_begin_; }
  const std::vector<Contribution>& contributions() const { return contributions_; }

  void add_emotion(std::uint64_t id, const Contribution* contributions, std::size_t count) {
    emotion_ids_.push_back(id);
    contributions_.insert(contributions_.end(), contributions, contributions + count);
    contribution_begin_.push_back(static_cast<std::uint32_t>(contributions_.size()));
  }
  void add_emotion(std::uint64_t id, const std::vector<Contribution>& contributions) {
    add_emotion(id, contributions.data(), contributions.size());
  }

  void reserve(std::size_t emotions, std::size_t contributions) {
    emotion_ids_.reserve(emotions);
    contribution_begin_.reserve(emotions + 1);
    contributions_.reserve(contributions);
  }
  void clear() {
    emotion_ids_.clear();
    contributions_.clear();
    contribution_begin_.assign(1, 0);
  }
  // Appends every emotion of `other` (used to gather the chunks of a streamed cycle).
  void append(const AttentionCycle& other) {
    for (std::size_t e = 0; e < other.emotion_count(); ++e)
      add_emotion(other.emotion_id(e), other.contributions_of(e), other.contribution_count(e));
  }

  bool operator==(const AttentionCycle& other) const;
  bool operator!=(const AttentionCycle& other) const { return !(*this == other); }

 private:
  std::vector<std::uint64_t> emotion_ids_;
  std::vector<std::uint32_t> contribution_begin_{0};
  std::vector<Contribution> contributions_;
};

inline bool AttentionCycle::operator==(const AttentionCycle& other) const {
  return emotion_ids_ == other.emotion_ids_ && contribution_begin_ == other.contribution_begin_ &&
         contributions_ == other.contributions_;
}

// The first emotion with no contributions or more than MaxContributionsPerEmotion, if any: what
// the RTL's operator and the trace formats cannot take.
inline std::optional<std::size_t> first_misshapen_emotion(const AttentionCycle& cycle) {
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
    const std::size_t n = cycle.contribution_count(e);
    if (n == 0 || n > MaxContributionsPerEmotion) return e;
  }
  return std::nullopt;
}

}  // namespace emo
