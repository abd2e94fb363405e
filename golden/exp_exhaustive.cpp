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

ExpExhaustiveResult check_slice(std::uint64_t begin, std::uint64_t end) {
  Binary32Reference mpfr;
  ExpExhaustiveResult out;
  for (std::uint64_t i = begin; i < end; ++i) {
    const auto x = static_cast<std::uint32_t>(i);
    std::uint32_t expected;
    if (is_nan_bits(x)) {
      expected = CanonicalNan;
    } else {
      const double d = std::exp(static_cast<double>(float_of(x)));
      const float low = static_cast<float>(d * (1.0 - AmbiguityMargin));
      const float high = static_cast<float>(d * (1.0 + AmbiguityMargin));
      if (bits_of(low) == bits_of(high)) {
        expected = bits_of(low);
      } else {
        expected = mpfr.exp(x);
        ++out.mpfr_calls;
      }
    }
    const std::uint32_t got = fp_exp(x);
    if (got != expected) {
      if (out.first_mismatches.size() < MaxReportedMismatches) {
        out.first_mismatches.push_back({x, got, expected});
      }
      ++out.mismatches;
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
