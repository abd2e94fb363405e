// SPDX-License-Identifier: Apache-2.0
#include "cosim/platform_probe_sampler.hpp"

#include "cosim/host_cc.hpp"
#include "cosim/link.hpp"
#include "cosim/mailbox.hpp"
#include "cosim/result_engine.hpp"
#include "cosim/stream_engine.hpp"
#include "cosim/sys_regs.hpp"

namespace emo::cosim {

verilated::ProbeVector PlatformProbeSampler::operator()(const sc_core::sc_time& t) const {
  verilated::ProbeVector p{};
  auto set = [&p](PlatformProbe word, std::uint64_t value) {
    p[probe_index(word)] = static_cast<std::uint32_t>(value);
  };
  const Link::Activity a = link_.downstream_activity(t);
  set(PlatformProbe::AttentionCycle, host_.current_cycle());
  set(PlatformProbe::CycleActive, host_.cycle_active());
  set(PlatformProbe::LinkBusy, a.busy);
  set(PlatformProbe::LinkInFlight, a.in_flight_bytes);
  set(PlatformProbe::RxLevel, stream_.rx_level());
  set(PlatformProbe::BeatsDelivered, stream_.beats_delivered());
  set(PlatformProbe::ResultsWritten, results_.results_written());
  set(PlatformProbe::MboxCmdStatus, command_mailbox_.status());
  set(PlatformProbe::MboxCmdCommand, command_mailbox_.command());
  set(PlatformProbe::MboxRespStatus, response_mailbox_.status());
  set(PlatformProbe::MboxRespCommand, response_mailbox_.command());
  set(PlatformProbe::FwState, sys_.firmware_state());
  set(PlatformProbe::FwCommand, sys_.firmware_command());
  return p;
}

}  // namespace emo::cosim
