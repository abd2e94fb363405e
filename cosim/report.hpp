// SPDX-License-Identifier: Apache-2.0
// The end-of-run report: in words for a terminal, and as JSON for scripts.
#pragma once

#include <ostream>
#include <string>
#include <systemc>

#include "cosim/host_cc.hpp"
#include "cosim/platform_config.hpp"
#include "cosim/processor_model.hpp"
#include "tb/result_checker.hpp"

namespace emo::cosim {

struct RunContext {
  std::string source;    // the trace file or the scenario name
  std::string scenario;  // the scenario, when known
  std::string platform;  // the preset's name, or device/link
  std::uint64_t seed = 0;
  bool seeded = false;
};

// One cycle's figures from what the CC recorded, what the checker found and what the processor
// did: t_e (first byte to last result), MOPS, the budget, slot and link utilization.
CycleReport account_cycle(const AttentionCycle& cycle, const CycleRecord& record,
                          const tb::ResultChecker& checker, const ProcessorStats& processor,
                          int replicas, double budget_s, double required_mops);

// A SystemC report as one line: "SystemC error (<message type>): <message>".
std::string systemc_report_line(const sc_core::sc_report& report);

void print_report(std::ostream& out, const RunContext& context, const PlatformReport& report);
std::string report_json(const RunContext& context, const PlatformReport& report);

}  // namespace emo::cosim
