// SPDX-License-Identifier: Apache-2.0
#include "golden/fp_reference.hpp"

#include "golden/fp_bits.hpp"

namespace emo::golden {

namespace {
// MPFR's exponent convention is a significand in [1/2, 1): binary32's normal range 2^-126 ..
// 2^127 becomes emin = -125, and subnormals down to 2^-149 need emin = -148.
constexpr mpfr_exp_t Binary32Emin = -148;
constexpr mpfr_exp_t Binary32Emax = 128;
constexpr mpfr_prec_t Binary32Precision = 24;
}  // namespace

Binary32Reference::Binary32Reference() {
  mpfr_set_emin(Binary32Emin);
  mpfr_set_emax(Binary32Emax);
  mpfr_init2(a_, Binary32Precision);
  mpfr_init2(b_, Binary32Precision);
  mpfr_init2(r_, Binary32Precision);
}

Binary32Reference::~Binary32Reference() {
  mpfr_clear(a_);
  mpfr_clear(b_);
  mpfr_clear(r_);
}

std::uint32_t Binary32Reference::finish(int inexact) {
  inexact = mpfr_check_range(r_, inexact, MPFR_RNDN);
  mpfr_subnormalize(r_, inexact, MPFR_RNDN);
  if (mpfr_nan_p(r_)) return CanonicalNan;
  return bits_of(mpfr_get_flt(r_, MPFR_RNDN));
}

std::uint32_t Binary32Reference::binary(BinaryOp op, std::uint32_t a, std::uint32_t b) {
  mpfr_set_flt(a_, float_of(a), MPFR_RNDN);
  mpfr_set_flt(b_, float_of(b), MPFR_RNDN);
  return finish(op(r_, a_, b_, MPFR_RNDN));
}

std::uint32_t Binary32Reference::add(std::uint32_t a, std::uint32_t b) {
  return binary(mpfr_add, a, b);
}
std::uint32_t Binary32Reference::sub(std::uint32_t a, std::uint32_t b) {
  return binary(mpfr_sub, a, b);
}
std::uint32_t Binary32Reference::mul(std::uint32_t a, std::uint32_t b) {
  return binary(mpfr_mul, a, b);
}
std::uint32_t Binary32Reference::div(std::uint32_t a, std::uint32_t b) {
  return binary(mpfr_div, a, b);
}

std::uint32_t Binary32Reference::exp(std::uint32_t a) {
  mpfr_set_flt(a_, float_of(a), MPFR_RNDN);
  return finish(mpfr_exp(r_, a_, MPFR_RNDN));
}

}  // namespace emo::golden
