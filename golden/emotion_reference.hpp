// SPDX-License-Identifier: Apache-2.0
// The emotion equations (docs/design.md §2, paper eqs. 2-4) in double precision, on the exact
// values of the binary32 inputs: the mathematics the hardware's binary32 evaluation is measured
// against. Written with Eigen's arrays, whole columns at a time, so that it shares neither library
// nor code with the bit-exact path (Highway, golden/vector_kernel; docs/design.md §2, "The golden
// side").
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "golden/emotion_model.hpp"

namespace emo::golden {

// Contributions as columns, one element each: the exact double value of every binary32 operand.
struct ReferenceColumns {
  Eigen::ArrayXd a, x0, dx, y0, dy, w;
};
ReferenceColumns reference_columns(const Contribution* contributions, std::size_t count);

// eq. 4's th* = (tanh((a - x0) dx) - y0) dy, element by element.
Eigen::ArrayXd reference_tanh_params(const ReferenceColumns& k);
// eq. 3's c = w th*.
Eigen::ArrayXd reference_contributions(const ReferenceColumns& k);
// eq. 2: an emotion's state, the sum of its contributions.
double reference_emotion(const Contribution* contributions, std::size_t count);

}  // namespace emo::golden
