// SPDX-License-Identifier: Apache-2.0
// Where the sweep's and the report's co-simulation points and the regression's suite x seed runs
// go: on this machine (the job pool, the default) or as one Slurm job array on a cluster whose
// nodes share the build and output folders. The tools plan their runs as Jobs, hand them to a
// launcher and collect the file each run leaves (JSON, gtest XML), the same way whichever
// launcher ran them.
#pragma once

#include <boost/program_options.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "evaluation/jobs/job_pool.hpp"

namespace emo::evaluation {

struct LauncherOptions {
  std::string kind = "local";    // --launcher: local or slurm
  std::string slurm_partition;   // --slurm-partition (empty: the cluster's default)
  unsigned slurm_max_tasks = 0;  // --slurm-max-tasks: the array's %N (0: as many as Slurm gives)
  std::string slurm_args;        // --slurm-args: more sbatch options, split at blanks
};

// --launcher, --slurm-partition, --slurm-max-tasks, --slurm-args, bound to `o`.
void add_launcher_options(boost::program_options::options_description& options, LauncherOptions& o);

// Throws boost::program_options::error for an unknown launcher or a --slurm-* option without
// --launcher slurm (which would otherwise be ignored without a word).
void check_launcher_options(const LauncherOptions& o);

class Launcher {
 public:
  virtual ~Launcher() = default;
  // Runs every job and returns the results in the jobs' order; `on_done` is called as each ends.
  // A job that failed is a result, not an exception: the others' outputs stay where they are.
  // Throws std::runtime_error when the jobs could not be started at all (sbatch refused them).
  virtual std::vector<JobResult> run(
      const std::vector<Job>& jobs,
      const std::function<void(std::size_t, const JobResult&)>& on_done) = 0;
  // "2 at a time on this machine", "a Slurm job array on partition emo, at most 4 at a time".
  virtual std::string description() const = 0;
};

// `parallel` is the local pool's width; `work_dir` is where a Slurm array's task files go (a
// folder the cluster's nodes see, emptied at each run) and `job_name` its name in squeue. Throws
// std::runtime_error when Slurm's sbatch is not on PATH, so that a run is refused before anything
// of it starts.
std::unique_ptr<Launcher> make_launcher(const LauncherOptions& o, unsigned parallel,
                                        const std::string& work_dir, const std::string& job_name);

// One line on stderr for each job that did not succeed, "<tool>: <name> failed (exit 1; slurm
// job 812, task 3); see <log>"; true when none failed.
bool report_failures(const std::string& tool, const std::vector<Job>& jobs,
                     const std::vector<JobResult>& results);

}  // namespace emo::evaluation
