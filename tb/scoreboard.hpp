// SPDX-License-Identifier: Apache-2.0
// Checks emotion results against the golden model by (replica, tag), not by arrival order:
// every emotion must come back exactly once, bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace emo::tb {

// The emotion a result from (replica, tag) stands for, or none if no outstanding emotion was sent
// there; each emotion is handed out at most once.
using ResultAttribution = std::function<std::optional<std::size_t>(int replica, std::uint16_t tag)>;

class EmotionScoreboard {
 public:
  // `expected[e]` is emotion e's golden result; `replica[e]` and `tag[e]` where it was sent.
  // Emotions sharing (replica, tag) (tags wrap at 2^16) are expected in the order they complete:
  // `completion_order` lists every emotion index in that order (in one replica, the order of
  // their last contributions); empty means the listed order.
  EmotionScoreboard(std::vector<std::uint32_t> expected, const std::vector<int>& replica,
                    const std::vector<std::uint16_t>& tag,
                    const std::vector<std::size_t>& completion_order = {});
  // Results attributed by `attribute` (e.g. the scheduler's ResultMapper).
  EmotionScoreboard(std::vector<std::uint32_t> expected, ResultAttribution attribute);

  // One result from the hardware. Returns false (and records why) if it is unexpected or wrong.
  bool check(int replica, std::uint16_t tag, std::uint32_t es);

  std::size_t matched() const { return matched_; }
  std::size_t mismatched() const { return mismatched_; }
  std::size_t unexpected() const { return unexpected_; }
  // Expected emotions not yet seen.
  std::size_t missing() const { return expected_.size() - matched_ - mismatched_; }
  bool all_matched() const { return mismatched_ == 0 && unexpected_ == 0 && missing() == 0; }
  // The first few problems, one line each, for a report.
  const std::vector<std::string>& problems() const { return problems_; }
  // The emotion a result was attributed to, in arrival order (for mapping back to ids).
  const std::vector<std::size_t>& arrival_order() const { return arrival_; }

 private:
  void note(std::string problem);

  std::vector<std::uint32_t> expected_;
  ResultAttribution attribute_;
  std::vector<std::size_t> arrival_;
  std::size_t matched_ = 0, mismatched_ = 0, unexpected_ = 0;
  std::vector<std::string> problems_;
};

}  // namespace emo::tb
