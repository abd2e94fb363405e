#include "latency_check.hpp"

#include "Vemo_contribution.h"
#include "Vemo_operator.h"
#include "Vemo_tanh.h"
#include "Vemo_tanh_param.h"
#include "clocked_model.hpp"
#include "emo_pkg_constants.hpp"
#include "processor_driver.hpp"
#include "processor_run.hpp"
#include "stall_pattern.hpp"

namespace emo::cosim {

namespace {

const Contribution Probe{0x3F000000u, 0x3E800000u, 0x40A00000u, 0x3DCCCCCDu, 0x3FC00000u, 0x3F400000u};

template <class Model>
void drive(Model& m) {
  m.a_i = Probe.a;
  m.x0_i = Probe.x0;
  m.dx_i = Probe.dx;
  m.y0_i = Probe.y0;
  m.dy_i = Probe.dy;
  if constexpr (!std::is_same_v<Model, Vemo_tanh_param>) m.w_i = Probe.w;
}

int processor_latency(int replicas) {
  auto dut = tb::make_processor(replicas);
  Beat beat;
  for (int r = 0; r < replicas; ++r) beat.slots[r] = {true, true, true, static_cast<std::uint16_t>(r), Probe};
  tb::ProcessorRunStats stats;
  const auto results = tb::run_beats(*dut, {beat}, static_cast<std::size_t>(replicas),
                                     [](std::uint64_t) { return true; }, [](std::uint64_t) { return true; },
                                     stats, 1000);
  if (results.size() != static_cast<std::size_t>(replicas)) return -1;
  return static_cast<int>(results.front().cycle - 1);
}

}  // namespace

std::vector<LatencyCheck> measure_latencies(int replicas) {
  using tb::always_enabled;
  using tb::measure_latency;
  std::vector<LatencyCheck> out;
  out.push_back({"emo_tanh", 56, measure_latency<Vemo_tanh>([](Vemo_tanh& m) { m.u_i = 0x3F000000u; }, always_enabled)});
  out.push_back({"emo_tanh_param", 106, measure_latency<Vemo_tanh_param>(drive<Vemo_tanh_param>, always_enabled)});
  out.push_back({"emo_contribution", 117, measure_latency<Vemo_contribution>(drive<Vemo_contribution>, always_enabled)});
  out.push_back({"emo_operator", 131, measure_latency<Vemo_operator>(
                                           [](Vemo_operator& m) {
                                             drive(m);
                                             m.first_i = 1;
                                             m.last_i = 1;
                                           },
                                           always_enabled)});
  out.push_back({"emo_processor (R=" + std::to_string(replicas) + ")",
                 static_cast<int>(ProcessorLatencyCycles), processor_latency(replicas)});
  return out;
}

}  // namespace emo::cosim
