// SPDX-License-Identifier: Apache-2.0
#include "tb/emotion_replay.hpp"

#include <stdlib.h>  // mkdtemp

#include <filesystem>
#include <stdexcept>

#include "core/beat.hpp"
#include "tb/vcd_reader.hpp"
#include "verilated/wave_dump.hpp"

namespace emo::tb {

namespace {

constexpr std::uint64_t PeriodPs = verilated::NominalPeriodPs;
constexpr std::uint64_t ReplayCycleLimit = 1000;
// Cycles the dump runs on after the result, so that the last lane sum is in it.
constexpr std::uint64_t TrailingCycles = 4;

// The operator's hierarchy in a one-replica processor's dump (waves/processor.gtkw names the same).
const std::string Operator = verilated::operator_units_scope(0);
const std::string TanhParam = Operator + ".u_contribution.u_tanh_param";
const std::string Tanh = TanhParam + ".u_tanh";

// Each tap's unit instance, in Stage order up to the weight; the lane stages are read apart.
const std::string UnitOf[] = {TanhParam + ".u_offset", TanhParam + ".u_scale",
                              Tanh + ".u_double",      Tanh + ".u_exp",
                              Tanh + ".u_minus_one",   Tanh + ".u_plus_one",
                              Tanh + ".u_quotient",    TanhParam + ".u_shift",
                              TanhParam + ".u_gain",   Operator + ".u_contribution.u_weight"};
constexpr std::size_t UnitTaps = sizeof UnitOf / sizeof UnitOf[0];
static_assert(UnitTaps == static_cast<std::size_t>(Stage::LaneSum), "a unit per datapath tap");

// The times at which `valid` rises: one pulse per contribution, 14 cycles apart.
std::vector<std::uint64_t> rising_times(const VcdDump& dump, const std::string& valid) {
  std::vector<std::uint64_t> times;
  for (const VcdChange& c : dump.changes(valid)) {
    if (c.value == "1") times.push_back(c.time);
  }
  return times;
}

// A scratch directory removed on every way out.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    const std::filesystem::path base = std::filesystem::temp_directory_path();
    std::string pattern = (base / "emocosim_replay.XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a scratch directory in " + base.string());
    path_ = pattern;
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct LaneRun {
  EmotionReplay replay;
  unsigned presented_phase = 0;
};

// One run, the first beat presented in a cycle whose phase is `phase`.
LaneRun run_alone(const std::vector<Contribution>& contributions, unsigned phase, std::uint16_t tag,
                  verilated::StageGating gating) {
  std::vector<Beat> beats(Lanes * (contributions.size() - 1) + 1);
  for (std::size_t k = 0; k < contributions.size(); ++k) {
    beats[k * Lanes].slots[0] = {true, k == 0,           k + 1 == contributions.size(),
                                 tag,  contributions[k], 0};
  }
  ScratchDirectory scratch;
  verilated::WaveOptions wave;
  // The whole one-replica model: a scope filter would leave out the operator's units where the
  // operator is a hierarchy block (docs/design.md §4, "The operator verilated once").
  wave.path = scratch.file("replay.vcd");
  auto dut = verilated::make_processor(1, gating, 0);
  if (dut->wave_open()) dut->close_wave();  // an EMOCOSIM_WAVE dump is not this one
  dut->open_wave(wave, PeriodPs);

  LaneRun run;
  run.presented_phase = phase;
  EmotionReplay& out = run.replay;
  std::size_t next = 0;
  std::uint64_t trailing = 0;
  verilated::ResultBeat results;
  for (std::uint64_t cycle = 1; cycle <= ReplayCycleLimit && trailing <= TrailingCycles; ++cycle) {
    dut->present(nullptr);
    dut->set_out_ready(true);
    dut->settle();
    const bool presenting = next < beats.size() && (next > 0 || dut->observe().phase == phase);
    if (presenting) {
      dut->present(&beats[next]);
      dut->settle();
    }
    const bool taken = presenting && dut->in_ready();
    if (dut->out_valid()) {
      dut->read_results(results);
      if (results.slots[0].valid && !out.result_seen) {
        out.result_seen = true;
        out.es = results.slots[0].es;
        out.result_cycle = cycle;
      }
    }
    dut->tick();
    if (taken) ++next;
    if (out.result_seen) ++trailing;
  }
  dut->close_wave();
  dut.reset();

  const VcdDump dump = VcdDump::read(wave.path);
  const std::size_t n = contributions.size();
  out.taps.assign(n, StageValues{});
  for (std::size_t s = 0; s < UnitTaps; ++s) {
    const std::vector<std::uint64_t> at = rising_times(dump, UnitOf[s] + ".valid_o");
    for (std::size_t k = 0; k < n && k < at.size(); ++k)
      out.taps[k][s] = static_cast<std::uint32_t>(dump.value_at(UnitOf[s] + ".res_o", at[k]));
  }
  // The weight's result enters the accumulator in the cycle it is valid, beside the lane sum it
  // is added to (acc_a); the new sum leaves the adder AddSubLatency (14) cycles later.
  const std::vector<std::uint64_t> c_valid = rising_times(dump, UnitOf[UnitTaps - 1] + ".valid_o");
  for (std::size_t k = 0; k < n && k < c_valid.size(); ++k) {
    out.taps[k][static_cast<std::size_t>(Stage::LaneSum)] =
        static_cast<std::uint32_t>(dump.value_at(Operator + ".acc_a", c_valid[k]));
    out.taps[k][static_cast<std::size_t>(Stage::Accumulator)] = static_cast<std::uint32_t>(
        dump.value_at(Operator + ".lane_sum", c_valid[k] + Lanes * PeriodPs));
  }
  const std::vector<std::uint64_t> taken = rising_times(dump, Operator + ".valid_i");
  if (!taken.empty())
    out.lane = static_cast<int>(dump.value_at(Operator + ".in_lane_q", taken.front()));
  return run;
}

}  // namespace

EmotionReplay replay_emotion(const std::vector<Contribution>& contributions, int lane,
                             std::uint16_t tag, verilated::StageGating gating) {
  if (contributions.empty() || contributions.size() > MaxContributionsPerEmotion)
    throw std::invalid_argument("an emotion has 1 to 6 contributions, not " +
                                std::to_string(contributions.size()));
  if (lane < 0 || lane >= static_cast<int>(Lanes))
    throw std::invalid_argument("a lane is 0 to 13, not " + std::to_string(lane));
  // An idle processor takes a beat at once, into the lane of the phase it reaches the replicas
  // in; how many cycles that is after it is presented is the RTL's business (its FIFO-in stages),
  // so one run finds it out and, if the lane is not the one asked for, a second run corrects it.
  LaneRun run = run_alone(contributions, static_cast<unsigned>(lane), tag, gating);
  if (run.replay.lane >= 0 && run.replay.lane != lane) {
    const int lead = run.replay.lane - static_cast<int>(run.presented_phase);
    const int phase = ((lane - lead) % static_cast<int>(Lanes) + static_cast<int>(Lanes)) %
                      static_cast<int>(Lanes);
    run = run_alone(contributions, static_cast<unsigned>(phase), tag, gating);
  }
  return run.replay;
}

MismatchDiagnosis diagnose_mismatch(const EmotionMismatch& mismatch,
                                    const std::string& replay_command,
                                    verilated::StageGating gating) {
  MismatchDiagnosis d;
  d.mismatch = mismatch;
  d.replay_command = replay_command;
  try {
    const EmotionReplay replay = replay_emotion(
        mismatch.contributions, mismatch.lane >= 0 ? mismatch.lane : 0, mismatch.tag, gating);
    d.replayed = replay.result_seen;
    if (!replay.result_seen) {
      d.why_not_replayed =
          "alone it gave no result within " + std::to_string(ReplayCycleLimit) + " cycles";
      return d;
    }
    d.replay_es = replay.es;
    d.replay_lane = replay.lane;
    d.divergence = first_divergence(replay.taps, golden_stage_values(mismatch.contributions));
  } catch (const std::exception& e) {
    d.replayed = false;
    d.why_not_replayed = e.what();
  }
  return d;
}

MismatchExplainer replay_explainer(std::vector<std::vector<Contribution>> emotions,
                                   std::vector<int> lanes) {
  return [emotions = std::move(emotions), lanes = std::move(lanes)](const MismatchRecord& wrong) {
    EmotionMismatch m;
    m.emotion = wrong.emotion;
    m.emotion_id = wrong.emotion;
    m.replica = wrong.replica;
    m.lane = wrong.emotion < lanes.size() ? lanes[wrong.emotion] : -1;
    m.tag = wrong.tag;
    m.received = wrong.es;
    m.expected = wrong.expected;
    if (wrong.cycle) {
      // The RTL tests' dumps (EMOCOSIM_WAVE) run on the nominal clock.
      m.result_cycle = *wrong.cycle;
      m.result_time_s = static_cast<double>(*wrong.cycle * verilated::NominalPeriodPs) * 1e-12;
    }
    m.contributions = emotions.at(wrong.emotion);
    std::vector<std::string> lines = diagnosis_lines(diagnose_mismatch(m));
    lines.front() = "diagnosis: " + lines.front();
    return lines;
  };
}

}  // namespace emo::tb
