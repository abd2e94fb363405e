// SPDX-License-Identifier: Apache-2.0
// How far the hardware's binary32 evaluation of the emotion equations is from the mathematics:
// the bit-exact model against the double-precision reference, over a sweep of appraisals and
// parameters and over random emotions.
//   emo_accuracy [--seed N] [--emotions N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "golden/emotion_model.hpp"
#include "golden/emotion_reference.hpp"
#include "golden/fp_bits.hpp"

namespace {

using emo::Contribution;
using emo::golden::bits_of;
using emo::golden::float_of;

struct WorstCase {
  double error = 0.0;
  double at_u = 0.0;
  Contribution c;
  void update(double e, double u, const Contribution& where) {
    if (e > error) {
      error = e;
      at_u = u;
      c = where;
    }
  }
};

// th(u) alone, by |u| band: the cancellation in e^(2u) - 1 dominates near u = 0.
void tanh_bands() {
  struct Band {
    const char* name;
    double lo, hi;
    double max_abs = 0.0, max_rel = 0.0;
  } bands[] = {{"|u| < 2^-12", 0.0, 0x1p-12},
               {"2^-12 <= |u| < 2^-6", 0x1p-12, 0x1p-6},
               {"2^-6 <= |u| < 0.5", 0x1p-6, 0.5},
               {"0.5 <= |u| < 9", 0.5, 9.0}};
  for (auto& band : bands) {
    // 2^16 points per band, log-spaced over the band, both signs.
    const double lo = band.lo > 0 ? band.lo : 0x1p-30;
    for (int i = 0; i < (1 << 16); ++i) {
      const double mag = lo * std::pow(band.hi / lo, i / 65536.0);
      for (double u : {mag, -mag}) {
        const std::uint32_t ub = bits_of(static_cast<float>(u));
        const double exact = std::tanh(static_cast<double>(float_of(ub)));
        const double hw = float_of(emo::golden::tanh_block(ub));
        band.max_abs = std::max(band.max_abs, std::fabs(hw - exact));
        if (exact != 0.0)
          band.max_rel = std::max(band.max_rel, std::fabs(hw - exact) / std::fabs(exact));
      }
    }
  }
  std::printf("th(u) = (e^2u - 1)/(e^2u + 1) in binary32 against tanh in double:\n");
  std::printf("  %-22s %14s %14s\n", "band", "max abs error", "max rel error");
  for (const auto& band : bands) {
    std::printf("  %-22s %14.3e %14.3e\n", band.name, band.max_abs, band.max_rel);
  }
}

void tanh_param_sweep() {
  WorstCase worst;
  std::size_t points = 0;
  for (float x0 : {0.0f, 0.25f, 0.5f, 0.75f}) {
    for (float dx : {0.5f, 1.0f, 2.0f, 5.0f, 10.0f, 25.0f, 50.0f}) {
      for (float y0 : {-0.5f, 0.0f, 0.5f}) {
        for (float dy : {0.5f, 1.0f, 2.0f}) {
          std::vector<Contribution> row;
          for (int i = 0; i <= 12288; ++i) {
            const float a = -1.0f + static_cast<float>(i) / 4096.0f;
            row.push_back(
                {bits_of(a), bits_of(x0), bits_of(dx), bits_of(y0), bits_of(dy), bits_of(1.0f)});
          }
          const Eigen::ArrayXd exact = emo::golden::reference_tanh_params(
              emo::golden::reference_columns(row.data(), row.size()));
          for (std::size_t i = 0; i < row.size(); ++i) {
            const Contribution& c = row[i];
            const double err = std::fabs(static_cast<double>(float_of(emo::golden::tanh_param(c))) -
                                         exact[static_cast<Eigen::Index>(i)]);
            worst.update(err, (static_cast<double>(float_of(c.a)) - x0) * dx, c);
            ++points;
          }
        }
      }
    }
  }
  std::printf(
      "\nth*(a) = (th((a - x0) dx) - y0) dy over a in [-1, 2] step 2^-12, x0 in {0 .. 0.75},\n"
      "dx in {0.5 .. 50}, y0 in {-0.5, 0, 0.5}, dy in {0.5, 1, 2} (%zu points):\n",
      points);
  std::printf("  max abs error %.3e at a=%.6g x0=%g dx=%g y0=%g dy=%g (u = %.3e)\n", worst.error,
              float_of(worst.c.a), float_of(worst.c.x0), float_of(worst.c.dx), float_of(worst.c.y0),
              float_of(worst.c.dy), worst.at_u);
}

void emotion_sweep(std::uint64_t seed, std::size_t emotions) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), dxs(0.5f, 25.0f), y0s(-1.0f, 1.0f),
      dys(0.25f, 2.0f), ws(-1.0f, 1.0f);
  std::uniform_int_distribution<int> size(1, 6);
  double worst = 0.0, worst_rel = 0.0;
  std::vector<Contribution> e;
  for (std::size_t n = 0; n < emotions; ++n) {
    e.resize(static_cast<std::size_t>(size(rng)));
    for (auto& c : e) {
      c = {bits_of(unit(rng)), bits_of(unit(rng)), bits_of(dxs(rng)),
           bits_of(y0s(rng)),  bits_of(dys(rng)),  bits_of(ws(rng))};
    }
    const double exact = emo::golden::reference_emotion(e.data(), e.size());
    const double err =
        std::fabs(static_cast<double>(float_of(emo::golden::emotion_value(e))) - exact);
    worst = std::max(worst, err);
    if (std::fabs(exact) > 1e-3) worst_rel = std::max(worst_rel, err / std::fabs(exact));
  }
  std::printf(
      "\nwhole emotions: %zu random emotions of 1-6 contributions (seed %llu; a, x0 in [0,1],\n"
      "dx in [0.5, 25], y0 in [-1, 1], dy in [0.25, 2], w in [-1, 1]):\n",
      emotions, static_cast<unsigned long long>(seed));
  std::printf("  max abs error %.3e, max rel error %.3e where |s| > 1e-3\n", worst, worst_rel);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  std::size_t emotions = 1'000'000;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--seed" || arg == "--emotions") && i + 1 < argc) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || (arg == "--emotions" && v == 0)) {
        std::fprintf(stderr, "emo_accuracy: %s needs a positive integer, got '%s'\n", arg.c_str(),
                     argv[i]);
        return 2;
      }
      (arg == "--seed" ? seed : emotions) = static_cast<std::size_t>(v);
    } else {
      std::fprintf(stderr, "usage: emo_accuracy [--seed N] [--emotions N]\n");
      return 2;
    }
  }
  tanh_bands();
  tanh_param_sweep();
  emotion_sweep(seed, emotions);
  return 0;
}
