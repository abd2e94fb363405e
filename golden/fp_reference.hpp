// SPDX-License-Identifier: Apache-2.0
// Correctly rounded binary32 reference on MPFR: 24-bit precision, binary32 exponent range,
// subnormalized, so that results are what an IEEE-754 binary32 unit must return. NaN results are
// the canonical pattern. The constructor sets MPFR's exponent range, which Debian's MPFR keeps per
// thread: use one instance per thread.
#pragma once

#include <mpfr.h>
#include <cstdint>

namespace emo::golden {

class Binary32Reference {
 public:
  Binary32Reference();
  ~Binary32Reference();
  Binary32Reference(const Binary32Reference&) = delete;
  Binary32Reference& operator=(const Binary32Reference&) = delete;

  std::uint32_t add(std::uint32_t a, std::uint32_t b);
  std::uint32_t sub(std::uint32_t a, std::uint32_t b);
  std::uint32_t mul(std::uint32_t a, std::uint32_t b);
  std::uint32_t div(std::uint32_t a, std::uint32_t b);
  std::uint32_t exp(std::uint32_t a);

 private:
  using BinaryOp = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);
  std::uint32_t binary(BinaryOp op, std::uint32_t a, std::uint32_t b);
  std::uint32_t finish(int inexact);

  mpfr_t a_, b_, r_;
};

}  // namespace emo::golden
