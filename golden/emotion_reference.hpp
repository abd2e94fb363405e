// SPDX-License-Identifier: Apache-2.0
// The emotion equations (docs/design.md §2, paper eqs. 2-4) in double precision, on the exact
// values of the binary32 inputs: the mathematics the hardware's binary32 evaluation is measured
// against.
#pragma once

#include <cstddef>

#include "golden/emotion_model.hpp"

namespace emo::golden {

double reference_tanh_param(const Contribution& c);
double reference_contribution(const Contribution& c);
double reference_emotion(const Contribution* contributions, std::size_t count);

}  // namespace emo::golden
