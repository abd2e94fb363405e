#include "verilated/rtl_constants.hpp"

#include "Vemo_operator_emo_pkg.h"
#include "core/beat.hpp"

namespace emo::verilated {

static_assert(Vemo_operator_emo_pkg::Lanes == static_cast<unsigned>(Lanes),
              "core/beat.hpp's Lanes is the RTL's interleave (emo_pkg::Lanes)");
static_assert(Vemo_operator_emo_pkg::MaxReplicas == static_cast<unsigned>(MaxReplicas),
              "core/beat.hpp's MaxReplicas is the RTL's (emo_pkg::MaxReplicas)");

std::uint64_t processor_latency_cycles() { return Vemo_operator_emo_pkg::ProcessorLatency; }

}  // namespace emo::verilated
