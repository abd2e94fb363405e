// SPDX-License-Identifier: Apache-2.0
#include "tb/mismatch_diagnosis.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"
#include "golden/fp_ops.hpp"

namespace emo::tb {

namespace {

constexpr std::uint32_t Two = 0x40000000u;

std::size_t at(Stage s) { return static_cast<std::size_t>(s); }

// emo_tanh's clamp of v into [-32, +32] (docs/design.md §2, "Numerical rules"); NaN passes.
std::uint32_t clamped(std::uint32_t v) {
  const float f = golden::float_of(v);
  const float limit = golden::float_of(golden::TanhClampBits);
  if (f > limit) return golden::TanhClampBits;
  if (f < -limit) return golden::TanhClampBits | 0x80000000u;
  return v;
}

std::string hex(std::uint32_t bits) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", bits);
  return text;
}

}  // namespace

std::vector<StageValues> golden_stage_values(const std::vector<Contribution>& contributions) {
  using namespace golden;
  std::vector<StageValues> out;
  std::uint32_t sum = AccumulatorStart;
  for (const Contribution& c : contributions) {
    StageValues v{};
    v[at(Stage::Offset)] = fp_sub(c.a, c.x0);
    v[at(Stage::Scale)] = fp_mul(v[at(Stage::Offset)], c.dx);
    v[at(Stage::Double)] = fp_mul(v[at(Stage::Scale)], Two);
    v[at(Stage::Exp)] = fp_exp(clamped(v[at(Stage::Double)]));
    v[at(Stage::MinusOne)] = fp_sub(v[at(Stage::Exp)], PosOne);
    v[at(Stage::PlusOne)] = fp_add(v[at(Stage::Exp)], PosOne);
    v[at(Stage::Quotient)] = fp_div(v[at(Stage::MinusOne)], v[at(Stage::PlusOne)]);
    v[at(Stage::Shift)] = fp_sub(v[at(Stage::Quotient)], c.y0);
    v[at(Stage::Gain)] = fp_mul(v[at(Stage::Shift)], c.dy);
    v[at(Stage::Weight)] = fp_mul(v[at(Stage::Gain)], c.w);
    v[at(Stage::LaneSum)] = sum;
    sum = fp_add(sum, v[at(Stage::Weight)]);
    v[at(Stage::Accumulator)] = sum;
    // The steps are the golden model's own, composed as its stage functions compose them.
    if (v[at(Stage::Quotient)] != tanh_block(v[at(Stage::Scale)]) ||
        v[at(Stage::Gain)] != tanh_param(c) || v[at(Stage::Weight)] != contribution_value(c)) {
      throw std::logic_error("golden_stage_values disagrees with the golden model's stages");
    }
    out.push_back(v);
  }
  if (!contributions.empty() && sum != emotion_value(contributions))
    throw std::logic_error("golden_stage_values disagrees with golden::emotion_value");
  return out;
}

std::optional<StageDivergence> first_divergence(const std::vector<StageValues>& rtl,
                                                const std::vector<StageValues>& golden) {
  for (std::size_t k = 0; k < rtl.size() && k < golden.size(); ++k) {
    for (std::size_t s = 0; s < StageCount; ++s) {
      if (rtl[k][s] != golden[k][s]) return StageDivergence{k, Stage(s), rtl[k][s], golden[k][s]};
    }
  }
  return std::nullopt;
}

std::string stage_unit(Stage stage, int lane) {
  const std::string lane_text = lane >= 0 ? "lane " + std::to_string(lane) : "its lane";
  switch (stage) {
    case Stage::Offset:
      return "fp_addsub u_offset in emo_tanh_param (step A, d = a - x0)";
    case Stage::Scale:
      return "fp_mul u_scale in emo_tanh_param (step B, u = d dx)";
    case Stage::Double:
      return "fp_mul u_double in emo_tanh (step C, v = 2u)";
    case Stage::Exp:
      return "fp_exp u_exp in emo_tanh (step D, e = exp(clamp(v)))";
    case Stage::MinusOne:
      return "fp_addsub u_minus_one in emo_tanh (step E, n = e - 1)";
    case Stage::PlusOne:
      return "fp_addsub u_plus_one in emo_tanh (step E, m = e + 1)";
    case Stage::Quotient:
      return "fp_div u_quotient in emo_tanh (step F, t = n / m)";
    case Stage::Shift:
      return "fp_addsub u_shift in emo_tanh_param (step G, t' = t - y0)";
    case Stage::Gain:
      return "fp_mul u_gain in emo_tanh_param (step H, th* = t' dy)";
    case Stage::Weight:
      return "fp_mul u_weight in emo_contribution (step I, c = th* w)";
    case Stage::LaneSum:
      // No colon in a unit's name: the diagnosis's first line puts one after it.
      return "the accumulator's " + lane_text +
             " in emo_operator (a lane mix-up in step J, the contribution added to another sum "
             "than its lane's)";
    case Stage::Accumulator:
      return "fp_addsub u_accumulator in emo_operator, " + lane_text + " (step J, s = s + c)";
  }
  return "?";
}

const char* stage_tap_name(Stage stage) {
  static const char* const names[StageCount] = {"d", "u",  "v",   "e", "n",          "m",
                                                "t", "t'", "th*", "c", "sum before", "sum"};
  return names[at(stage)];
}

std::optional<std::uint64_t> ulp_distance(std::uint32_t a, std::uint32_t b) {
  if (golden::is_nan_bits(a) || golden::is_nan_bits(b)) return std::nullopt;
  // Binary32 patterns in the order of their values: negative ones mirrored below zero, -0 and +0
  // both at zero.
  const auto ordered = [](std::uint32_t u) -> std::int64_t {
    const std::int64_t magnitude = u & 0x7FFFFFFFu;
    return (u & 0x80000000u) ? -magnitude : magnitude;
  };
  return static_cast<std::uint64_t>(std::llabs(ordered(a) - ordered(b)));
}

std::string hex_and_decimal(std::uint32_t bits) {
  char text[48];
  std::snprintf(text, sizeof text, "0x%08X (%.9g)", bits,
                static_cast<double>(golden::float_of(bits)));
  return text;
}

std::vector<std::string> diagnosis_lines(const MismatchDiagnosis& d) {
  const EmotionMismatch& m = d.mismatch;
  std::vector<std::string> lines;
  const int lane = d.replayed ? d.replay_lane : m.lane;
  // The first line is what a replay of the emotion alone prints too (emocosim replay): the
  // replica and tag, which a replay does not reproduce, are on the next.
  std::string first = "emotion " + std::to_string(m.emotion_id) + " (cycle " +
                      std::to_string(m.cycle) + ", lane " +
                      (lane >= 0 ? std::to_string(lane) : std::string("?")) + "): es " +
                      hex(m.received) + ", golden " + hex(m.expected);
  const std::optional<std::uint64_t> ulps = ulp_distance(m.received, m.expected);
  first += ulps ? ", " + std::to_string(*ulps) + " ulp" + (*ulps == 1 ? "" : "s") + " apart"
                : ", a NaN against a number";
  if (!d.replayed) {
    first += "; not replayed: " + d.why_not_replayed;
  } else if (d.divergence) {
    const StageDivergence& v = *d.divergence;
    first += "; first difference in " + stage_unit(v.stage, lane) + " of contribution " +
             std::to_string(v.contribution + 1) + ": RTL " + hex(v.rtl) + ", golden " +
             hex(v.golden);
  } else if (d.replay_es == m.expected) {
    first += "; alone (lane " + std::to_string(lane) +
             ") it gives the golden result: the failure needs what ran beside it (its waves: "
             "--wave-on-mismatch)";
  } else {
    first += "; alone every stage tap agrees with the golden model, but its result " +
             hex(d.replay_es) +
             " does not: the result changed after the operator (emo_processor's FIFO-out)";
  }
  lines.push_back(first);

  std::string placed = "  replica " + std::to_string(m.replica) + ", tag " + std::to_string(m.tag);
  if (m.result_cycle) {
    std::string left = placed + "; its result left the processor at clock cycle " +
                       std::to_string(*m.result_cycle);
    if (m.result_time_s) {
      char time[48];
      std::snprintf(time, sizeof time, ", t = %.6f us of simulated time", *m.result_time_s * 1e6);
      left += time;
    }
    lines.push_back(left);
  } else {
    lines.push_back(placed);
  }
  if (d.replayed && d.replay_es != m.received && d.replay_es != m.expected) {
    lines.push_back("  alone it gives " + hex(d.replay_es) + " (in the run " + hex(m.received) +
                    ")");
  }
  for (std::size_t k = 0; k < m.contributions.size(); ++k) {
    const Contribution& c = m.contributions[k];
    lines.push_back("  contribution " + std::to_string(k + 1) + ": a " + hex_and_decimal(c.a) +
                    ", x0 " + hex_and_decimal(c.x0) + ", dx " + hex_and_decimal(c.dx) + ", y0 " +
                    hex_and_decimal(c.y0) + ", dy " + hex_and_decimal(c.dy) + ", w " +
                    hex_and_decimal(c.w));
  }
  if (d.divergence) {
    lines.push_back("  at that stage: RTL " + hex_and_decimal(d.divergence->rtl) + ", golden " +
                    hex_and_decimal(d.divergence->golden));
  }
  if (!d.replay_command.empty()) lines.push_back("  replay: " + d.replay_command);
  return lines;
}

}  // namespace emo::tb
