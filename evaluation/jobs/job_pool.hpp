// SPDX-License-Identifier: Apache-2.0
// Runs independent command lines as child processes, at most `parallel` at a time (the sweep's
// and the report's co-simulation points: each emocosim run elaborates its own SystemC design,
// so separate processes are the only way to run them side by side).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace emo::evaluation {

struct Job {
  std::string name;               // for progress lines
  std::vector<std::string> argv;  // argv[0] is the program
  std::string log_path;           // stdout and stderr of the child go here (truncated)
  double cost = 0;                // its expected run time, in any unit: costliest start first
};

struct JobResult {
  std::string name;
  int exit_status = -1;  // the child's exit status; -1 if it could not start or was killed
  std::string failure;   // "killed by signal 9", "cannot start: ..." when it did not exit normally
  double wall_s = 0;
  std::string where;  // where it ran when not on this machine: "slurm job 812, task 3"
};

// Why a job did not succeed, for its error line: its failure, or "exit N"; empty when it did.
std::string failure_text(const JobResult& r);

// Runs every job, starting the next as soon as one ends, the costliest first (ties in the jobs'
// order) so that the slots finish close together, and returns the results in the jobs' order.
// `on_done` (optional) is called in the parent as each job ends, with its index.
std::vector<JobResult> run_jobs(
    const std::vector<Job>& jobs, unsigned parallel,
    const std::function<void(std::size_t, const JobResult&)>& on_done = {});

}  // namespace emo::evaluation
