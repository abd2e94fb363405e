// SPDX-License-Identifier: Apache-2.0
#include "cosim/latency_check.hpp"

#include "Vemo_contribution.h"
#include "Vemo_operator.h"
#include "Vemo_tanh.h"
#include "Vemo_tanh_param.h"
#include "cosim/processor_timing.hpp"
#include "tb/latency_probe.hpp"
#include "tb/stall_pattern.hpp"
#include "verilated/clocked_model.hpp"

namespace emo::cosim {

namespace {

int processor_latency(int replicas, bool compact) {
  const auto results = tb::run_probe_beat(replicas, tb::ProbeContribution, compact);
  if (results.size() != static_cast<std::size_t>(replicas)) return -1;
  return static_cast<int>(results.front().cycle - 1);
}

}  // namespace

std::vector<LatencyCheck> measure_latencies(int replicas) {
  using namespace tb;
  auto drive = [](auto& m) { drive_contribution(m, ProbeContribution); };
  std::vector<LatencyCheck> out;
  out.push_back({"emo_tanh", PaperTanhLatency,
                 verilated::measure_latency<Vemo_tanh>(
                     [](Vemo_tanh& m) { m.u_i = ProbeContribution.a; }, always_enabled)});
  out.push_back({"emo_tanh_param", PaperTanhParamLatency,
                 verilated::measure_latency<Vemo_tanh_param>(drive, always_enabled)});
  out.push_back({"emo_contribution", PaperContributionLatency,
                 verilated::measure_latency<Vemo_contribution>(drive, always_enabled)});
  out.push_back({"emo_operator", PaperOperatorLatency,
                 verilated::measure_latency<Vemo_operator>(
                     [&](Vemo_operator& m) {
                       drive(m);
                       m.first_i = 1;
                       m.last_i = 1;
                     },
                     always_enabled)});
  out.push_back({"emo_processor (R=" + std::to_string(replicas) + ")",
                 static_cast<int>(verilated::processor_latency_cycles()),
                 processor_latency(replicas, false)});
  out.push_back({"compact beat", static_cast<int>(verilated::compact_processor_latency_cycles()),
                 processor_latency(replicas, true)});
  return out;
}

}  // namespace emo::cosim
