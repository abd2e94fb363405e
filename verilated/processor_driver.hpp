// SPDX-License-Identifier: Apache-2.0
// A cycle-level handle on a Verilated emo_processor, chosen by replica count at run time.
//
// Each cycle: present the inputs (a beat or none, out_ready, en), settle(), read in_ready /
// out_valid / the output beat to decide the handshakes, then tick() for the rising edge. A
// handshake seen high before tick() happens at that edge.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/beat.hpp"
#include "core/parameter_table.hpp"
#include "verilated/wave_dump.hpp"

namespace emo::verilated {

struct ResultSlot {
  bool valid = false;
  std::uint16_t tag = 0;
  std::uint32_t es = 0;
};

struct ResultBeat {
  std::array<ResultSlot, MaxReplicas> slots;
};

struct ProcessorObservation {
  bool stall = false;      // the replicas held this cycle: FIFO-out full
  unsigned in_level = 0;   // beats in FIFO-in
  unsigned out_level = 0;  // beats in FIFO-out
  unsigned phase = 0;      // the lane the replicas take next
};

// Words that the simulation around the processor carries into its waveform dump, beside the
// processor's own signals: verilated/sv/emo_processor_probe's probe_i, one 32-bit signal a word
// (probe_i[0] ... probe_i[ProbeWords-1]). What each word means is the caller's to say; the
// platform's words are named in cosim/platform_probe.hpp.
inline constexpr std::size_t ProbeWords = 13;  // emo_processor_probe's ProbeWords
using ProbeVector = std::array<std::uint32_t, ProbeWords>;

class ProcessorDriver {
 public:
  virtual ~ProcessorDriver() = default;
  // The replicas in use, and the model's own count: a count without a model of its own runs on a
  // larger model whose other replicas are held idle (their slots are never valid).
  virtual int replicas() const = 0;
  virtual int model_replicas() const = 0;
  virtual void present(const Beat* beat) = 0;  // nullptr: in_valid low
  // One entry of the parameter table, written at the next tick() (core/parameter_table.hpp).
  virtual void write_table(std::uint16_t index, const ParameterTuple& entry) = 0;
  virtual void set_out_ready(bool ready) = 0;
  virtual void settle() = 0;  // evaluate combinational outputs
  virtual bool in_ready() const = 0;
  virtual bool out_valid() const = 0;
  virtual void read_results(ResultBeat& beat) const = 0;
  virtual ProcessorObservation observe() const = 0;
  // One rising edge at `rise_time_ps`, clock low again half a period later (the times only
  // matter to a waveform dump).
  virtual void tick_at(std::uint64_t rise_time_ps) = 0;
  void tick() { tick_at(cycles_ * period_ps_); }
  std::uint64_t cycles() const { return cycles_; }

  // Waveforms: open a dump with a clock period for its time axis; the window's cycles count
  // rising edges since reset, its times are the rise times given to tick_at().
  virtual void open_wave(const WaveOptions& options, std::uint64_t period_ps) = 0;
  virtual bool wave_open() const = 0;
  virtual void close_wave() = 0;
  virtual void set_probe(const ProbeVector& probe) = 0;

 protected:
  std::uint64_t cycles_ = 0;
  std::uint64_t period_ps_ = NominalPeriodPs;
};

// The replica counts this build has models for (CMake's EMO_PROCESSOR_REPLICAS).
const std::vector<int>& built_replica_counts();

// Where a processor's dump holds replica `replica`'s operator: the scope of its ports, and the
// scope its units and registers sit in. The two differ when the operator is verilated as one
// hierarchy block (docs/design.md §4, "The operator verilated once"), whose own top is a scope
// under u_operator; they are the same in a flat model (the coverage build).
std::string operator_ports_scope(int replica);
std::string operator_units_scope(int replica);
// Every count a processor can be made with: 1 to the largest built. One without a model of its own
// runs on the smallest larger model, the replicas beyond it idle, which gives the same results on
// the same cycles as a model of its own (tests/test_emo_rtl.cpp, EmoProcessorSizeClass).
std::vector<int> runnable_replica_counts();

// Whether the units' stages skip their logic on bubbles (the RTL as built, hdl/fp_pkg.sv) or
// compute on every enabled cycle (the reference model the suite compares it with).
enum class StageGating { Gated, Ungated };

// A processor with `replicas` replicas in use, out of reset, on the model with `model_replicas`
// replicas (0: the count's own model, or else the smallest larger one). Throws
// std::invalid_argument naming the built counts when no model can run it. With EMOCOSIM_WAVE set
// it dumps its waves.
std::unique_ptr<ProcessorDriver> make_processor(int replicas,
                                                StageGating gating = StageGating::Gated,
                                                int model_replicas = 0);
// The replica count of the one ungated model in the build.
int ungated_replica_count();

}  // namespace emo::verilated
