// SPDX-License-Identifier: Apache-2.0
// The unit of work: one contribution's appraisal and parameters, as binary32 bit patterns
// (docs/design.md §2). Every part of the project speaks it: the agent produces it, traces store
// it, the host streams it, the RTL and the golden model evaluate it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace emo {

struct Contribution {
  std::uint32_t a = 0, x0 = 0, dx = 0, y0 = 0, dy = 0, w = 0;
};

inline bool operator==(const Contribution& l, const Contribution& r) {
  return l.a == r.a && l.x0 == r.x0 && l.dx == r.dx && l.y0 == r.y0 && l.dy == r.dy && l.w == r.w;
}

// The six words in the order every format of this project stores them (trace records, the link
// stream's paper form): a, x0, dx, y0, dy, w.
inline constexpr std::uint32_t Contribution::*ContributionWords[] = {
    &Contribution::a,  &Contribution::x0, &Contribution::dx,
    &Contribution::y0, &Contribution::dy, &Contribution::w};

// An emotion sums 1 to 6 contributions (docs/design.md §2).
inline constexpr std::size_t MaxContributionsPerEmotion = 6;

}  // namespace emo
