// SPDX-License-Identifier: Apache-2.0
// Owns a Verilated model with clk_i / rst_ni / en_i, resets it, and advances it one clock
// period at a time. Inputs change while the clock is low; tick() makes one rising edge.
// With EMOCOSIM_WAVE set it dumps its waves (wave_dump.hpp), one nominal nanosecond a cycle.
#pragma once

#include <verilated.h>

#include <cstdint>
#include <memory>

#include "verilated/coverage.hpp"
#include "verilated/wave_dump.hpp"

namespace emo::verilated {

template <class Model>
class ClockedModel {
 public:
  explicit ClockedModel(const char* name)
      : ClockedModel(name, WaveOptions::from_environment(name)) {}

  ClockedModel(const char* name, const WaveOptions& wave)
      : context_(context_for(wave.enabled())),
        model_(std::make_unique<Model>(context_.get(), name)) {
    if (wave.enabled()) wave_.open(*model_, wave);
    model_->clk_i = 0;
    model_->en_i = 1;
    model_->valid_i = 0;
    // A reset edge, not a reset held from the first evaluation: the registers' asynchronous
    // reset branches run, so every flop starts from its reset value, as on the FPGA.
    model_->rst_ni = 1;
    model_->eval();
    model_->rst_ni = 0;
    model_->eval();
    model_->rst_ni = 1;
    model_->eval();
  }

  // Verilator 5.006 erases a model's scopes (the names its assertions report) from the thread's
  // current context, which is the context made last, not necessarily this model's: point it at
  // ours first, or two models alive at once leave one erasing from a context already gone.
  ~ClockedModel() {
    Verilated::threadContextp(context_.get());
    write_coverage(*context_);
  }
  ClockedModel(const ClockedModel&) = delete;
  ClockedModel& operator=(const ClockedModel&) = delete;

  Model& model() { return *model_; }
  const Model& model() const { return *model_; }

  void tick() {
    model_->clk_i = 1;
    model_->eval();
    wave_.sample(edges_, edges_ * NominalPeriodPs);
    model_->clk_i = 0;
    model_->eval();
    wave_.sample(edges_, edges_ * NominalPeriodPs + NominalPeriodPs / 2);
    ++edges_;
  }

  std::uint64_t edges() const { return edges_; }

 private:
  static constexpr std::uint64_t NominalPeriodPs = 1000;
  // Tracing costs eval time, so the context traces only when a dump is asked for.
  static std::unique_ptr<VerilatedContext> context_for(bool traced) {
    auto context = std::make_unique<VerilatedContext>();
    context->traceEverOn(traced);
    return context;
  }

  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Model> model_;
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
