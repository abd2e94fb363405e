// SPDX-License-Identifier: Apache-2.0
#include "tb/scoreboard.hpp"

#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <utility>

namespace emo::tb {

EmotionScoreboard::EmotionScoreboard(std::vector<std::uint32_t> expected,
                                     const std::vector<int>& replica,
                                     const std::vector<std::uint16_t>& tag,
                                     const std::vector<std::size_t>& completion_order)
    : expected_(std::move(expected)) {
  auto pending =
      std::make_shared<std::map<std::pair<int, std::uint16_t>, std::deque<std::size_t>>>();
  for (std::size_t i = 0; i < expected_.size(); ++i) {
    const std::size_t e = completion_order.empty() ? i : completion_order[i];
    (*pending)[{replica[e], tag[e]}].push_back(e);
  }
  attribute_ = [pending](int r, std::uint16_t t) -> std::optional<std::size_t> {
    auto it = pending->find({r, t});
    if (it == pending->end() || it->second.empty()) return std::nullopt;
    const std::size_t e = it->second.front();
    it->second.pop_front();
    return e;
  };
  arrival_.reserve(expected_.size());
}

EmotionScoreboard::EmotionScoreboard(std::vector<std::uint32_t> expected,
                                     ResultAttribution attribute)
    : expected_(std::move(expected)), attribute_(std::move(attribute)) {
  arrival_.reserve(expected_.size());
}

void EmotionScoreboard::note(std::string problem) {
  if (problems_.size() < KeptProblems) problems_.push_back(std::move(problem));
}

bool EmotionScoreboard::check(int replica, std::uint16_t tag, std::uint32_t es,
                              std::optional<std::uint64_t> cycle) {
  char line[160];
  const std::size_t arrival = checked_++;
  const std::optional<std::size_t> attributed = attribute_(replica, tag);
  if (!attributed) {
    ++unexpected_;
    std::snprintf(line, sizeof line, "unexpected result: replica %d tag %u es 0x%08X", replica,
                  static_cast<unsigned>(tag), es);
    note(line);
    return false;
  }
  const std::size_t e = *attributed;
  arrival_.push_back(e);
  if (es != expected_[e]) {
    ++mismatched_;
    std::snprintf(line, sizeof line, "emotion %zu (replica %d tag %u): es 0x%08X, golden 0x%08X", e,
                  replica, static_cast<unsigned>(tag), es, expected_[e]);
    const MismatchRecord wrong{e, replica, tag, es, expected_[e], arrival, cycle};
    if (mismatch_records_.size() < KeptProblems) mismatch_records_.push_back(wrong);
    std::string problem = line;
    if (explain_ && mismatched_ <= explain_count_) {
      for (const std::string& l : explain_(wrong)) problem += "\n" + l;
    }
    note(std::move(problem));
    return false;
  }
  ++matched_;
  return true;
}

}  // namespace emo::tb
