// SPDX-License-Identifier: Apache-2.0
#include "verilated/rtl_constants.hpp"

#include "Vemo_operator_emo_pkg.h"
#include "core/beat.hpp"
#include "core/parameter_table.hpp"

namespace emo::verilated {

static_assert(Vemo_operator_emo_pkg::Lanes == static_cast<unsigned>(Lanes),
              "core/beat.hpp's Lanes is the RTL's interleave (emo_pkg::Lanes)");
static_assert(Vemo_operator_emo_pkg::MaxReplicas == static_cast<unsigned>(MaxReplicas),
              "core/beat.hpp's MaxReplicas is the RTL's (emo_pkg::MaxReplicas)");

static_assert(Vemo_operator_emo_pkg::DefaultTableDepth == MaxTableDepth,
              "core/parameter_table.hpp's MaxTableDepth is the processor's table "
              "(emo_pkg::DefaultTableDepth)");

std::uint64_t processor_latency_cycles() { return Vemo_operator_emo_pkg::ProcessorLatency; }
std::uint64_t compact_processor_latency_cycles() {
  return Vemo_operator_emo_pkg::CompactProcessorLatency;
}

}  // namespace emo::verilated
