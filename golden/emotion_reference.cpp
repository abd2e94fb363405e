// SPDX-License-Identifier: Apache-2.0
#include "golden/emotion_reference.hpp"

#include <numeric>

#include "golden/fp_bits.hpp"

namespace emo::golden {

ReferenceColumns reference_columns(const Contribution* contributions, std::size_t count) {
  const auto n = static_cast<Eigen::Index>(count);
  ReferenceColumns k{Eigen::ArrayXd(n), Eigen::ArrayXd(n), Eigen::ArrayXd(n),
                     Eigen::ArrayXd(n), Eigen::ArrayXd(n), Eigen::ArrayXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const Contribution& c = contributions[i];
    k.a[i] = float_of(c.a);
    k.x0[i] = float_of(c.x0);
    k.dx[i] = float_of(c.dx);
    k.y0[i] = float_of(c.y0);
    k.dy[i] = float_of(c.dy);
    k.w[i] = float_of(c.w);
  }
  return k;
}

// Eigen evaluates tanh on doubles with std::tanh element by element (it vectorises tanh for float
// only, and the build asks for no fast math), and the subtractions and products as one IEEE
// operation each: the values of the plain double expression.
Eigen::ArrayXd reference_tanh_params(const ReferenceColumns& k) {
  return (((k.a - k.x0) * k.dx).tanh() - k.y0) * k.dy;
}

Eigen::ArrayXd reference_contributions(const ReferenceColumns& k) {
  return reference_tanh_params(k) * k.w;
}

double reference_emotion(const Contribution* contributions, std::size_t count) {
  const Eigen::ArrayXd c = reference_contributions(reference_columns(contributions, count));
  // In order from 0, as the sum has always been taken: Eigen's sum() would add across vector
  // lanes in another order, which moves the last bits of a double.
  return std::accumulate(c.begin(), c.end(), 0.0);
}

}  // namespace emo::golden
