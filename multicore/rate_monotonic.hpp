// SPDX-License-Identifier: Apache-2.0
// Rate-monotonic priorities (paper §4.3: "each core implements a Rate Monotonic Scheduler").
//
// RM gives every periodic process a fixed priority from its period alone, the shorter period
// the higher. The emotional processes of one scenario all run at its attention cycle Ta, so they
// all get the same priority: on each core RM then means one real-time priority level, and the
// core's processes run in the order Worst Fit assigned them, each to completion, every period.
// The functions below are general so that a mix of periods (e.g. an agent whose emotions are
// evaluated at several rates) gets the textbook order.
#pragma once

#include <cstdint>
#include <vector>

namespace emo::multicore {

struct PeriodicProcess {
  std::uint32_t process = 0;
  double period_s = 0;
};

// The order in which a core's dispatcher runs jobs released at the same instant: shorter period
// first; equal periods keep their given (assignment) order.
std::vector<std::uint32_t> rate_monotonic_order(const std::vector<PeriodicProcess>& processes);

// The SCHED_FIFO priority for a period among `periods`: the distinct periods are ranked, the
// shortest gets `highest`, each longer one the next lower level, never below `lowest`.
int rate_monotonic_priority(double period_s, const std::vector<double>& periods, int lowest,
                            int highest);

// Liu and Layland's sufficient bound for n periodic processes under RM: n (2^(1/n) - 1).
double liu_layland_bound(std::size_t processes);

}  // namespace emo::multicore
