#include "golden/emotion_batch.hpp"

#include <Eigen/Core>

#include "golden/fp_bits.hpp"
#include "golden/fp_ops.hpp"

namespace emo::golden {

namespace {

using FloatArray = Eigen::Array<float, Eigen::Dynamic, 1>;
using ConstBits = Eigen::Map<const Eigen::Array<std::uint32_t, Eigen::Dynamic, 1>>;

// Reinterprets bit patterns as floats (same size, same alignment) without copying.
Eigen::Map<const FloatArray> as_floats(const std::vector<std::uint32_t>& bits) {
  static_assert(sizeof(float) == sizeof(std::uint32_t));
  return {reinterpret_cast<const float*>(bits.data()), static_cast<Eigen::Index>(bits.size())};
}

// Work in cache-sized blocks so that the intermediates stay in L1/L2.
constexpr std::size_t Block = 4096;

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

std::vector<std::uint32_t> batch_contribution_values(const ContributionBatch& batch) {
  const std::size_t n = batch.contributions();
  std::vector<std::uint32_t> out(n);
  const auto a = as_floats(batch.a), x0 = as_floats(batch.x0), dx = as_floats(batch.dx);
  const auto y0 = as_floats(batch.y0), dy = as_floats(batch.dy), w = as_floats(batch.w);
  const float clamp = float_of(TanhClampBits);
  FloatArray v(Block), e(Block);
  for (std::size_t start = 0; start < n; start += Block) {
    const auto len = static_cast<Eigen::Index>(std::min(Block, n - start));
    const auto s = static_cast<Eigen::Index>(start);
    v.head(len) = ((a.segment(s, len) - x0.segment(s, len)) * dx.segment(s, len)) * 2.0f;
    // Comparisons with NaN are false, so NaN passes the clamp unchanged, as in the RTL.
    v.head(len) = (v.head(len) > clamp).select(clamp, (v.head(len) < -clamp).select(-clamp, v.head(len)));
    for (Eigen::Index i = 0; i < len; ++i) e[i] = float_of(fp_exp(bits_of(v[i])));
    Eigen::Map<FloatArray> c(reinterpret_cast<float*>(out.data() + start), len);
    c = ((((e.head(len) - 1.0f) / (e.head(len) + 1.0f)) - y0.segment(s, len)) * dy.segment(s, len)) *
        w.segment(s, len);
    for (Eigen::Index i = 0; i < len; ++i) {
      if (is_nan_bits(out[start + i])) out[start + i] = CanonicalNan;
    }
  }
  return out;
}

std::vector<std::uint32_t> batch_emotion_values(const ContributionBatch& batch) {
  const std::vector<std::uint32_t> c = batch_contribution_values(batch);
  std::vector<std::uint32_t> out(batch.emotions());
  for (std::size_t e = 0; e < out.size(); ++e) {
    std::uint32_t sum = AccumulatorStart;
    for (std::size_t i = batch.offsets[e]; i < batch.offsets[e + 1]; ++i) sum = fp_add(sum, c[i]);
    out[e] = sum;
  }
  return out;
}

}  // namespace emo::golden
