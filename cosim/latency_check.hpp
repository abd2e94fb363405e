// SPDX-License-Identifier: Apache-2.0
// Measures the RTL's latencies on the Verilated modules themselves before a run, so that every
// report states them and a run whose RTL does not meet the paper's figures fails.
#pragma once

#include <vector>

#include "cosim/platform_config.hpp"

namespace emo::cosim {

// emo_tanh 56, emo_tanh_param 106, emo_contribution 117, emo_operator 131 (paper §4.2.1), and
// emo_processor 133 (131 + FIFO-in + FIFO-out) for `replicas`.
std::vector<LatencyCheck> measure_latencies(int replicas);

}  // namespace emo::cosim
