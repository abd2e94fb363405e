// SPDX-License-Identifier: Apache-2.0
// The golden emotion model against the mathematics of docs/design.md §2 (eqs. 2-4), computed in
// double precision by tests/emotion_formula.hpp, which is written from the document and shares
// no code with golden/. The other tests hold the RTL to the golden model bit for bit (test_emo_rtl:
// emo_contribution on 10^6 contributions, emo_operator and emo_processor on 10^5-emotion streams),
// so what is checked here of the golden model holds for the RTL too; without it, a slip made in
// both (the wrong order of operations, (a - x0) / dx, y0 and dy swapped) would pass everything.
//
// golden/emotion_reference, the project's own copy of the mathematics that build/emo_accuracy
// measures with, is held to the same formula.
//
// Each sweep varies dx, y0, dy and w away from the values that hide a slip (dx = 1, y0 = dy,
// w = 1), and each test shows that its sweep would catch the slips of emotion_formula.hpp's list:
// the same check, run against the formula with the slip, must fail on a large share of the points.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "golden/emotion_model.hpp"
#include "golden/emotion_reference.hpp"
#include "golden/fp_bits.hpp"
#include "tests/emotion_formula.hpp"
#include "tests/hex_text.hpp"
#include "tests/test_seed.hpp"

namespace emo {
namespace {

using test::Formula;

std::string describe(const Contribution& c) {
  std::ostringstream o;
  o.precision(9);
  o << "a=" << test::real_of(c.a) << " x0=" << test::real_of(c.x0) << " dx=" << test::real_of(c.dx)
    << " y0=" << test::real_of(c.y0) << " dy=" << test::real_of(c.dy)
    << " w=" << test::real_of(c.w);
  return o.str();
}

// How a sweep's binary32 values lie against one formula: the points outside their bound, the
// largest distance, and the largest distance as a share of its bound.
struct Distance {
  std::size_t points = 0, outside = 0;
  double worst = 0.0, worst_share = 0.0;
  std::string first_outside;

  // `where` names the point, asked only for the first point outside.
  template <class Where>
  void add(std::uint32_t binary32, double exact, double bound, const Where& where) {
    const double distance = std::fabs(static_cast<double>(golden::float_of(binary32)) - exact);
    ++points;
    worst = std::max(worst, distance);
    worst_share = std::max(worst_share, distance / bound);
    if (distance > bound + test::ReferenceSlack && outside++ == 0) {
      std::ostringstream o;
      o.precision(9);
      o << where() << ": " << test::hex(binary32) << " = " << golden::float_of(binary32)
        << ", exact " << exact << ", distance " << distance << " over the bound " << bound;
      first_outside = o.str();
    }
  }
  double outside_share() const {
    return static_cast<double>(outside) / static_cast<double>(points);
  }
};

void expect_within(const Distance& d, const std::string& what) {
  std::printf("%s: %zu points, largest distance %.4e, at most %.3f of its bound\n", what.c_str(),
              d.points, d.worst, d.worst_share);
  EXPECT_EQ(d.outside, 0u) << what << ": first " << d.first_outside;
}

// Had the model and the reference both made the slip, the model's values would lie as far from
// the formula as the correct values lie from the slip, so the check must reject the correct values
// against the slip: the sweep then catches the slip whichever side makes it.
void expect_caught(const Distance& d, Formula slip, double at_least, const std::string& what) {
  std::printf("  against %s: outside the bound at %.3f of the points\n", test::formula_name(slip),
              d.outside_share());
  EXPECT_GE(d.outside_share(), at_least) << what << " does not tell " << test::formula_name(slip);
}

Contribution contribution(float a, float x0, float dx, float y0, float dy, float w) {
  return {golden::bits_of(a),  golden::bits_of(x0), golden::bits_of(dx),
          golden::bits_of(y0), golden::bits_of(dy), golden::bits_of(w)};
}

// A row of a sweep: its contributions, and the formula over them as columns.
struct Row {
  std::vector<Contribution> contributions;
  test::ContributionMath exact;
  std::vector<test::ContributionMath> slips;  // one per test::WrongFormulas

  explicit Row(std::vector<Contribution> cs) : contributions(std::move(cs)) {
    const test::Columns k = test::columns(contributions.data(), contributions.size());
    exact = test::formula(k);
    for (Formula slip : test::WrongFormulas) slips.push_back(test::formula(k, slip));
  }
  std::size_t size() const { return contributions.size(); }
};

// Draws a, x0, dx, y0, dy, w in that order (a function's arguments have no order of evaluation,
// so drawing them there would make the sample depend on the compiler).
template <class A, class X0, class Dx, class Y0, class Dy, class W>
Contribution draw(std::mt19937_64& rng, A& a, X0& x0, Dx& dx, Y0& y0, Dy& dy, W& w) {
  return Contribution{golden::bits_of(a(rng)),  golden::bits_of(x0(rng)), golden::bits_of(dx(rng)),
                      golden::bits_of(y0(rng)), golden::bits_of(dy(rng)), golden::bits_of(w(rng))};
}

// The reference's tanh is eq. 3 in its expm1 form; it must be the function tanh to the precision
// of double, or it measures nothing.
TEST(EmotionFormula, ReferenceTanhIsTanh) {
  Eigen::ArrayXd u(800001);
  for (int i = -400000; i <= 400000; ++i)
    u[i + 400000] = std::ldexp(static_cast<double>(i), -14) * (1.0 + 1e-7 * (i % 7));
  const Eigen::ArrayXd th = test::th(u);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    const double exact = std::tanh(u[i]);
    if (exact != 0.0) worst = std::max(worst, std::fabs(th[i] - exact) / std::fabs(exact));
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_EQ(test::th(1e-300), 1e-300);
  EXPECT_EQ(test::th(-50.0), -1.0);
}

// The grid docs/results.md's th* figure was measured on (build/emo_accuracy): a in [-1, 2] by
// 2^-12, x0 in {0, 0.25, 0.5, 0.75}, dx in {0.5 .. 50}, y0 in {-0.5, 0, 0.5}, dy in {0.5, 1, 2}.
// Its dy are powers of two, whose product with t' is exact, which is why the figure is below what
// other dy reach (the contribution sweeps below).
TEST(EmotionFormula, ThStarWithinTheDocumentedFigureOnItsGrid) {
  constexpr double DocumentedThStar = 3.3e-7;
  Distance correct;
  std::vector<Distance> slips(std::size(test::WrongFormulas));
  for (float x0 : {0.0f, 0.25f, 0.5f, 0.75f}) {
    for (float dx : {0.5f, 1.0f, 2.0f, 5.0f, 10.0f, 25.0f, 50.0f}) {
      for (float y0 : {-0.5f, 0.0f, 0.5f}) {
        for (float dy : {0.5f, 1.0f, 2.0f}) {
          std::vector<Contribution> cs;
          for (int i = 0; i <= 3 * 4096; ++i)
            cs.push_back(
                contribution(-1.0f + static_cast<float>(i) / 4096.0f, x0, dx, y0, dy, 1.0f));
          const Row row(std::move(cs));
          for (std::size_t i = 0; i < row.size(); ++i) {
            const Contribution& c = row.contributions[i];
            const auto at = static_cast<Eigen::Index>(i);
            const auto where = [&] { return describe(c); };
            const std::uint32_t th_star = golden::tanh_param(c);
            const double bound = test::contribution_bound(c).th_star;
            correct.add(th_star, row.exact.th_star[at], bound, where);
            for (std::size_t s = 0; s < slips.size(); ++s)
              slips[s].add(th_star, row.slips[s].th_star[at], bound, where);
          }
        }
      }
    }
  }
  expect_within(correct, "th* on the documented grid");
  EXPECT_LE(correct.worst, DocumentedThStar);
  // The weight is not part of th*; OmitsW changes nothing here.
  for (std::size_t s = 0; s < slips.size(); ++s) {
    if (test::WrongFormulas[s] == Formula::OmitsW) continue;
    expect_caught(slips[s], test::WrongFormulas[s], 0.4, "the documented grid");
  }
}

// th* and c = w th* on a grid whose dx, y0, dy and w are none of them neutral, and on random
// contributions over the documented grid's ranges with any dy between them.
TEST(EmotionFormula, ContributionsWithinTheirBound) {
  Distance th_star, c_value;
  std::vector<Distance> slips(std::size(test::WrongFormulas));
  for (float x0 : {0.0f, 0.3f, 0.75f}) {
    for (float dx : {0.5f, 1.7f, 5.0f, 13.0f, 50.0f}) {
      for (float y0 : {-0.5f, -0.2f, 0.3f}) {
        for (float dy : {0.5f, 0.8f, 1.3f, 2.0f}) {
          for (float w : {-1.0f, -0.45f, 0.3f, 1.0f}) {
            std::vector<Contribution> cs;
            for (int i = 0; i <= 3 * 512; ++i)
              cs.push_back(contribution(-1.0f + static_cast<float>(i) / 512.0f, x0, dx, y0, dy, w));
            const Row row(std::move(cs));
            for (std::size_t i = 0; i < row.size(); ++i) {
              const Contribution& c = row.contributions[i];
              const auto at = static_cast<Eigen::Index>(i);
              const auto where = [&] { return describe(c); };
              const test::ContributionBound bound = test::contribution_bound(c);
              const std::uint32_t value = golden::contribution_value(c);
              th_star.add(golden::tanh_param(c), row.exact.th_star[at], bound.th_star, where);
              c_value.add(value, row.exact.c[at], bound.c, where);
              for (std::size_t s = 0; s < slips.size(); ++s)
                slips[s].add(value, row.slips[s].c[at], bound.c, where);
            }
          }
        }
      }
    }
  }
  expect_within(th_star, "th* on the contribution grid");
  expect_within(c_value, "c on the contribution grid");
  for (std::size_t s = 0; s < slips.size(); ++s)
    expect_caught(slips[s], test::WrongFormulas[s], 0.5, "the contribution grid");

  std::mt19937_64 rng(test::test_seed("random contributions against the formula"));
  std::uniform_real_distribution<float> a(-1.0f, 2.0f), x0(0.0f, 0.75f), dx(0.5f, 50.0f),
      y0(-0.5f, 0.5f), dy(0.5f, 2.0f), w(-1.0f, 1.0f);
  std::vector<Contribution> drawn;
  for (int i = 0; i < 500000; ++i) drawn.push_back(draw(rng, a, x0, dx, y0, dy, w));
  const test::ContributionMath exact = test::formula(test::columns(drawn.data(), drawn.size()));
  Distance random_th_star, random_c;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const Contribution& c = drawn[i];
    const auto at = static_cast<Eigen::Index>(i);
    const test::ContributionBound bound = test::contribution_bound(c);
    random_th_star.add(golden::tanh_param(c), exact.th_star[at], bound.th_star,
                       [&] { return describe(c); });
    random_c.add(golden::contribution_value(c), exact.c[at], bound.c, [&] { return describe(c); });
  }
  expect_within(random_th_star, "th* on random contributions");
  expect_within(random_c, "c on random contributions");
}

// Random emotions of 1 to 6 contributions over emo_accuracy's ranges (a, x0 in [0, 1], dx in
// [0.5, 25], y0 in [-1, 1], dy in [0.25, 2], w in [-1, 1]). The largest distance is printed beside
// the documented 1.1e-6, which is the largest such distance on one seed's sample, not a bound:
// other samples go past it, so each emotion is held to its own bound instead.
TEST(EmotionFormula, EmotionsWithinTheirBound) {
  std::mt19937_64 rng(test::test_seed("random emotions against the formula"));
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), dx(0.5f, 25.0f), y0(-1.0f, 1.0f),
      dy(0.25f, 2.0f), w(-1.0f, 1.0f);
  std::uniform_int_distribution<int> size(1, static_cast<int>(MaxContributionsPerEmotion));
  Distance correct;
  std::vector<Distance> slips(std::size(test::WrongFormulas));
  // A few thousand emotions at a time, their contributions in one row; the draws in the same
  // order as one emotion at a time.
  constexpr int Emotions = 300000, Chunk = 4096;
  for (int first = 0; first < Emotions; first += Chunk) {
    std::vector<Contribution> cs;
    std::vector<std::size_t> starts;
    for (int n = first; n < std::min(Emotions, first + Chunk); ++n) {
      starts.push_back(cs.size());
      cs.resize(cs.size() + static_cast<std::size_t>(size(rng)));
      for (std::size_t i = starts.back(); i < cs.size(); ++i)
        cs[i] = draw(rng, unit, unit, dx, y0, dy, w);
    }
    starts.push_back(cs.size());
    const Row row(std::move(cs));
    for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
      const Contribution* e = row.contributions.data() + starts[k];
      const std::size_t count = starts[k + 1] - starts[k];
      const auto at = static_cast<Eigen::Index>(starts[k]);
      const std::uint32_t s = golden::emotion_value(e, count);
      const double bound = test::emotion_bound(e, row.exact.c.data() + at, count);
      const auto where = [&] {
        return "emotion " + std::to_string(first + static_cast<int>(k)) + " (first contribution " +
               describe(e[0]) + ")";
      };
      correct.add(s, test::emotion_sum(row.exact.c, at, count), bound, where);
      for (std::size_t j = 0; j < slips.size(); ++j)
        slips[j].add(s, test::emotion_sum(row.slips[j].c, at, count), bound, where);
    }
  }
  expect_within(correct, "random emotions");
  std::printf("  (docs quote 1.1e-6 for whole emotions)\n");
  for (std::size_t k = 0; k < slips.size(); ++k)
    expect_caught(slips[k], test::WrongFormulas[k], 0.9, "the random emotions");
}

// golden/emotion_reference, which build/emo_accuracy measures the model against, is the formula:
// the same double-precision values on the documented grid and on random emotions, but for the two
// tanh forms' last bits (std::tanh there, expm1 here), where a slip of its own would be off by as
// much as the slips above are.
TEST(EmotionFormula, TheGoldenReferenceIsTheFormula) {
  constexpr double Agree = 1e-14;  // a few ulps of double on values below 20
  std::vector<Contribution> grid;
  for (float x0 : {0.0f, 0.25f, 0.5f, 0.75f})
    for (float dx : {0.5f, 1.0f, 2.0f, 5.0f, 10.0f, 25.0f, 50.0f})
      for (float y0 : {-0.5f, 0.0f, 0.5f})
        for (float dy : {0.5f, 1.3f, 2.0f})
          for (float w : {-0.45f, 1.0f})
            for (int i = 0; i <= 3 * 256; ++i)
              grid.push_back(
                  contribution(-1.0f + static_cast<float>(i) / 256.0f, x0, dx, y0, dy, w));
  const test::ContributionMath exact = test::formula(test::columns(grid.data(), grid.size()));
  const golden::ReferenceColumns k = golden::reference_columns(grid.data(), grid.size());
  const Eigen::ArrayXd th_star = golden::reference_tanh_params(k);
  const Eigen::ArrayXd c = golden::reference_contributions(k);
  ASSERT_EQ(th_star.size(), exact.th_star.size());
  EXPECT_LE((th_star - exact.th_star).abs().maxCoeff(), Agree);
  EXPECT_LE((c - exact.c).abs().maxCoeff(), Agree);

  std::mt19937_64 rng(test::test_seed("the golden reference against the formula"));
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), dx(0.5f, 25.0f), y0(-1.0f, 1.0f),
      dy(0.25f, 2.0f), w(-1.0f, 1.0f);
  std::uniform_int_distribution<int> size(1, static_cast<int>(MaxContributionsPerEmotion));
  double worst = 0.0;
  std::vector<Contribution> e;
  for (int n = 0; n < 100000; ++n) {
    e.resize(static_cast<std::size_t>(size(rng)));
    for (Contribution& one : e) one = draw(rng, unit, unit, dx, y0, dy, w);
    worst = std::max(worst, std::fabs(golden::reference_emotion(e.data(), e.size()) -
                                      test::emotion_formula(e.data(), e.size())));
  }
  EXPECT_LE(worst, Agree);
}

// The bound is not a tolerance that any answer near the right one passes: the model's value
// moved one ulp further from the formula falls outside it somewhere on every row of the grid, not
// only on one. Each dy is a power of two, so the model's last product is exact and its distance,
// the bound and the ulp all scale with dy: both dy of a dx must have the same points outside.
TEST(EmotionFormula, OneUlpFurtherIsOutsideTheBound) {
  Distance moved;
  std::size_t rows = 0;
  for (float dx : {0.5f, 5.0f, 50.0f}) {
    std::vector<std::size_t> outside;  // per dy
    for (float dy : {0.5f, 2.0f}) {
      std::vector<Contribution> cs;
      for (int i = 0; i <= 3 * 4096; ++i)
        cs.push_back(
            contribution(-1.0f + static_cast<float>(i) / 4096.0f, 0.25f, dx, -0.5f, dy, 1.0f));
      const test::ContributionMath exact = test::formula(test::columns(cs.data(), cs.size()));
      Distance row;
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const Contribution& c = cs[i];
        const double e = exact.th_star[static_cast<Eigen::Index>(i)];
        const float th_star = golden::float_of(golden::tanh_param(c));
        const float further = std::nextafter(th_star, th_star >= e ? INFINITY : -INFINITY);
        const auto where = [&] { return describe(c); };
        const double bound = test::contribution_bound(c).th_star;
        row.add(golden::bits_of(further), e, bound, where);
        moved.add(golden::bits_of(further), e, bound, where);
      }
      EXPECT_GT(row.outside, 0u) << "dx " << dx << ", dy " << dy
                                 << ": the bound is more than an ulp loose everywhere on the row";
      outside.push_back(row.outside);
      ++rows;
    }
    EXPECT_EQ(outside[0], outside[1]) << "dx " << dx << ": dy 0.5 and dy 2 differ";
  }
  const double at_least = static_cast<double>(rows) / static_cast<double>(moved.points);
  std::printf(
      "one ulp further: outside the bound at %.4f of the points (at least %.6f: one a row)\n",
      moved.outside_share(), at_least);
  EXPECT_GE(moved.outside_share(), at_least);
}

}  // namespace
}  // namespace emo
