// SPDX-License-Identifier: Apache-2.0
// The probe that the RTL tests and emocosim's pre-run check both drive into the Verilated units
// to count their latencies. The figures the counts are held to are the paper's
// (paper/latencies.hpp), not emo_pkg's: the RTL's constants are what is being checked.
#pragma once

#include <type_traits>
#include <utility>
#include <vector>

#include "golden/emotion_model.hpp"
#include "paper/latencies.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"

namespace emo::tb {

using paper::PaperContributionLatency;
using paper::PaperOperatorLatency;
using paper::PaperTanhLatency;
using paper::PaperTanhParamLatency;
// emo_processor adds one register stage in FIFO-in and one in FIFO-out (docs/design.md §4).
inline constexpr int ProcessorFifoStages = 2;

inline const Contribution ProbeContribution{0x3F000000u, 0x3E800000u, 0x40A00000u,
                                            0x3DCCCCCDu, 0x3FC00000u, 0x3F400000u};

// emo_tanh_param has no weight input; the units after it do.
template <class Model, class = void>
struct HasWeightPort : std::false_type {};
template <class Model>
struct HasWeightPort<Model, std::void_t<decltype(std::declval<Model&>().w_i)>> : std::true_type {};

template <class Model>
void drive_contribution(Model& m, const Contribution& c) {
  m.a_i = c.a;
  m.x0_i = c.x0;
  m.dx_i = c.dx;
  m.y0_i = c.y0;
  m.dy_i = c.dy;
  if constexpr (HasWeightPort<Model>::value) m.w_i = c.w;
}

// One beat with `c` as a one-contribution emotion in every replica's slot (tag = replica), run
// through a fresh processor with nothing held back: every result with the edge it left at (the
// beat is taken at edge 1).
// In the compact form the contribution's parameters are first written to table entry 0 (table
// writes are edges before the beat's, so the beat is still taken at edge 1 of the count).
inline std::vector<verilated::ProcessorResult> run_probe_beat(
    int replicas, const Contribution& c = ProbeContribution, bool compact = false) {
  auto dut = verilated::make_processor(replicas);
  if (compact) {
    dut->write_table(0, parameters_of(c));
    dut->present(nullptr);
    dut->settle();
    dut->tick();
  }
  Beat beat;
  beat.compact = compact;
  for (int r = 0; r < replicas; ++r) {
    beat.slots[r] = {
        true, true, true, static_cast<std::uint16_t>(r), compact ? Contribution{c.a} : c, 0};
  }
  verilated::ProcessorRunStats stats;
  return verilated::run_beats(
      *dut, {beat}, static_cast<std::size_t>(replicas), [](std::uint64_t) { return true; },
      [](std::uint64_t) { return true; }, stats, 1000);
}

}  // namespace emo::tb
