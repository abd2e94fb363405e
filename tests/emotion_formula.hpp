// SPDX-License-Identifier: Apache-2.0
// The emotion equations of docs/design.md §2 (eqs. 2-4) in double precision, written from the
// document and deliberately not from golden/ (golden/emotion_reference is the project's own copy of
// the same mathematics, so a slip shared by it and the model would go unseen), and a bound on how
// far a binary32 evaluation in the document's order of operations (steps A-J, each correctly
// rounded to nearest) can lie from them.
//
// The formula is written with Eigen's arrays, a sweep's contributions as columns (docs/design.md
// §2, "The golden side"): a library neither the bit-exact model nor its kernel uses.
//
// The bound is a running error analysis over the magnitudes of the exact values only, so it does
// not replay the binary32 sequence it bounds. It is what the golden model is held to wherever the
// fixed figures quoted in the documentation (3.3e-7 for th*, 1.1e-6 for an emotion) are not bounds.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "core/contribution.hpp"

namespace emo::test {

// The formula as the document writes it, and slips a model and its reference could share.
enum class Formula {
  Correct,
  DividesByDx,         // th((a - x0) / dx)
  SwapsY0AndDy,        // (th - dy) y0
  ScalesBeforeShift,   // th dy - y0
  OmitsW,              // c = th*
  HalvesTanhArgument,  // e^u for e^(2u): th(u / 2)
  NegatesAppraisal,    // th((x0 - a) dx)
};

inline const char* formula_name(Formula f) {
  switch (f) {
    case Formula::Correct:
      return "the formula";
    case Formula::DividesByDx:
      return "(a - x0) / dx";
    case Formula::SwapsY0AndDy:
      return "y0 and dy swapped";
    case Formula::ScalesBeforeShift:
      return "th dy - y0";
    case Formula::OmitsW:
      return "no weight";
    case Formula::HalvesTanhArgument:
      return "e^u instead of e^(2u)";
    case Formula::NegatesAppraisal:
      return "x0 - a";
  }
  return "?";
}

inline constexpr Formula WrongFormulas[] = {Formula::DividesByDx,        Formula::SwapsY0AndDy,
                                            Formula::ScalesBeforeShift,  Formula::OmitsW,
                                            Formula::HalvesTanhArgument, Formula::NegatesAppraisal};

inline double real_of(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return static_cast<double>(f);
}

// Contributions as columns, one element each: the exact values of the binary32 operands.
struct Columns {
  Eigen::ArrayXd a, x0, dx, y0, dy, w;
};

inline Columns columns(const Contribution* ks, std::size_t count) {
  const auto n = static_cast<Eigen::Index>(count);
  Columns k{Eigen::ArrayXd(n), Eigen::ArrayXd(n), Eigen::ArrayXd(n),
            Eigen::ArrayXd(n), Eigen::ArrayXd(n), Eigen::ArrayXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    k.a[i] = real_of(ks[i].a);
    k.x0[i] = real_of(ks[i].x0);
    k.dx[i] = real_of(ks[i].dx);
    k.y0[i] = real_of(ks[i].y0);
    k.dy[i] = real_of(ks[i].dy);
    k.w[i] = real_of(ks[i].w);
  }
  return k;
}

// eq. 3, with e^(2u) - 1 taken as expm1(2u) so that double keeps its relative accuracy near u = 0,
// where the plain quotient would cancel. Past |u| = 20 the quotient is 1 - 8.5e-18 or closer,
// which is 1 in double (and expm1 overflows further out, where the quotient is not used).
template <class U>
typename U::PlainObject th(const Eigen::ArrayBase<U>& u) {
  const typename U::PlainObject e = (2.0 * u).expm1();
  return (u.abs() > 20.0).select(u.sign(), e / (e + 2.0));
}

inline double th(double u) { return th(Eigen::Array<double, 1, 1>(u))(0); }

struct ContributionMath {
  Eigen::ArrayXd th_star, c;  // one element per contribution
};

inline ContributionMath formula(const Columns& k, Formula f = Formula::Correct) {
  const Eigen::ArrayXd d =
      f == Formula::NegatesAppraisal ? Eigen::ArrayXd(k.x0 - k.a) : Eigen::ArrayXd(k.a - k.x0);
  const Eigen::ArrayXd u =
      f == Formula::DividesByDx ? Eigen::ArrayXd(d / k.dx) : Eigen::ArrayXd(d * k.dx);
  const Eigen::ArrayXd t = f == Formula::HalvesTanhArgument ? th(u / 2.0) : th(u);
  Eigen::ArrayXd th_star = (t - k.y0) * k.dy;
  if (f == Formula::SwapsY0AndDy) th_star = (t - k.dy) * k.y0;
  if (f == Formula::ScalesBeforeShift) th_star = t * k.dy - k.y0;
  Eigen::ArrayXd c = f == Formula::OmitsW ? th_star : Eigen::ArrayXd(th_star * k.w);
  return {std::move(th_star), std::move(c)};
}

// The largest error of rounding a real of magnitude x to binary32, to nearest: half an ulp of x's
// binade (a value that rounds up into the next binade moves by no more), 2^-150 among subnormals,
// unbounded from where rounding overflows to infinity.
inline double rounding_error(double x) {
  x = std::fabs(x);
  if (x >= 0x1.ffffffp127) return std::numeric_limits<double>::infinity();
  if (x < 0x1p-126) return 0x1p-150;
  return std::ldexp(1.0, std::ilogb(x) - 24);
}

// |TB(u) - th(u)| for a binary32 u, TB being steps C-F, given |th(u)| <= t_max. e = exp(2u)
// correctly rounded is e^(2u)(1 + r), |r| <= 2^-24, which moves (e - 1)/(e + 1) by at most
// 2^-24 * 2e / (e + 1)^2 <= 2^-25; rounding n = e - 1, then m = e + 1, moves the quotient by at
// most 2^-24 |t| each; the quotient's own rounding adds half an ulp of a value that is at most 1 (n
// <= m) and exact at 1. The clamp of |2u| at 32 returns +-1 where th is within 2.6e-14 of it. The
// factor covers the second-order terms.
inline double tanh_block_error(double t_max) {
  const double quotient = std::fmin(t_max + 0x1p-22, std::nextafter(1.0, 0.0));
  return (0x1p-25 + 0x1p-23 * t_max) * (1.0 + 0x1p-20) + rounding_error(quotient);
}

struct ContributionBound {
  double th_star = 0.0;  // on |binary32 th* - exact th*|
  double c = 0.0;        // on |binary32 c - exact c|
};

// Steps A-I. Each step's error is what the previous ones propagate through it plus its own
// rounding, taken at the largest magnitude its operand can have.
inline ContributionBound contribution_bound(const Contribution& k) {
  const double dx = real_of(k.dx), dy = std::fabs(real_of(k.dy)), w = std::fabs(real_of(k.w));
  const double d = std::fabs(real_of(k.a) - real_of(k.x0));
  const double d_error = rounding_error(d);  // A
  const double u = d * std::fabs(dx);
  const double u_error =
      d_error * std::fabs(dx) + rounding_error(u + d_error * std::fabs(dx));  // B
  // th moves by at most the largest slope sech^2 on [u - u_error, u + u_error] times the distance,
  // and never by more than 2. C (2u) is exact.
  const double nearest = std::fmax(0.0, u - u_error);
  const double slope = 1.0 / (std::cosh(nearest) * std::cosh(nearest));
  const double t_error = std::fmin(2.0, u_error * slope) + tanh_block_error(std::tanh(u + u_error));
  const double shifted = std::fabs(th((real_of(k.a) - real_of(k.x0)) * dx) - real_of(k.y0));
  const double shifted_error = t_error + rounding_error(shifted + t_error);  // D-G
  const double th_star = shifted * dy, th_star_error = shifted_error * dy;
  const double th_star_bound = th_star_error + rounding_error(th_star + th_star_error);      // H
  const double c_bound = th_star_bound * w + rounding_error((th_star + th_star_bound) * w);  // I
  return {th_star_bound, c_bound};
}

// The double-precision distance a check allows on top of the bound: the reference's own rounding
// (a few ulps of double on values below 100).
inline constexpr double ReferenceSlack = 1e-13;

// eq. 2: an emotion's state, the sum of its contributions c[first .. first + count), in order
// from 0 (Eigen's sum() would add across vector lanes in another order, moving the last bits).
inline double emotion_sum(const Eigen::ArrayXd& c, Eigen::Index first, std::size_t count) {
  double s = 0.0;
  for (Eigen::Index i = first; i < first + static_cast<Eigen::Index>(count); ++i) s += c[i];
  return s;
}

inline double emotion_formula(const Contribution* cs, std::size_t count,
                              Formula f = Formula::Correct) {
  return emotion_sum(formula(columns(cs, count), f).c, 0, count);
}

// Step J, given the contributions' exact values c: from -0.0, so the first addition is exact,
// then each partial sum rounded.
inline double emotion_bound(const Contribution* cs, const double* c, std::size_t count) {
  double s = 0.0, error = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    s += c[i];
    error += contribution_bound(cs[i]).c;
    if (i > 0) error += rounding_error(std::fabs(s) + error);
  }
  return error;
}

inline double emotion_bound(const Contribution* cs, std::size_t count) {
  return emotion_bound(cs, formula(columns(cs, count)).c.data(), count);
}

}  // namespace emo::test
