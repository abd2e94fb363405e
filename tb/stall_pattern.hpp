// SPDX-License-Identifier: Apache-2.0
// en_i patterns for testbenches: runs of enabled cycles and stalls of random length.
#pragma once

#include <cstdint>
#include <random>

namespace emo::tb {

class RandomStalls {
 public:
  // Runs of 1..max_run enabled cycles alternate with stalls of 1..max_stall cycles.
  RandomStalls(std::uint64_t seed, int max_run, int max_stall)
      : rng_(seed), run_(1, max_run), stall_(1, max_stall) {}

  bool operator()() {
    if (left_ == 0) {
      enabled_ = !enabled_;
      left_ = enabled_ ? run_(rng_) : stall_(rng_);
    }
    --left_;
    return enabled_;
  }

 private:
  std::mt19937_64 rng_;
  std::uniform_int_distribution<int> run_, stall_;
  bool enabled_ = false;
  int left_ = 0;
};

inline bool always_enabled() { return true; }

}  // namespace emo::tb
