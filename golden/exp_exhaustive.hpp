// SPDX-License-Identifier: Apache-2.0
// The exhaustive check of the exp model: fp_exp(x) against the correctly rounded e^x for all
// 2^32 binary32 inputs, split over threads.
//
// The reference is the host's double-precision exp (glibc: under 1 ulp of double, i.e. 2^-52
// relative) rounded to binary32. That rounding is right whenever the double lies further than
// 2^-49 relative from a binary32 rounding boundary; only the few inputs closer than that go to
// MPFR. Rounding double to binary32 honours subnormals and overflow, so every class is covered.
// The correctly rounded e^x is monotone in x, so a run of consecutive inputs whose two ends round
// to one pattern all do: the reference is asked only at the ends of such runs (most of the 2^32
// saturate, underflow or round to one), while the model is run on every input.
#pragma once

#include <cstdint>
#include <vector>

namespace emo::golden {

struct ExpMismatch {
  std::uint32_t input, model, reference;
};

struct ExpExhaustiveResult {
  std::uint64_t inputs = 0;
  std::uint64_t mismatches = 0;
  std::uint64_t mpfr_calls = 0;
  std::vector<ExpMismatch> first_mismatches;  // at most MaxReported, lowest inputs first
};

inline constexpr std::size_t MaxReportedMismatches = 16;

// Checks inputs [begin, end) (end exclusive, as 64-bit so that 2^32 can be named) on `threads`
// threads.
ExpExhaustiveResult check_exp_range(std::uint64_t begin, std::uint64_t end, unsigned threads);

}  // namespace emo::golden
