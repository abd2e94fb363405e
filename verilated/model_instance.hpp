// SPDX-License-Identifier: Apache-2.0
// A Verilated model in a context of its own, brought up and taken down the one way every owner of
// a model in this project needs: the context traces only when a dump is asked for (tracing costs
// evaluation time), the inputs are set idle by the owner, then one reset edge; at the end the
// model's coverage is written (coverage.hpp) and its scopes erased from its own context.
#pragma once

#include <verilated.h>

#include <memory>

#include "verilated/coverage.hpp"

namespace emo::verilated {

template <class Model>
class ModelInstance {
 public:
  struct Options {
    bool traced = false;
    bool fatal_on_error = true;  // false: a failed assertion is counted, not fatal
  };

  // `set_idle(model)` gives every input but rst_ni its idle value before the reset edge.
  template <class SetIdle>
  ModelInstance(const char* name, Options options, SetIdle set_idle)
      : context_(std::make_unique<VerilatedContext>()) {
    context_->traceEverOn(options.traced);
    context_->fatalOnError(options.fatal_on_error);
    model_ = std::make_unique<Model>(context_.get(), name);
    set_idle(*model_);
    // A reset edge, not a reset held from the first evaluation: the registers' asynchronous
    // reset branches run, so every flop starts from its reset value, as on the FPGA. Two pulses:
    // an operator hierarchy block (docs/design.md §4, "The operator verilated once") takes
    // rst_ni through its wrapper's edge process, which passes it on only from the first edge
    // after the block exists, so the first pulse only raises the block's rst_ni.
    model_->rst_ni = 1;
    model_->eval();
    for (int pulse = 0; pulse < 2; ++pulse) {
      model_->rst_ni = 0;
      model_->eval();
      model_->rst_ni = 1;
      model_->eval();
    }
  }

  // Verilator 5.006 erases a model's scopes (the names its assertions report) from the thread's
  // current context, which is the context made last, not necessarily this model's: point it at
  // ours first, or two models alive at once leave one erasing from a context already gone.
  // final() runs the final blocks: those of the operator's hierarchy-block wrappers free the
  // operator models inside (docs/design.md §4, "The operator verilated once").
  ~ModelInstance() {
    Verilated::threadContextp(context_.get());
    write_coverage(*context_);
    model_->final();
    model_.reset();
  }
  ModelInstance(const ModelInstance&) = delete;
  ModelInstance& operator=(const ModelInstance&) = delete;

  Model& model() { return *model_; }
  const Model& model() const { return *model_; }
  VerilatedContext& context() { return *context_; }
  const VerilatedContext& context() const { return *context_; }

 private:
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Model> model_;
};

}  // namespace emo::verilated
