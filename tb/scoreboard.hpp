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
// A wrong result as the scoreboard saw it.
struct MismatchRecord {
  std::size_t emotion = 0;  // the emotion it was attributed to
  int replica = 0;
  std::uint16_t tag = 0;
  std::uint32_t es = 0, expected = 0;
  std::size_t arrival = 0;  // its place among the results checked, from 0
  // The clock cycle at which it left the hardware, counted from 0 as a waveform dump counts its
  // rising edges; none when the caller did not say.
  std::optional<std::uint64_t> cycle;
};

// A wrong result explained in a few lines (tb/emotion_replay's replay_explainer: the diagnosis of
// docs/design.md §6, "When a result is wrong").
using MismatchExplainer = std::function<std::vector<std::string>(const MismatchRecord& wrong)>;

class EmotionScoreboard {
 public:
  // How many problems (and wrong results) it keeps; every one is counted.
  static constexpr std::size_t KeptProblems = 10;

  // `expected[e]` is emotion e's golden result; `replica[e]` and `tag[e]` where it was sent.
  // Emotions sharing (replica, tag) (tags wrap at 2^16) are expected in the order they complete:
  // `completion_order` lists every emotion index in that order (in one replica, the order of
  // their last contributions); empty means the listed order.
  EmotionScoreboard(std::vector<std::uint32_t> expected, const std::vector<int>& replica,
                    const std::vector<std::uint16_t>& tag,
                    const std::vector<std::size_t>& completion_order = {});
  // Results attributed by `attribute` (e.g. the scheduler's ResultMapper).
  EmotionScoreboard(std::vector<std::uint32_t> expected, ResultAttribution attribute);

  // The first `count` wrong results get `explain`'s lines under their problem line; every one is
  // still counted. Nothing is called while results match.
  void explain_mismatches(MismatchExplainer explain, std::size_t count = 3) {
    explain_ = std::move(explain);
    explain_count_ = count;
  }

  // One result from the hardware, which left it at clock cycle `cycle` (from 0, as MismatchRecord
  // counts) when the caller knows. Returns false (and records why) if it is unexpected or wrong.
  bool check(int replica, std::uint16_t tag, std::uint32_t es,
             std::optional<std::uint64_t> cycle = std::nullopt);

  std::size_t matched() const { return matched_; }
  std::size_t mismatched() const { return mismatched_; }
  std::size_t unexpected() const { return unexpected_; }
  // Expected emotions not yet seen.
  std::size_t missing() const { return expected_.size() - matched_ - mismatched_; }
  bool all_matched() const { return mismatched_ == 0 && unexpected_ == 0 && missing() == 0; }
  // The first few problems, one line each (a line and its diagnosis's lines below it, when
  // explained), for a report.
  const std::vector<std::string>& problems() const { return problems_; }
  // The first few wrong results (as many as problems() keeps), in arrival order.
  const std::vector<MismatchRecord>& mismatches() const { return mismatch_records_; }
  // The emotion a result was attributed to, in arrival order (for mapping back to ids).
  const std::vector<std::size_t>& arrival_order() const { return arrival_; }

 private:
  void note(std::string problem);

  std::vector<std::uint32_t> expected_;
  ResultAttribution attribute_;
  std::vector<std::size_t> arrival_;
  std::size_t matched_ = 0, mismatched_ = 0, unexpected_ = 0;
  std::vector<std::string> problems_;
  std::vector<MismatchRecord> mismatch_records_;
  std::size_t checked_ = 0;
  MismatchExplainer explain_;
  std::size_t explain_count_ = 0;
};

}  // namespace emo::tb
