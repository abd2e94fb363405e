// SPDX-License-Identifier: Apache-2.0
// Beat streams for the emotion RTL tests: emotions placed on (replica, lane) queues and emitted
// as processor input beats under the scheduler's rule (beat n feeds lane n mod 14; an emotion's
// contributions go to one (replica, lane), each a multiple of 14 beats after the last), shaped
// to stress the accumulator: bubbles inside and between emotions, and long runs on one lane.
// The production scheduler lives in host/; this one is for stimulus, not for speed.
#pragma once

#include <cstdint>
#include <vector>

#include "core/beat.hpp"
#include "golden/emotion_model.hpp"

namespace emo::tb {

struct StreamShape {
  double bubble_probability = 0.0;     // a slot stays empty although its lane has work
  double same_lane_probability = 0.0;  // the next emotion joins the previous one's (replica, lane)
};

struct PlacedEmotion {
  int replica = 0;
  int lane = 0;
  std::uint16_t tag = 0;
};

struct EmotionStream {
  std::vector<Beat> beats;
  std::vector<PlacedEmotion> placement;  // per emotion, in input order
};

using EmotionList = std::vector<std::vector<Contribution>>;

// `emotions` emotions of `contributions_each` typical random contributions (contribution_classes'
// default mix), drawn from `seed`.
EmotionList random_emotions(std::size_t emotions, std::size_t contributions_each,
                            std::uint64_t seed);

EmotionStream build_emotion_stream(const EmotionList& emotions, int replicas,
                                   const StreamShape& shape, std::uint64_t seed);

}  // namespace emo::tb
