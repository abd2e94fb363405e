// SPDX-License-Identifier: Apache-2.0
// The processor's input beat: the contract between the host stream scheduler and the RTL
// (hdl/emo_processor.sv), docs/design.md §4-§5. Beat n of a stream feeds lane n mod Lanes of every
// replica; slot r goes to replica r.
#pragma once

#include <array>
#include <cstdint>

#include "core/contribution.hpp"

namespace emo {

inline constexpr int Lanes = 14;
inline constexpr int MaxReplicas = 16;

// Queue q = Lanes r + l holds replica r's lane l.
inline int queue_index(int replica, int lane) { return replica * Lanes + lane; }
// The beat carrying contribution k (from 0) of queue
// q, and one past a queue of `load` contributions' last beat (0 for an empty queue).
inline std::uint64_t queue_beat(int q, std::uint64_t k) {
  return static_cast<std::uint64_t>(q % Lanes) + Lanes * k;
}
inline std::uint64_t queue_end_beat(int q, std::uint64_t load) {
  return load == 0 ? 0 : queue_beat(q, load - 1) + 1;
}

// The first beat at or after `from` that feeds `lane`.
inline std::uint64_t next_beat_of_lane(std::uint64_t from, int lane) {
  return from + (static_cast<std::uint64_t>(lane) + Lanes - from % Lanes) % Lanes;
}

struct Slot {
  bool valid = false;
  bool first = false;
  bool last = false;
  std::uint16_t tag = 0;
  Contribution c;           // in a compact beat only c.a is carried
  std::uint16_t index = 0;  // a compact beat's parameter table entry
};

struct Beat {
  std::array<Slot, MaxReplicas> slots;  // only the first R slots are used
  bool compact = false;                 // the compact form (core/link_stream_layout.hpp)
};

}  // namespace emo
