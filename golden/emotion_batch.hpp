// The bit-exact emotion model over a whole attention cycle at once, vectorized with Eigen.
//
// Same bits as emotion_model.hpp: Eigen's float array arithmetic is one IEEE-754 binary32
// operation per element (SSE addps/mulps/divps, no contraction: the project builds with
// -ffp-contract=off), exp is the RTL's model element by element, and NaNs are made canonical
// once at the end, which is equivalent to the units' canonicalizing at every step since a NaN
// stays NaN through every later step and a non-NaN result never depends on a NaN's payload.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "golden/emotion_model.hpp"

namespace emo::golden {

// Contributions of consecutive emotions, structure of arrays; emotion e owns contributions
// [offsets[e], offsets[e+1]).
struct ContributionBatch {
  std::vector<std::uint32_t> a, x0, dx, y0, dy, w;
  std::vector<std::size_t> offsets{0};

  std::size_t contributions() const { return a.size(); }
  std::size_t emotions() const { return offsets.size() - 1; }
  void add_emotion(const Contribution* contributions, std::size_t count);
};

// Every contribution's c = w th*(a), as binary32 bit patterns.
std::vector<std::uint32_t> batch_contribution_values(const ContributionBatch& batch);

// Every emotion's s, in order.
std::vector<std::uint32_t> batch_emotion_values(const ContributionBatch& batch);

}  // namespace emo::golden
