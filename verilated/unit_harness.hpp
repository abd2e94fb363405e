// SPDX-License-Identifier: Apache-2.0
// Drives one Verilated binary32 unit (fp_addsub, fp_mul, fp_div, fp_exp) cycle by cycle.
//
// Inputs change while the clock is low; a rising edge samples them. Results are taken only
// after an edge at which en_i was high, since a stalled edge holds the output register and
// leaves the previous result on res_o.
#pragma once

#include <cstdint>
#include <vector>

#include "Vfp_addsub.h"
#include "Vfp_div.h"
#include "Vfp_exp.h"
#include "Vfp_mul.h"
#include "golden/fp_ops.hpp"
#include "paper/latencies.hpp"
#include "verilated/clocked_model.hpp"

namespace emo::verilated {

// One operation presented to a unit; b and sub are ignored by units that lack them.
struct FpOperands {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  bool sub = false;
};

// How each unit's ports take operands, its latency from the paper's Table 5, and its golden model.
// The multiplier and the divider take two operands the same way.
struct TwoOperandPorts {
  template <class Model>
  static void drive(Model& m, const FpOperands& op) {
    m.a_i = op.a;
    m.b_i = op.b;
  }
};

struct AddSubUnit {
  using Model = Vfp_addsub;
  static constexpr const char* Name = "fp_addsub";
  static constexpr int PaperLatency = paper::PaperAddSubLatency;
  static void drive(Model& m, const FpOperands& op) {
    m.a_i = op.a;
    m.b_i = op.b;
    m.sub_i = op.sub;
  }
  static std::uint32_t golden(const FpOperands& op) {
    return op.sub ? golden::fp_sub(op.a, op.b) : golden::fp_add(op.a, op.b);
  }
};

struct MulUnit : TwoOperandPorts {
  using Model = Vfp_mul;
  static constexpr const char* Name = "fp_mul";
  static constexpr int PaperLatency = paper::PaperMulLatency;
  static std::uint32_t golden(const FpOperands& op) { return golden::fp_mul(op.a, op.b); }
};

struct DivUnit : TwoOperandPorts {
  using Model = Vfp_div;
  static constexpr const char* Name = "fp_div";
  static constexpr int PaperLatency = paper::PaperDivLatency;
  static std::uint32_t golden(const FpOperands& op) { return golden::fp_div(op.a, op.b); }
};

struct ExpUnit {
  using Model = Vfp_exp;
  static constexpr const char* Name = "fp_exp";
  static constexpr int PaperLatency = paper::PaperExpLatency;
  static void drive(Model& m, const FpOperands& op) { m.a_i = op.a; }
  static std::uint32_t golden(const FpOperands& op) { return golden::fp_exp(op.a); }
};

template <class Unit>
class UnitHarness : public ClockedModel<typename Unit::Model> {
 public:
  UnitHarness() : ClockedModel<typename Unit::Model>(Unit::Name) {}

  // Feeds `ops` one per enabled cycle and returns the results in order; `enable()` gives each
  // cycle's en_i.
  template <class EnableSource>
  std::vector<std::uint32_t> stream(const std::vector<FpOperands>& ops, EnableSource&& enable) {
    auto& m = this->model();
    std::vector<std::uint32_t> results;
    results.reserve(ops.size());
    std::size_t next = 0;
    while (results.size() < ops.size()) {
      const bool en = enable();
      m.en_i = en;
      m.valid_i = next < ops.size();
      if (next < ops.size()) Unit::drive(m, ops[next]);
      this->tick();
      if (!en) continue;
      if (next < ops.size()) ++next;
      if (m.valid_o) results.push_back(m.res_o);
    }
    m.valid_i = 0;
    m.en_i = 1;
    return results;
  }
};

}  // namespace emo::verilated
