// SPDX-License-Identifier: Apache-2.0
#include "golden/exp_exhaustive.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "golden/fp_bits.hpp"
#include "golden/fp_ops.hpp"
#include "golden/fp_reference.hpp"

namespace emo::golden {

namespace {

constexpr double AmbiguityMargin = 0x1p-49;

// The correctly rounded binary32 e^x: the host's double exp rounded to binary32 when that rounding
// is unambiguous, else MPFR's.
std::uint32_t reference_exp(std::uint32_t x, Binary32Reference& mpfr, std::uint64_t& mpfr_calls) {
  if (is_nan_bits(x)) return CanonicalNan;
  const double d = std::exp(static_cast<double>(float_of(x)));
  const float low = static_cast<float>(d * (1.0 - AmbiguityMargin));
  const float high = static_cast<float>(d * (1.0 + AmbiguityMargin));
  if (bits_of(low) == bits_of(high)) return bits_of(low);
  ++mpfr_calls;
  return mpfr.exp(x);
}

// An aligned block of this many patterns shares its sign and exponent field, so its inputs are
// one monotone run of binary32 values (or NaNs and an infinity, when the field is all ones).
constexpr std::uint64_t RunLength = 64;

void compare(std::uint32_t x, std::uint32_t expected, ExpExhaustiveResult& out) {
  const std::uint32_t got = fp_exp(x);
  if (got == expected) return;
  if (out.first_mismatches.size() < MaxReportedMismatches) {
    out.first_mismatches.push_back({x, got, expected});
  }
  ++out.mismatches;
}

ExpExhaustiveResult check_slice(std::uint64_t begin, std::uint64_t end) {
  Binary32Reference mpfr;
  ExpExhaustiveResult out;
  std::uint64_t i = begin;
  while (i < end) {
    const std::uint64_t run_end = std::min(end, (i | (RunLength - 1)) + 1);
    const auto first = static_cast<std::uint32_t>(i);
    const auto last = static_cast<std::uint32_t>(run_end - 1);
    // e^x is increasing and rounding is monotone, so the correctly rounded result is monotone
    // in x: where a run's two ends round to the same pattern, so does every input between them
    // (the saturated, underflowed and near-one inputs, most of the 2^32). The model still
    // computes every input.
    const bool finite_run = ((first >> 23) & 0xFFu) != 0xFFu;
    if (finite_run) {
      const std::uint32_t at_first = reference_exp(first, mpfr, out.mpfr_calls);
      if (at_first == reference_exp(last, mpfr, out.mpfr_calls)) {
        for (; i < run_end; ++i) compare(static_cast<std::uint32_t>(i), at_first, out);
        continue;
      }
    }
    for (; i < run_end; ++i) {
      const auto x = static_cast<std::uint32_t>(i);
      compare(x, reference_exp(x, mpfr, out.mpfr_calls), out);
    }
  }
  out.inputs = end - begin;
  return out;
}

}  // namespace

ExpExhaustiveResult check_exp_range(std::uint64_t begin, std::uint64_t end, unsigned threads) {
  threads = std::max(1u, threads);
  // Interleave small chunks so that both threads get the same share of the costly exponents.
  constexpr std::uint64_t Chunk = 1u << 20;
  std::vector<ExpExhaustiveResult> partial(threads);
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      for (std::uint64_t lo = begin + t * Chunk; lo < end; lo += threads * Chunk) {
        ExpExhaustiveResult r = check_slice(lo, std::min(end, lo + Chunk));
        ExpExhaustiveResult& acc = partial[t];
        acc.inputs += r.inputs;
        acc.mismatches += r.mismatches;
        acc.mpfr_calls += r.mpfr_calls;
        for (const auto& m : r.first_mismatches) {
          if (acc.first_mismatches.size() < MaxReportedMismatches)
            acc.first_mismatches.push_back(m);
        }
      }
    });
  }
  for (auto& w : workers) w.join();
  ExpExhaustiveResult total;
  for (const auto& p : partial) {
    total.inputs += p.inputs;
    total.mismatches += p.mismatches;
    total.mpfr_calls += p.mpfr_calls;
    total.first_mismatches.insert(total.first_mismatches.end(), p.first_mismatches.begin(),
                                  p.first_mismatches.end());
  }
  std::sort(total.first_mismatches.begin(), total.first_mismatches.end(),
            [](const ExpMismatch& a, const ExpMismatch& b) { return a.input < b.input; });
  if (total.first_mismatches.size() > MaxReportedMismatches) {
    total.first_mismatches.resize(MaxReportedMismatches);
  }
  return total;
}

}  // namespace emo::golden
