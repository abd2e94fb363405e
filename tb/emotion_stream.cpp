// SPDX-License-Identifier: Apache-2.0
#include "tb/emotion_stream.hpp"

#include <deque>
#include <random>

#include "tb/contribution_classes.hpp"

namespace emo::tb {

EmotionStream build_emotion_stream(const EmotionList& emotions, int replicas,
                                   const StreamShape& shape, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution bubble(shape.bubble_probability);
  std::bernoulli_distribution same_lane(shape.same_lane_probability);
  const int queues = replicas * Lanes;

  EmotionStream out;
  out.placement.resize(emotions.size());
  std::vector<std::deque<std::size_t>> queue(queues);
  int next_queue = 0, previous_queue = 0;
  for (std::size_t e = 0; e < emotions.size(); ++e) {
    const int q = (e > 0 && same_lane(rng)) ? previous_queue : next_queue;
    if (q == next_queue) next_queue = (next_queue + 1) % queues;
    previous_queue = q;
    queue[q].push_back(e);
    out.placement[e] = {q / Lanes, q % Lanes, static_cast<std::uint16_t>(e & 0xFFFFu)};
  }

  struct Active {
    std::size_t emotion = 0;
    std::size_t next = 0;
    bool busy = false;
  };
  std::vector<Active> active(queues);
  std::size_t remaining = emotions.size();
  for (std::size_t n = 0; remaining > 0; ++n) {
    Beat beat;
    const int lane = static_cast<int>(n % Lanes);
    for (int r = 0; r < replicas; ++r) {
      const int q = r * Lanes + lane;
      Active& a = active[q];
      if (!a.busy) {
        if (queue[q].empty()) continue;
        a = {queue[q].front(), 0, true};
        queue[q].pop_front();
      }
      if (bubble(rng)) continue;
      const auto& contributions = emotions[a.emotion];
      Slot& s = beat.slots[r];
      s.valid = true;
      s.first = a.next == 0;
      s.last = a.next + 1 == contributions.size();
      s.tag = out.placement[a.emotion].tag;
      s.c = contributions[a.next++];
      if (s.last) {
        a.busy = false;
        --remaining;
      }
    }
    out.beats.push_back(beat);
  }
  return out;
}

EmotionList random_emotions(std::size_t emotions, std::size_t contributions_each,
                            std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  EmotionList list(emotions);
  for (auto& e : list) {
    e.resize(contributions_each);
    for (auto& c : e) c = random_contribution(rng, {0.0, 0.0});
  }
  return list;
}

}  // namespace emo::tb
