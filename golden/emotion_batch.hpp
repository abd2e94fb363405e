// SPDX-License-Identifier: Apache-2.0
// The bit-exact emotion model over many emotions at once, on the vectorised kernel
// (vector_kernel.hpp): each block of contributions is evaluated across SIMD lanes, then every
// emotion's contributions are summed in order from AccumulatorStart, as the accumulator does.
//
// Same bits as emotion_model.hpp on every target: the kernel's lanes give contribution_value's
// bits, and the sums are the host's binary32 additions, made canonical once at the end, which
// equals fp_add's canonicalizing at every step since a NaN stays NaN through every later addition
// and a non-NaN sum never depends on a NaN's payload (docs/design.md §2, "The vectorised
// kernel").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "golden/emotion_model.hpp"
#include "golden/vector_kernel.hpp"

namespace emo::golden {

// Contributions of consecutive emotions, structure of arrays; emotion e owns contributions
// [offsets[e], offsets[e+1]).
struct ContributionBatch {
  std::vector<std::uint32_t> a, x0, dx, y0, dy, w;
  std::vector<std::size_t> offsets{0};

  std::size_t contributions() const { return a.size(); }
  std::size_t emotions() const { return offsets.size() - 1; }
  void add_emotion(const Contribution* contributions, std::size_t count);
  ContributionColumns columns() const {
    return {a.data(), x0.data(), dx.data(), y0.data(), dy.data(), w.data()};
  }
};

// Every contribution's c = w th*(a), as binary32 bit patterns.
std::vector<std::uint32_t> batch_contribution_values(
    const ContributionBatch& batch, const VectorKernel& kernel = dispatched_vector_kernel());

// Every emotion's s, in order.
std::vector<std::uint32_t> batch_emotion_values(
    const ContributionBatch& batch, const VectorKernel& kernel = dispatched_vector_kernel());

// Every emotion's s of a cycle, in order: golden_results on the kernel.
std::vector<std::uint32_t> cycle_emotion_values(
    const AttentionCycle& cycle, const VectorKernel& kernel = dispatched_vector_kernel());
// The same into out[0 .. cycle.emotion_count()).
void cycle_emotion_values(const AttentionCycle& cycle, std::uint32_t* out,
                          const VectorKernel& kernel = dispatched_vector_kernel());

// The s of the cycle's emotions emotions[0 .. count) into out[0 .. count), in that order (the
// multicore processor's core evaluating the processes Worst Fit gave it).
void listed_emotion_values(const AttentionCycle& cycle, const std::uint32_t* emotions,
                           std::size_t count, std::uint32_t* out,
                           const VectorKernel& kernel = dispatched_vector_kernel());

}  // namespace emo::golden
