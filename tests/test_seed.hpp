// SPDX-License-Identifier: Apache-2.0
// The seed of a randomized test: EMOCOSIM_SEED from the environment (decimal or 0x hex), or a fixed
// default, printed with the command that replays the test with it. An EMOCOSIM_SEED that is not a
// number is refused (the test fails naming it), never read as 0.
#pragma once

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

namespace emo::test {

inline constexpr std::uint64_t DefaultSeed = 20261214;

// The seed EMOCOSIM_SEED's text names; throws std::invalid_argument for anything but a whole
// unsigned 64-bit number.
inline std::uint64_t parse_seed(const std::string& text) {
  const bool digits = !text.empty() &&
                      text.find_first_not_of("0123456789abcdefABCDEFxX") == std::string::npos &&
                      text[0] != '-' && text[0] != '+';
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = digits ? std::strtoull(text.c_str(), &end, 0) : 0;
  if (!digits || end == nullptr || *end != '\0' || errno == ERANGE) {
    throw std::invalid_argument("EMOCOSIM_SEED='" + text + "' is not an unsigned 64-bit number");
  }
  return v;
}

inline std::uint64_t test_seed(const std::string& what) {
  std::uint64_t seed = DefaultSeed;
  if (const char* env = std::getenv("EMOCOSIM_SEED")) seed = parse_seed(env);
  std::string replay = "EMOCOSIM_SEED=" + std::to_string(seed);
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    replay += " ctest --test-dir build -R '^" + std::string(info->test_suite_name()) + "\\." +
              info->name() + "$'";
  }
  std::cout << "[seed] " << what << ": " << seed << " (replay: " << replay << ")\n";
  return seed;
}

}  // namespace emo::test
