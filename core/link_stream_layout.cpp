// SPDX-License-Identifier: Apache-2.0
#include "core/link_stream_layout.hpp"

#include <algorithm>

namespace emo {

std::uint64_t beats_of_queue_table(const std::vector<QueueEntry>& queues) {
  std::uint64_t beats = 0;
  for (std::size_t q = 0; q < queues.size(); ++q)
    beats = std::max(beats, queue_end_beat(static_cast<int>(q), queues[q].contributions));
  return beats;
}

}  // namespace emo
