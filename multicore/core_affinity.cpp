// SPDX-License-Identifier: Apache-2.0
#include "multicore/core_affinity.hpp"

#include <sched.h>

#include <cerrno>
#include <cstring>

namespace emo::multicore {

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
  }
  return cpus;
}

PinOutcome pin_calling_thread(int cpu) {
  PinOutcome outcome;
  outcome.cpu = cpu;
  if (cpu < 0 || cpu >= CPU_SETSIZE) {
    outcome.error = "CPU " + std::to_string(cpu) + " is out of range";
    return outcome;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0) {
    outcome.error = "sched_setaffinity(CPU " + std::to_string(cpu) + "): " + std::strerror(errno);
    return outcome;
  }
  outcome.pinned = true;
  return outcome;
}

PriorityOutcome request_fifo_priority(int priority) {
  PriorityOutcome outcome;
  sched_param param{};
  param.sched_priority = priority;
  // pid 0: the calling thread (Linux schedules threads, not processes).
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    outcome.note = std::string("SCHED_FIFO refused (") + std::strerror(errno) +
                   "): normal priority (SCHED_OTHER)";
    return outcome;
  }
  outcome.realtime = true;
  outcome.priority = priority;
  outcome.note = "SCHED_FIFO priority " + std::to_string(priority);
  return outcome;
}

int current_cpu() { return sched_getcpu(); }

}  // namespace emo::multicore
