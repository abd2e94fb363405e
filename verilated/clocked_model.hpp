// SPDX-License-Identifier: Apache-2.0
// Owns a Verilated model with clk_i / rst_ni / en_i, resets it, and advances it one clock
// period at a time. Inputs change while the clock is low; tick() makes one rising edge.
// With EMOCOSIM_WAVE set it dumps its waves (wave_dump.hpp), one nominal nanosecond a cycle.
#pragma once

#include <verilated.h>

#include <cstdint>

#include "verilated/model_instance.hpp"
#include "verilated/wave_dump.hpp"

namespace emo::verilated {

template <class Model>
class ClockedModel {
 public:
  explicit ClockedModel(const char* name)
      : ClockedModel(name, WaveOptions::from_environment(name)) {}

  ClockedModel(const char* name, const WaveOptions& wave)
      : instance_(name, {wave.enabled()}, [](Model& m) {
          m.clk_i = 0;
          m.en_i = 1;
          m.valid_i = 0;
        }) {
    if (wave.enabled()) wave_.open(instance_.model(), wave);
  }
  ClockedModel(const ClockedModel&) = delete;
  ClockedModel& operator=(const ClockedModel&) = delete;

  Model& model() { return instance_.model(); }
  const Model& model() const { return instance_.model(); }

  void tick() {
    Model& m = instance_.model();
    m.clk_i = 1;
    m.eval();
    wave_.sample(edges_, edges_ * NominalPeriodPs);
    m.clk_i = 0;
    m.eval();
    wave_.sample(edges_, edges_ * NominalPeriodPs + NominalPeriodPs / 2);
    ++edges_;
  }

  std::uint64_t edges() const { return edges_; }

 private:
  ModelInstance<Model> instance_;
  WaveDump wave_;
  std::uint64_t edges_ = 0;
};

// Register stages from input to output, counted in enabled edges: `present(model)` sets the
// operand; the edge that samples valid_i counts as the first, and the latency is the count at
// which valid_o is first seen high. Returns -1 when nothing comes out within `limit` edges.
template <class Model, class Present, class EnableSource>
int measure_latency(Present&& present, EnableSource&& enable, int limit = 400) {
  ClockedModel<Model> h("latency");
  auto& m = h.model();
  present(m);
  int enabled_edges = 0;
  bool sampled = false;
  while (enabled_edges < limit) {
    const bool en = enable();
    m.en_i = en;
    m.valid_i = !sampled;
    h.tick();
    if (!en) continue;
    sampled = true;
    ++enabled_edges;
    if (m.valid_o) return enabled_edges;
  }
  return -1;
}

}  // namespace emo::verilated
