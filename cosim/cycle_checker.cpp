// SPDX-License-Identifier: Apache-2.0
#include "cosim/cycle_checker.hpp"

#include <algorithm>

#include "core/result_record.hpp"
#include "cosim/mismatch_triage.hpp"
#include "cosim/report.hpp"
#include "tb/result_checker.hpp"

namespace emo::cosim {

CycleChecker::CycleChecker(const HostMemory& memory, int replicas, double budget_s,
                           double required_mops, sc_core::sc_time clock_period,
                           std::size_t diagnose_count)
    : memory_(memory),
      replicas_(replicas),
      budget_s_(budget_s),
      required_mops_(required_mops),
      clock_period_(clock_period),
      diagnose_count_(diagnose_count) {}

void CycleChecker::close_cycle(const AttentionCycle& cycle, CycleRecord& record,
                               const ProcessorStats& processor) {
  tb::ResultChecker checker(cycle, std::move(record.plan.results));
  const std::size_t records =
      std::min<std::size_t>(memory_.bytes_written() / ResultRecordBytes, cycle.emotion_count());
  checker.check_records(memory_.bytes().data(), records);
  reports_.push_back(
      account_cycle(cycle, record, checker, processor, replicas_, budget_s_, required_mops_));
  if (checker.scoreboard().mismatched() != 0) {
    reports_.back().mismatch_facts =
        mismatch_facts(cycle, record.index, record.plan.schedule, checker.scoreboard(), processor,
                       clock_period_, diagnose_count_);
  }
  slots_closed_ += processor.slots_used;
}

}  // namespace emo::cosim
