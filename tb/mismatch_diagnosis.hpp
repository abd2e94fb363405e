// SPDX-License-Identifier: Apache-2.0
// What a testbench says about a wrong emotion (docs/design.md §6, "When a result is wrong"): the
// emotion, its operands, where and when its result left, the bits and their distance, and the
// first stage of the operator where the RTL and the golden model part, named by its unit. The
// RTL's stage values come from a replay of the emotion alone (tb/emotion_replay); this module
// holds the golden side and the comparison, and words them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/contribution.hpp"

namespace emo::tb {

// The operator's stage taps of one contribution, in the order the datapath computes them (steps
// A-J of docs/design.md §2), and the accumulator lane's sum before and after it.
enum class Stage {
  Offset,       // A: d = a - x0, fp_addsub u_offset in emo_tanh_param
  Scale,        // B: u = d dx, fp_mul u_scale in emo_tanh_param
  Double,       // C: v = 2u, fp_mul u_double in emo_tanh
  Exp,          // D: e = exp(clamp(v)), fp_exp u_exp in emo_tanh
  MinusOne,     // E: n = e - 1, fp_addsub u_minus_one in emo_tanh
  PlusOne,      // E: m = e + 1, fp_addsub u_plus_one in emo_tanh
  Quotient,     // F: t = n / m, fp_div u_quotient in emo_tanh
  Shift,        // G: t' = t - y0, fp_addsub u_shift in emo_tanh_param
  Gain,         // H: th* = t' dy, fp_mul u_gain in emo_tanh_param
  Weight,       // I: c = th* w, fp_mul u_weight in emo_contribution
  LaneSum,      // J's input: the lane's running sum the contribution is added to
  Accumulator,  // J: s = s + c, fp_addsub u_accumulator in emo_operator
};
inline constexpr std::size_t StageCount = 12;

// One contribution's value at every tap, indexed by Stage.
using StageValues = std::array<std::uint32_t, StageCount>;

// The golden model's taps for an emotion's contributions, in order. Built from the bit-exact unit
// models step by step, and checked against the golden model's own stage functions (tanh_block,
// tanh_param, contribution_value, emotion_value): a disagreement is a logic_error.
std::vector<StageValues> golden_stage_values(const std::vector<Contribution>& contributions);

struct StageDivergence {
  std::size_t contribution = 0;  // 0-based
  Stage stage = Stage::Offset;
  std::uint32_t rtl = 0, golden = 0;
};

// The first tap, contribution by contribution and stage by stage, where `rtl` and `golden`
// differ; none when they agree everywhere (or `rtl` has fewer contributions than `golden`, which
// the caller reports itself).
std::optional<StageDivergence> first_divergence(const std::vector<StageValues>& rtl,
                                                const std::vector<StageValues>& golden);

// "fp_div u_quotient in emo_tanh (step F, t = n / m)"; for the lane stages the lane is named.
std::string stage_unit(Stage stage, int lane);
// The tap's short name: "t", "sum".
const char* stage_tap_name(Stage stage);

// The distance in units in the last place between two binary32 patterns (how many representable
// values lie between them, +0 and -0 counted as one); none when either is a NaN.
std::optional<std::uint64_t> ulp_distance(std::uint32_t a, std::uint32_t b);
// "0x3F800000 (1)": the bits and the value to 9 significant digits.
std::string hex_and_decimal(std::uint32_t bits);

// What the checker knows of one wrong result.
struct EmotionMismatch {
  std::size_t cycle = 0;    // the attention cycle's index in the run
  std::size_t emotion = 0;  // its index in the cycle
  std::uint64_t emotion_id = 0;
  int replica = 0;
  int lane = -1;  // the accumulator lane it ran in; -1 when not known
  std::uint16_t tag = 0;
  std::uint32_t received = 0, expected = 0;
  // When its result left the processor: the processor's clock cycle and simulated time.
  std::optional<std::uint64_t> result_cycle;
  std::optional<double> result_time_s;
  // The clock cycle at which its first contribution left FIFO-in for the replicas.
  std::optional<std::uint64_t> first_beat_cycle;
  std::vector<Contribution> contributions;
};

// A mismatch explained: the replay's stage taps against the golden model's.
struct MismatchDiagnosis {
  EmotionMismatch mismatch;
  bool replayed = false;  // a replay ran (else why_not_replayed says why)
  std::string why_not_replayed;
  std::uint32_t replay_es = 0;  // what the emotion gave alone
  int replay_lane = -1;         // the lane it ran in alone
  std::optional<StageDivergence> divergence;
  std::string replay_command;  // the command that replays it; empty when none applies
};

// The diagnosis in words, first line first: the emotion, its bits, and the unit where the RTL and
// the golden model part (or why no unit is named); then the place and time the result left, each
// contribution's operands, and the replay command.
std::vector<std::string> diagnosis_lines(const MismatchDiagnosis& diagnosis);

}  // namespace emo::tb
