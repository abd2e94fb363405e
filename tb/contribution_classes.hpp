// SPDX-License-Identifier: Apache-2.0
// Random contributions for the emotion RTL tests: typical characters and appraisals, and the
// edge parameters the hardware must agree on with the golden model (dx = 0, huge and tiny dx,
// appraisals far from x0 that saturate tanh both ways, subnormal results, NaN and inf).
#pragma once

#include <cstdint>
#include <random>

#include "golden/emotion_model.hpp"

namespace emo::tb {

struct ContributionMix {
  double edge_probability = 0.25;        // a contribution with at least one edge parameter
  double non_finite_probability = 0.02;  // of those, NaN or inf somewhere
};

Contribution random_contribution(std::mt19937_64& rng, const ContributionMix& mix = {});

}  // namespace emo::tb
