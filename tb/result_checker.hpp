// SPDX-License-Identifier: Apache-2.0
// Checks what host memory received for one attention cycle: each result record is attributed to
// its emotion by the CC's ResultMapper and compared bit for bit with the golden model. The end of
// the data flow: workload -> host -> link -> firmware -> RTL -> here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "host/stream_scheduler.hpp"
#include "tb/scoreboard.hpp"

namespace emo::tb {

class ResultChecker {
 public:
  // `mapper` is the plan's, unconsumed; the golden results are computed here.
  ResultChecker(const AttentionCycle& cycle, host::ResultMapper mapper);
  ResultChecker(const ResultChecker&) = delete;  // the scoreboard calls back into this one
  ResultChecker& operator=(const ResultChecker&) = delete;

  // `count` 8-byte result records (core/result_record.hpp) in the order they arrived.
  void check_records(const std::uint8_t* records, std::size_t count);

  const EmotionScoreboard& scoreboard() const { return board_; }
  // The hardware's es per emotion in input order; 0 where no result was attributed.
  const std::vector<std::uint32_t>& results() const { return results_; }

 private:
  host::ResultMapper mapper_;
  EmotionScoreboard board_;
  std::vector<std::uint32_t> results_;
};

}  // namespace emo::tb
