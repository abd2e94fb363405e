// SPDX-License-Identifier: Apache-2.0
#include "evaluation/jobs/launcher.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/atomic_file.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace emo::evaluation {

void add_launcher_options(po::options_description& options, LauncherOptions& o) {
  options.add_options()("launcher", po::value(&o.kind)->default_value(o.kind),
                        "where the runs go: local (this machine, --jobs at a time) or slurm (one "
                        "sbatch job array, a task per run; "
                        "the cluster's nodes must share the build and output folders)")(
      "slurm-partition", po::value(&o.slurm_partition),
      "with --launcher slurm: the partition (default: the cluster's)")(
      "slurm-max-tasks", po::value(&o.slurm_max_tasks)->default_value(0),
      "with --launcher slurm: array tasks at a time, the %N of --array (0: as many as Slurm "
      "gives)")(
      "slurm-args", po::value(&o.slurm_args),
      "with --launcher slurm: more sbatch options, split at blanks, e.g. \"--time=30 --mem=2G\"");
}

void check_launcher_options(const LauncherOptions& o) {
  if (o.kind != "local" && o.kind != "slurm")
    throw po::error("--launcher '" + o.kind + "': not local or slurm");
  if (o.kind == "slurm") {
    // These are how the launcher finds its tasks and their outputs; given again, sbatch would take
    // the user's and the launcher would wait for files that never come.
    std::istringstream words(o.slurm_args);
    for (std::string w; words >> w;) {
      for (const auto& [long_name, short_name] :
           {std::pair{"--array", "-a"}, std::pair{"--output", "-o"}, std::pair{"--chdir", "-D"},
            std::pair{"--wait", "-W"}, std::pair{"--parsable", ""}}) {
        const std::string l = long_name, sh = short_name;
        if (w == l || w.rfind(l + "=", 0) == 0 || (!sh.empty() && w.rfind(sh, 0) == 0)) {
          throw po::error("--slurm-args '" + o.slurm_args + "': " + l + " is the launcher's own");
        }
      }
    }
    return;
  }
  for (const auto& [given, option] : {std::pair{!o.slurm_partition.empty(), "--slurm-partition"},
                                      std::pair{o.slurm_max_tasks != 0, "--slurm-max-tasks"},
                                      std::pair{!o.slurm_args.empty(), "--slurm-args"}}) {
    if (given) throw po::error(std::string(option) + " needs --launcher slurm");
  }
}

namespace {

class LocalLauncher : public Launcher {
 public:
  explicit LocalLauncher(unsigned parallel) : parallel_(parallel) {}
  std::vector<JobResult> run(
      const std::vector<Job>& jobs,
      const std::function<void(std::size_t, const JobResult&)>& on_done) override {
    return run_jobs(jobs, parallel_, on_done);
  }
  std::string description() const override {
    return std::to_string(parallel_) + " at a time on this machine";
  }

 private:
  unsigned parallel_;
};

// What each array task runs. Its command line is in a file of NUL-terminated words (any byte but
// NUL survives, unlike a quoted command line), the log path first; its exit status and times go
// to a status file by rename, so that the tool never reads half of one. Accounting may be off on
// the cluster (it is on the test's), so the status files are the only word on completion.
const char* TaskScript = R"(#!/bin/bash
# One task of an emosweep, emoreport or emoregress Slurm job array (written by the tool): $1 is the folder of the
# task files, SLURM_ARRAY_TASK_ID the task.
set -u
dir=$1
task=$SLURM_ARRAY_TASK_ID
mapfile -d '' -t words < "$dir/task_$task.argv" || { echo "cannot read $dir/task_$task.argv" >&2; exit 2; }
log=${words[0]}
start=$(date +%s.%N)
"${words[@]:1}" > "$log" 2>&1
status=$?
end=$(date +%s.%N)
# Named by the array's id too: a task of an earlier, interrupted array must not pass for this one's.
out=$dir/task_$task.status.$SLURM_ARRAY_JOB_ID
echo "$status $start $end" > "$out.tmp" && mv "$out.tmp" "$out"
exit $status
)";

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    if (!d.empty() && access((d + "/" + program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// sbatch's errors as one line: "invalid partition specified: nope; Batch job submission failed:
// ...".
std::string one_line(const std::string& text) {
  std::istringstream lines(text);
  std::string line, joined;
  while (std::getline(lines, line)) {
    const std::string prefix = "sbatch: error: ";
    if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
    if (line.empty()) continue;
    joined += (joined.empty() ? "" : "; ") + line;
  }
  return joined.empty() ? "no message" : joined;
}

volatile std::sig_atomic_t interrupted = 0;

extern "C" void note_interrupt(int signal) { interrupted = signal; }

// SIGINT and SIGTERM, while an array runs, only note the signal: the wait cancels the array first.
class InterruptGuard {
 public:
  InterruptGuard() {
    interrupted = 0;
    struct sigaction a {};
    a.sa_handler = note_interrupt;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, &old_int_);
    sigaction(SIGTERM, &a, &old_term_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

class SlurmLauncher : public Launcher {
 public:
  SlurmLauncher(LauncherOptions o, std::string dir, std::string name)
      : o_(std::move(o)), dir_(std::move(dir)), name_(std::move(name)) {}

  std::vector<JobResult> run(
      const std::vector<Job>& jobs,
      const std::function<void(std::size_t, const JobResult&)>& on_done) override {
    std::vector<JobResult> results(jobs.size());
    if (jobs.empty()) return results;
    // A status file left by an earlier array would be taken for this one's.
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Slurm starts an array's tasks in index order: the costliest first, as the local pool does.
    std::vector<std::size_t> job_of_task(jobs.size());
    for (std::size_t j = 0; j < jobs.size(); ++j) job_of_task[j] = j;
    std::stable_sort(job_of_task.begin(), job_of_task.end(),
                     [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
    for (std::size_t t = 0; t < jobs.size(); ++t) {
      const Job& job = jobs[job_of_task[t]];
      std::string words = job.log_path + '\0';
      for (const auto& a : job.argv) words += a + '\0';
      write_text_file(task_file(t, "argv"), words);
      results[job_of_task[t]].name = job.name;
    }
    write_text_file(dir_ + "/task.sh", TaskScript);

    const Job sbatch = submission(jobs.size());
    const JobResult submitted = run_jobs({sbatch}, 1)[0];
    const std::string job_id = parse_job_id(read_file(sbatch.log_path));
    if (!failure_text(submitted).empty() || job_id.empty()) {
      throw std::runtime_error("slurm: sbatch refused job array " + name_ + " (" +
                               std::to_string(jobs.size()) + " tasks, " + failure_text(submitted) +
                               "): " + one_line(read_file(sbatch.log_path)));
    }

    // Not sbatch --wait: it polls the controller at intervals that grow to tens of seconds, longer
    // than a QUICK point takes. A task is done when its status file is there; squeue says when no
    // task is left to write one.
    using Clock = std::chrono::steady_clock;
    std::vector<bool> done(jobs.size(), false);
    bool none_left = false;
    Clock::time_point none_left_since, last_squeue;
    unsigned squeue_failures = 0;
    const InterruptGuard guard;
    for (;; std::this_thread::sleep_for(std::chrono::milliseconds(500))) {
      collect(jobs, job_of_task, job_id, done, results, on_done);
      if (interrupted) {
        // Left alone, the array would go on writing into the outputs after the tool has gone.
        run_jobs({{"scancel", {"scancel", job_id}, dir_ + "/scancel.log"}}, 1);
        throw std::runtime_error("slurm: interrupted by signal " + std::to_string(interrupted) +
                                 ": job " + job_id + " (" + name_ + ") cancelled; " +
                                 finished_text(done) + ", their outputs kept");
      }
      if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) break;
      if (Clock::now() - last_squeue < SqueueInterval) continue;
      last_squeue = Clock::now();
      std::string squeue_error;
      const TasksLeft left = tasks_left(job_id, squeue_error);
      squeue_failures = left == TasksLeft::Unknown ? squeue_failures + 1 : 0;
      if (squeue_failures > MaxSqueueFailures) {
        throw std::runtime_error("slurm: job " + job_id + " (" + name_ + "): squeue fails (" +
                                 squeue_error + "); " + finished_text(done) +
                                 ", their outputs kept");
      }
      if (left != TasksLeft::None) {
        none_left = false;
      } else if (!none_left) {
        none_left = true;
        none_left_since = Clock::now();
      } else if (Clock::now() - none_left_since > StatusGrace) {
        break;
      }
    }
    for (std::size_t t = 0; t < jobs.size(); ++t) {
      if (done[t]) continue;
      JobResult& r = results[job_of_task[t]];
      r.where = where(job_id, t);
      // Cancelled, out of time or its node lost: Slurm's own output of the task says which.
      r.failure = "ended without an exit status, see " + dir_ + "/slurm-" + job_id + "_" +
                  std::to_string(t) + ".out";
      if (on_done) on_done(job_of_task[t], r);
    }
    return results;
  }

  std::string description() const override {
    return "a Slurm job array on " +
           (o_.slurm_partition.empty() ? "the default partition"
                                       : "partition " + o_.slurm_partition) +
           (o_.slurm_max_tasks ? ", at most " + std::to_string(o_.slurm_max_tasks) + " at a time"
                               : "");
  }

 private:
  std::string task_file(std::size_t task, const std::string& what) const {
    return dir_ + "/task_" + std::to_string(task) + "." + what;
  }

  // A status written on another node may show here a little after its task has left squeue (a
  // shared folder's attribute cache), and squeue may be unreachable a while (controller restarts).
  static constexpr auto StatusGrace = std::chrono::seconds(10);
  // The status files are read every half second; the controller, shared with other users, asked
  // less often, and given up on after five minutes without an answer.
  static constexpr auto SqueueInterval = std::chrono::seconds(5);
  static constexpr unsigned MaxSqueueFailures = 60;

  enum class TasksLeft { Some, None, Unknown };

  TasksLeft tasks_left(const std::string& job_id, std::string& error) const {
    const Job squeue{"squeue", {"squeue", "-h", "-j", job_id, "-o", "%i %T"}, dir_ + "/squeue.log"};
    const JobResult r = run_jobs({squeue}, 1)[0];
    const std::string out = read_file(squeue.log_path);
    if (failure_text(r).empty()) {
      // Only the array's own lines ("812_3 RUNNING", "812_[4-9%2] PENDING") count: a warning
      // squeue prints beside them must not keep the wait going forever.
      std::istringstream lines(out);
      for (std::string line; std::getline(lines, line);) {
        if (line.rfind(job_id + "_", 0) == 0) return TasksLeft::Some;
      }
      return TasksLeft::None;
    }
    // The controller forgets a job MinJobAge after its end.
    if (out.find("Invalid job id") != std::string::npos) return TasksLeft::None;
    error = failure_text(r) + ": " + one_line(out);
    return TasksLeft::Unknown;
  }

  static std::string finished_text(const std::vector<bool>& done) {
    return std::to_string(std::count(done.begin(), done.end(), true)) + " of " +
           std::to_string(done.size()) + " tasks finished";
  }

  static std::string where(const std::string& job_id, std::size_t task) {
    return "slurm job " + job_id + ", task " + std::to_string(task);
  }

  static std::string parse_job_id(const std::string& out) {
    std::size_t n = 0;
    while (n < out.size() && out[n] >= '0' && out[n] <= '9') ++n;
    return n > 0 && n < out.size() && (out[n] == '\n' || out[n] == ';') ? out.substr(0, n) : "";
  }

  Job submission(std::size_t tasks) const {
    Job j;
    j.name = "sbatch " + name_;
    j.log_path = dir_ + "/sbatch.log";
    std::string array = "--array=0-" + std::to_string(tasks - 1);
    if (o_.slurm_max_tasks) array += "%" + std::to_string(o_.slurm_max_tasks);
    j.argv = {"sbatch",
              "--parsable",
              "--job-name=" + name_,
              array,
              "--cpus-per-task=1",
              "--chdir=" + fs::current_path().string(),
              "--output=" + dir_ + "/slurm-%A_%a.out"};
    if (!o_.slurm_partition.empty()) j.argv.push_back("--partition=" + o_.slurm_partition);
    std::istringstream extra(o_.slurm_args);
    for (std::string word; extra >> word;) j.argv.push_back(word);
    j.argv.push_back(dir_ + "/task.sh");
    j.argv.push_back(dir_);
    return j;
  }

  void collect(const std::vector<Job>& jobs, const std::vector<std::size_t>& job_of_task,
               const std::string& job_id, std::vector<bool>& done, std::vector<JobResult>& results,
               const std::function<void(std::size_t, const JobResult&)>& on_done) const {
    for (std::size_t t = 0; t < done.size(); ++t) {
      if (done[t]) continue;
      std::ifstream in(task_file(t, "status." + job_id));
      int status;
      double start, end;
      if (!(in >> status >> start >> end)) continue;
      done[t] = true;
      JobResult& r = results[job_of_task[t]];
      r.exit_status = status;
      r.wall_s = end - start;
      r.where = where(job_id, t);
      // bash's "command not found": the node does not see the program (a folder not shared?).
      if (status == 127)
        r.failure = "cannot start " + jobs[job_of_task[t]].argv[0] + " on the node";
      if (on_done) on_done(job_of_task[t], r);
    }
  }

  LauncherOptions o_;
  std::string dir_, name_;
};

}  // namespace

std::unique_ptr<Launcher> make_launcher(const LauncherOptions& o, unsigned parallel,
                                        const std::string& work_dir, const std::string& job_name) {
  check_launcher_options(o);
  if (o.kind == "local") return std::make_unique<LocalLauncher>(parallel);
  if (!on_path("sbatch"))
    throw std::runtime_error(
        "--launcher slurm: sbatch is not on PATH (is this a Slurm submit host?)");
  return std::make_unique<SlurmLauncher>(o, work_dir, job_name);
}

bool report_failures(const std::string& tool, const std::vector<Job>& jobs,
                     const std::vector<JobResult>& results) {
  bool ok = true;
  for (std::size_t j = 0; j < results.size(); ++j) {
    const std::string why = failure_text(results[j]);
    if (why.empty()) continue;
    std::fprintf(stderr, "%s: %s failed (%s%s); see %s\n", tool.c_str(), jobs[j].name.c_str(),
                 why.c_str(), results[j].where.empty() ? "" : ("; " + results[j].where).c_str(),
                 jobs[j].log_path.c_str());
    ok = false;
  }
  return ok;
}

}  // namespace emo::evaluation
