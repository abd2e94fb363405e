// SPDX-License-Identifier: Apache-2.0
#include "tb/result_checker.hpp"

#include "core/result_record.hpp"
#include "golden/emotion_batch.hpp"

namespace emo::tb {

ResultChecker::ResultChecker(const AttentionCycle& cycle, host::ResultMapper mapper)
    : mapper_(std::move(mapper)),
      board_(golden::cycle_emotion_values(cycle),
             [this](int replica, std::uint16_t tag) {
               const std::optional<std::uint32_t> e = mapper_.try_resolve(replica, tag);
               return e ? std::optional<std::size_t>(*e) : std::nullopt;
             }),
      results_(cycle.emotion_count(), 0) {}

void ResultChecker::check_records(const std::uint8_t* records, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    const ResultRecord rec = unpack_result(records + i * ResultRecordBytes);
    const std::size_t attributed = board_.arrival_order().size();
    board_.check(rec.replica, rec.tag, rec.es);
    if (board_.arrival_order().size() > attributed)
      results_[board_.arrival_order().back()] = rec.es;
  }
}

}  // namespace emo::tb
