// SPDX-License-Identifier: Apache-2.0
// The exp model is correctly rounded on every one of the 2^32 binary32 inputs.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "golden/exp_exhaustive.hpp"

namespace emo {
namespace {

TEST(FpExpExhaustive, ModelEqualsMpfrOnAllInputs) {
  const unsigned threads = std::max(2u, std::thread::hardware_concurrency());
  const auto start = std::chrono::steady_clock::now();
  const golden::ExpExhaustiveResult r = golden::check_exp_range(0, std::uint64_t{1} << 32, threads);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("exp exhaustive: %llu inputs, %llu mismatches, %llu MPFR calls, %u threads, %.1f s\n",
              static_cast<unsigned long long>(r.inputs),
              static_cast<unsigned long long>(r.mismatches),
              static_cast<unsigned long long>(r.mpfr_calls), threads, seconds);
  EXPECT_EQ(r.inputs, std::uint64_t{1} << 32);
  EXPECT_EQ(r.mismatches, 0u);
  for (const auto& m : r.first_mismatches) {
    ADD_FAILURE() << std::hex << "exp(0x" << m.input << "): model 0x" << m.model
                  << ", correctly rounded 0x" << m.reference;
  }
}

}  // namespace
}  // namespace emo
