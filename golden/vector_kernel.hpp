// SPDX-License-Identifier: Apache-2.0
// The vectorised emotion kernel (docs/design.md §2, "The vectorised kernel"): the contributions'
// values c = w th*(a) evaluated across SIMD lanes, and the vectorisable correctly rounded binary32
// exp under it, with the same bits as the scalar model (emotion_model.hpp, fp_exp) in every lane,
// for every input.
//
// Compiled once per instruction-set target by Google Highway (on x86: AVX3 = AVX-512, AVX2, SSE4
// and the one-lane SCALAR fallback, which Highway 1.0.3 takes over EMU128 under GCC < 12.3)
// and dispatched at run time to the best one the CPU has; each target can also be called on its
// own, which is how the suite proves every one of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/contribution.hpp"

namespace emo::golden {

// Contributions in structure-of-arrays form: contribution i is (a[i], x0[i], ..., w[i]).
struct ContributionColumns {
  const std::uint32_t *a, *x0, *dx, *y0, *dy, *w;
};

// A cycle's contributions and where each emotion's begin (AttentionCycle's compressed rows).
struct EmotionSource {
  const Contribution* contributions;
  const std::uint32_t* begins;  // emotion e owns contributions [begins[e], begins[e + 1])
  std::size_t contribution_count;
};

// The compact form of a run of emotions (docs/design.md §8, "The compact blackboard"; the paper's
// §4.3: an emotion process holds its own parameters, the agent's character, and reads only the
// appraisals): per contribution its appraisal and an index into a table of the distinct
// (x0, dx, y0, dy, w), which is tiny (19 entries for a generated agent cycle) and stays in L1.
inline constexpr std::size_t CompactTableEntries = 256;  // a u8 index names any of them

// The table as columns: entry i is (x0[i], dx[i], y0[i], dy[i], w[i]). Every column holds all
// CompactTableEntries words (those past `size` zero), so that no u8 index can read outside it.
struct CompactParameterTable {
  alignas(64) std::uint32_t x0[CompactTableEntries] = {};
  alignas(64) std::uint32_t dx[CompactTableEntries] = {};
  alignas(64) std::uint32_t y0[CompactTableEntries] = {};
  alignas(64) std::uint32_t dy[CompactTableEntries] = {};
  alignas(64) std::uint32_t w[CompactTableEntries] = {};
  std::size_t size = 0;  // entries in use
};

// Emotion k owns contributions [begins[k], begins[k + 1]) of `a` and `index` (begins has
// emotion_count + 1 nondecreasing entries); contribution i is
// (a[i], table->x0[index[i]], table->dx[index[i]], ..., table->w[index[i]]).
struct CompactRegion {
  const std::uint32_t* a = nullptr;
  const std::uint8_t* index = nullptr;
  const std::uint32_t* begins = nullptr;
  std::size_t emotion_count = 0;
  const CompactParameterTable* table = nullptr;
};

// The room past `capacity` that gather_emotions' records and emotion_sums' values must have: an
// emotion is copied, and summed, as whole vectors.
inline constexpr std::size_t GatherSlack = 8;

// One target's compiled kernel. Every function accepts any count (a tail shorter than the vector
// is padded, never read past), and `out` may not overlap the input.
struct VectorKernel {
  std::int64_t target = 0;  // Highway's target bit (HWY_AVX3, ...)
  const char* name = "";    // Highway's name of it ("AVX3", "AVX2", "EMU128", ...)
  std::size_t float_lanes = 0;
  // out[i] = fp_exp(in[i]): binary32 bit patterns in and out.
  void (*exp)(const std::uint32_t* in, std::uint32_t* out, std::size_t count) = nullptr;
  // out[i] = contribution_value(in[i]), contributions as the cycle stores them.
  void (*contribution_values)(const Contribution* in, std::size_t count,
                              std::uint32_t* out) = nullptr;
  // The same from columns.
  void (*column_contribution_values)(const ContributionColumns& in, std::size_t count,
                                     std::uint32_t* out) = nullptr;
  // Copies the contributions of emotions[0], emotions[1], ... one after another into `records`
  // while they fit in `capacity` contributions (and at most `capacity` emotions); returns how many
  // emotions it took, with each one's offset in `records` and its count. `records` must hold
  // capacity + GatherSlack contributions.
  std::size_t (*gather_emotions)(const EmotionSource& source, const std::uint32_t* emotions,
                                 std::size_t count, std::size_t capacity, Contribution* records,
                                 std::uint32_t* offsets, std::uint32_t* counts) = nullptr;
  // out[k] = AccumulatorStart + values[offsets[k]] + values[offsets[k] + 1] + ..., over the first
  // min(counts[k], 6) values, in order, canonical; values must be readable up to offsets[k] + 6.
  void (*emotion_sums)(const std::uint32_t* values, const std::uint32_t* offsets,
                       const std::uint32_t* counts, std::size_t emotions,
                       std::uint32_t* out) = nullptr;
  // out[i] = contribution_value of (a[i], the table's entry index[i]), i < count: the parameters
  // gathered from the table across lanes.
  void (*compact_contribution_values)(const std::uint32_t* a, const std::uint8_t* index,
                                      std::size_t count, const CompactParameterTable& table,
                                      std::uint32_t* out) = nullptr;
  // out[k] = emotion_value of the region's emotion k, k < emotion_count, bit for bit (any number
  // of contributions per emotion, none included).
  void (*compact_emotion_values)(const CompactRegion& region, std::uint32_t* out) = nullptr;
};

// The kernel Highway's dynamic dispatch picks on this CPU (the best target it can run).
VectorKernel dispatched_vector_kernel();

// Every compiled target this CPU can run, best first (the last is the portable fallback). Finds
// them by steering Highway's dispatch to each in turn, so it must not run while another thread
// dispatches; the kernels it returns may then be called from any thread.
std::vector<VectorKernel> runnable_vector_kernels();

}  // namespace emo::golden
