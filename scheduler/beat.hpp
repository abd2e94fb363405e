// The processor's input beat: the contract between the host stream scheduler and the RTL
// (hdl/emo_processor.sv). Beat n of a stream feeds lane n mod Lanes of every replica; slot r
// goes to replica r.
#pragma once

#include <array>
#include <cstdint>

#include "emotion_model.hpp"

namespace emo {

inline constexpr int Lanes = 14;
inline constexpr int MaxReplicas = 16;

// The first beat at or after `from` that feeds `lane`.
inline std::uint64_t next_beat_of_lane(std::uint64_t from, int lane) {
  return from + (static_cast<std::uint64_t>(lane) + Lanes - from % Lanes) % Lanes;
}

struct Slot {
  bool valid = false;
  bool first = false;
  bool last = false;
  std::uint16_t tag = 0;
  Contribution c;
};

struct Beat {
  std::array<Slot, MaxReplicas> slots;  // only the first R slots are used
};

}  // namespace emo
