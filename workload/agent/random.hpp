// SPDX-License-Identifier: Apache-2.0
// The simulator's only source of randomness: xoshiro256** seeded through splitmix64, written
// out here (not std::uniform_*_distribution, whose output the standard leaves to the library) so
// the same seed gives the same trace bytes with any compiler and library.
#pragma once

#include <cstdint>

namespace emo::workload {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) {
    for (std::uint64_t& s : state_) {
      seed += 0x9e3779b97f4a7c15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      s = z ^ (z >> 31);
    }
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) on a 2^-24 grid: exact in binary32.
  float unit() { return static_cast<float>(next() >> 40) * 0x1p-24f; }
  // Uniform in [-1, 1).
  float symmetric() { return unit() * 2.0f - 1.0f; }
  // Uniform integer in [0, n).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * n) >> 32);
  }
  bool chance(float p) { return unit() < p; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace emo::workload
