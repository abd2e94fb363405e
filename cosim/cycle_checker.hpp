// SPDX-License-Identifier: Apache-2.0
// The platform's checker, a component of its own: when the CC has an attention cycle's answer, it
// reads the result records that arrived in host memory, checks them against the golden model by
// (replica, tag) (tb::ResultChecker) and accounts the cycle's time and utilization
// (account_cycle), one CycleReport a cycle (docs/design.md §6).
#pragma once

#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "cosim/host_cc.hpp"
#include "cosim/host_memory.hpp"
#include "cosim/platform_config.hpp"
#include "cosim/processor_model.hpp"

namespace emo::cosim {

class CycleChecker {
 public:
  // `diagnose_count`: how many of a cycle's wrong results to gather the facts of for a diagnosis.
  CycleChecker(const HostMemory& memory, int replicas, double budget_s, double required_mops,
               sc_core::sc_time clock_period, std::size_t diagnose_count);

  // `record.plan.results` is consumed; `processor` is what the processor did in this cycle.
  void close_cycle(const AttentionCycle& cycle, CycleRecord& record,
                   const ProcessorStats& processor);

  const std::vector<CycleReport>& reports() const { return reports_; }
  std::vector<CycleReport> take_reports() { return std::move(reports_); }
  // Contributions the processor took in the cycles closed so far.
  std::uint64_t slots_closed() const { return slots_closed_; }

 private:
  const HostMemory& memory_;
  int replicas_;
  double budget_s_, required_mops_;
  sc_core::sc_time clock_period_;
  std::size_t diagnose_count_;
  std::vector<CycleReport> reports_;
  std::uint64_t slots_closed_ = 0;
};

}  // namespace emo::cosim
