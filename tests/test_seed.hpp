// The seed of a randomized test: EMOCOSIM_SEED from the environment, or a fixed default, printed
// so that any failure can be replayed.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

namespace emo::test {

inline std::uint64_t test_seed(const std::string& what) {
  std::uint64_t seed = 20261214;
  if (const char* env = std::getenv("EMOCOSIM_SEED")) seed = std::strtoull(env, nullptr, 0);
  std::cout << "[seed] " << what << ": " << seed << " (set EMOCOSIM_SEED to replay another)\n";
  return seed;
}

}  // namespace emo::test
