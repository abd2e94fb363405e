// SPDX-License-Identifier: Apache-2.0
#include "golden/emotion_batch.hpp"

#include <algorithm>
#include <memory>

#include "golden/fp_bits.hpp"

namespace emo::golden {

namespace {

// Contributions evaluated per kernel call: their records (24 KB gathered) and values stay in L1.
constexpr std::size_t BlockContributions = 1024;

// s = AccumulatorStart + c[0] + c[1] + ..., one binary32 addition at a time, in order.
std::uint32_t sum_in_order(const std::uint32_t* values, std::size_t count) {
  float sum = float_of(AccumulatorStart);
  for (std::size_t i = 0; i < count; ++i) sum += float_of(values[i]);
  return canonical(sum);
}

// An emotion too large for one block (the RTL takes at most six contributions; the model any
// number): its contributions in block-sized pieces, the sum carried from piece to piece.
std::uint32_t long_emotion_value(const Contribution* contributions, std::size_t count,
                                 const VectorKernel& kernel) {
  std::uint32_t values[BlockContributions];
  float sum = float_of(AccumulatorStart);
  for (std::size_t first = 0; first < count; first += BlockContributions) {
    const std::size_t n = std::min(BlockContributions, count - first);
    kernel.contribution_values(contributions + first, n, values);
    for (std::size_t i = 0; i < n; ++i) sum += float_of(values[i]);
  }
  return canonical(sum);
}

// One block's buffers, zeroed once so that the sums' reads past a short emotion see defined words.
struct Block {
  Contribution records[BlockContributions + GatherSlack] = {};
  std::uint32_t values[BlockContributions + GatherSlack] = {};
  std::uint32_t offsets[BlockContributions] = {};
  std::uint32_t counts[BlockContributions] = {};
};

// The sums of a block's `emotions` emotions into out; the kernel's vector sums take the first
// six contributions, so an emotion with more is summed again here, whole.
void block_sums(const Block& block, std::size_t emotions, std::uint32_t* out,
                const VectorKernel& kernel) {
  kernel.emotion_sums(block.values, block.offsets, block.counts, emotions, out);
  for (std::size_t k = 0; k < emotions; ++k) {
    if (block.counts[k] > MaxContributionsPerEmotion) {
      out[k] = sum_in_order(block.values + block.offsets[k], block.counts[k]);
    }
  }
}

// A list whose next emotions are this many consecutive ones skips the gather.
constexpr std::size_t ConsecutiveRunWorthEvaluatingInPlace = 64;

}  // namespace

void ContributionBatch::add_emotion(const Contribution* contributions, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    a.push_back(contributions[i].a);
    x0.push_back(contributions[i].x0);
    dx.push_back(contributions[i].dx);
    y0.push_back(contributions[i].y0);
    dy.push_back(contributions[i].dy);
    w.push_back(contributions[i].w);
  }
  offsets.push_back(a.size());
}

std::vector<std::uint32_t> batch_contribution_values(const ContributionBatch& batch,
                                                     const VectorKernel& kernel) {
  std::vector<std::uint32_t> out(batch.contributions());
  kernel.column_contribution_values(batch.columns(), out.size(), out.data());
  return out;
}

std::vector<std::uint32_t> batch_emotion_values(const ContributionBatch& batch,
                                                const VectorKernel& kernel) {
  const std::vector<std::uint32_t> c = batch_contribution_values(batch, kernel);
  std::vector<std::uint32_t> out(batch.emotions());
  for (std::size_t e = 0; e < out.size(); ++e) {
    out[e] = sum_in_order(c.data() + batch.offsets[e], batch.offsets[e + 1] - batch.offsets[e]);
  }
  return out;
}

namespace {

// Evaluates, in place, the emotions first, first + 1, ... of the cycle while they fit in a block
// (at least one, of at most a block's contributions); returns how many.
std::size_t consecutive_emotion_values(const AttentionCycle& cycle, std::size_t first,
                                       std::size_t count, Block& block, std::uint32_t* out,
                                       const VectorKernel& kernel) {
  const std::vector<std::uint32_t>& begins = cycle.contribution_begins();
  std::size_t taken = 0;
  while (taken < count && taken < BlockContributions &&
         begins[first + taken + 1] - begins[first] <= BlockContributions) {
    block.offsets[taken] = begins[first + taken] - begins[first];
    block.counts[taken] = begins[first + taken + 1] - begins[first + taken];
    ++taken;
  }
  kernel.contribution_values(cycle.contributions().data() + begins[first],
                             begins[first + taken] - begins[first], block.values);
  block_sums(block, taken, out, kernel);
  return taken;
}

}  // namespace

std::vector<std::uint32_t> cycle_emotion_values(const AttentionCycle& cycle,
                                                const VectorKernel& kernel) {
  std::vector<std::uint32_t> out(cycle.emotion_count());
  cycle_emotion_values(cycle, out.data(), kernel);
  return out;
}

void cycle_emotion_values(const AttentionCycle& cycle, std::uint32_t* out,
                          const VectorKernel& kernel) {
  auto block = std::make_unique<Block>();
  const std::size_t count = cycle.emotion_count();
  std::size_t e = 0;
  while (e < count) {
    if (cycle.contribution_count(e) > BlockContributions) {
      out[e] = long_emotion_value(cycle.contributions_of(e), cycle.contribution_count(e), kernel);
      ++e;
      continue;
    }
    e += consecutive_emotion_values(cycle, e, count - e, *block, out + e, kernel);
  }
}

void listed_emotion_values(const AttentionCycle& cycle, const std::uint32_t* emotions,
                           std::size_t count, std::uint32_t* out, const VectorKernel& kernel) {
  auto block = std::make_unique<Block>();
  const EmotionSource source{cycle.contributions().data(), cycle.contribution_begins().data(),
                             cycle.contribution_count()};
  std::size_t next = 0;
  while (next < count) {
    if (cycle.contribution_count(emotions[next]) > BlockContributions) {
      out[next] = long_emotion_value(cycle.contributions_of(emotions[next]),
                                     cycle.contribution_count(emotions[next]), kernel);
      ++next;
      continue;
    }
    // A run of consecutive emotions (one core's whole list, or a long stretch of it) is evaluated
    // where it lies; scattered emotions are gathered into the block first.
    std::size_t run = 1;
    while (next + run < count && run < ConsecutiveRunWorthEvaluatingInPlace &&
           emotions[next + run] == emotions[next] + run) {
      ++run;
    }
    if (run == ConsecutiveRunWorthEvaluatingInPlace) {
      std::size_t length = run;
      while (next + length < count && length < BlockContributions &&
             emotions[next + length] == emotions[next] + length) {
        ++length;
      }
      next += consecutive_emotion_values(cycle, emotions[next], length, *block, out + next, kernel);
      continue;
    }
    const std::size_t taken =
        kernel.gather_emotions(source, emotions + next, count - next, BlockContributions,
                               block->records, block->offsets, block->counts);
    kernel.contribution_values(block->records, block->offsets[taken - 1] + block->counts[taken - 1],
                               block->values);
    block_sums(*block, taken, out + next, kernel);
    next += taken;
  }
}

}  // namespace emo::golden
