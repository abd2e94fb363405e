#include "golden/emotion_batch.hpp"

#include <algorithm>

#include "golden/fp_bits.hpp"

namespace emo::golden {

namespace {

// Contributions evaluated per kernel call: their records (24 KB gathered) and values stay in L1.
// The buffers have room for a whole RTL-sized emotion past the block, so that every emotion can
// be copied and summed as six contributions without a branch on its size.
constexpr std::size_t BlockContributions = 1024;
constexpr std::size_t Slack = MaxContributionsPerEmotion;

// s = AccumulatorStart + c[0] + c[1] + ..., one binary32 addition at a time, in order.
std::uint32_t sum_in_order(const std::uint32_t* values, std::size_t count) {
  float sum = float_of(AccumulatorStart);
  for (std::size_t i = 0; i < count; ++i) sum += float_of(values[i]);
  return canonical(sum);
}

// The same for an emotion of at most six contributions whose values are followed by at least
// 6 - count readable words: the missing terms are -0, which adds exactly nothing (x + -0 = x for
// every x, +0 and NaN included), chosen by masks rather than a loop whose length the branch
// predictor cannot guess (emotion sizes are random from 1 to 6).
std::uint32_t sum_of_up_to_six(const std::uint32_t* values, std::size_t count) {
  float sum = float_of(AccumulatorStart);
  for (std::size_t i = 0; i < MaxContributionsPerEmotion; ++i) {
    const std::uint32_t present = 0u - static_cast<std::uint32_t>(i < count);
    sum += float_of((values[i] & present) | (AccumulatorStart & ~present));
  }
  return canonical(sum);
}

std::uint32_t sum_of(const std::uint32_t* values, std::size_t count) {
  return count <= MaxContributionsPerEmotion ? sum_of_up_to_six(values, count) : sum_in_order(values, count);
}

// An emotion too large for one block (the RTL takes at most six contributions; the model any
// number): its contributions in block-sized pieces, the sum carried from piece to piece.
std::uint32_t long_emotion_value(const Contribution* contributions, std::size_t count, const VectorKernel& kernel) {
  std::uint32_t values[BlockContributions];
  float sum = float_of(AccumulatorStart);
  for (std::size_t first = 0; first < count; first += BlockContributions) {
    const std::size_t n = std::min(BlockContributions, count - first);
    kernel.contribution_values(contributions + first, n, values);
    for (std::size_t i = 0; i < n; ++i) sum += float_of(values[i]);
  }
  return canonical(sum);
}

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

std::vector<std::uint32_t> batch_contribution_values(const ContributionBatch& batch, const VectorKernel& kernel) {
  std::vector<std::uint32_t> out(batch.contributions());
  kernel.column_contribution_values(batch.columns(), out.size(), out.data());
  return out;
}

std::vector<std::uint32_t> batch_emotion_values(const ContributionBatch& batch, const VectorKernel& kernel) {
  const std::vector<std::uint32_t> c = batch_contribution_values(batch, kernel);
  std::vector<std::uint32_t> out(batch.emotions());
  for (std::size_t e = 0; e < out.size(); ++e) {
    out[e] = sum_in_order(c.data() + batch.offsets[e], batch.offsets[e + 1] - batch.offsets[e]);
  }
  return out;
}

std::vector<std::uint32_t> cycle_emotion_values(const AttentionCycle& cycle, const VectorKernel& kernel) {
  std::vector<std::uint32_t> out(cycle.emotion_count());
  std::uint32_t values[BlockContributions + Slack] = {};
  const Contribution* all = cycle.contributions().data();
  const std::vector<std::uint32_t>& begins = cycle.contribution_begins();
  std::size_t e = 0;
  while (e < out.size()) {
    if (cycle.contribution_count(e) > BlockContributions) {
      out[e] = long_emotion_value(cycle.contributions_of(e), cycle.contribution_count(e), kernel);
      ++e;
      continue;
    }
    // The emotions [e, last) are contiguous in the cycle: evaluated in place, no copy.
    std::size_t last = e;
    while (last < out.size() && begins[last + 1] - begins[e] <= BlockContributions) ++last;
    kernel.contribution_values(all + begins[e], begins[last] - begins[e], values);
    for (std::size_t k = e; k < last; ++k) {
      out[k] = sum_of(values + (begins[k] - begins[e]), begins[k + 1] - begins[k]);
    }
    e = last;
  }
  return out;
}

void listed_emotion_values(const AttentionCycle& cycle, const std::uint32_t* emotions, std::size_t count,
                           std::uint32_t* out, const VectorKernel& kernel) {
  Contribution gathered[BlockContributions + Slack];
  std::uint32_t values[BlockContributions + Slack] = {};
  const Contribution* const cycle_end = cycle.contributions().data() + cycle.contribution_count();
  std::size_t next = 0;
  while (next < count) {
    if (cycle.contribution_count(emotions[next]) > BlockContributions) {
      out[next] = long_emotion_value(cycle.contributions_of(emotions[next]),
                                     cycle.contribution_count(emotions[next]), kernel);
      ++next;
      continue;
    }
    // Gather whole emotions into the block while they fit, evaluate it, sum each emotion. An
    // emotion is copied as six contributions (what follows it in the cycle fills the rest, and is
    // overwritten by the next emotion), which needs no branch on its size.
    const std::size_t first = next;
    std::size_t filled = 0;
    while (next < count && filled + cycle.contribution_count(emotions[next]) <= BlockContributions) {
      const Contribution* source = cycle.contributions_of(emotions[next]);
      const std::size_t n = cycle.contribution_count(emotions[next]);
      if (n <= Slack && source + Slack <= cycle_end) {
        std::copy(source, source + Slack, gathered + filled);
      } else {
        std::copy(source, source + n, gathered + filled);
      }
      filled += n;
      ++next;
    }
    kernel.contribution_values(gathered, filled, values);
    std::size_t offset = 0;
    for (std::size_t k = first; k < next; ++k) {
      const std::size_t n = cycle.contribution_count(emotions[k]);
      out[k] = sum_of(values + offset, n);
      offset += n;
    }
  }
}

}  // namespace emo::golden
