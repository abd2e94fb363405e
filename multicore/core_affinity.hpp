// SPDX-License-Identifier: Apache-2.0
// Pinning a worker thread to one CPU (sched_setaffinity, as the paper's partitioned system does)
// and asking for a real-time FIFO priority, with an honest account when either is refused.
#pragma once

#include <string>
#include <vector>

namespace emo::multicore {

// The CPUs this process may run on (its affinity mask), in ascending order.
std::vector<int> allowed_cpus();

struct PinOutcome {
  bool pinned = false;
  int cpu = -1;
  std::string error;  // why not, when not
};
// Pins the calling thread (sched_setaffinity with pid 0 acts on the calling thread on Linux).
PinOutcome pin_calling_thread(int cpu);

struct PriorityOutcome {
  bool realtime = false;  // SCHED_FIFO granted
  int priority = 0;
  std::string note;  // e.g. "SCHED_FIFO refused (Operation not permitted): normal priority"
};
// Asks SCHED_FIFO at `priority` for the calling thread; on refusal it stays SCHED_OTHER and says
// so.
PriorityOutcome request_fifo_priority(int priority);

// The CPU the calling thread is on right now.
int current_cpu();

}  // namespace emo::multicore
