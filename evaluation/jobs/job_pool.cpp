// SPDX-License-Identifier: Apache-2.0
#include "evaluation/jobs/job_pool.hpp"

#include <algorithm>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>

namespace emo::evaluation {

namespace {

using Clock = std::chrono::steady_clock;

void record_exit(int wait_status, const Job& job, JobResult& r) {
  if (WIFEXITED(wait_status)) {
    r.exit_status = WEXITSTATUS(wait_status);
    if (r.exit_status == 127) r.failure = "cannot start " + job.argv[0];
  } else if (WIFSIGNALED(wait_status)) {
    r.failure = "killed by signal " + std::to_string(WTERMSIG(wait_status));
  }
}

// Forks and execs one job with its output redirected; returns the child's pid or -1.
pid_t start_job(const Job& job, std::string& failure) {
  if (job.argv.empty()) {
    failure = "cannot start: empty command";
    return -1;
  }
  std::vector<char*> args;
  for (const auto& a : job.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    failure = std::string("cannot start: fork: ") + std::strerror(errno);
    return -1;
  }
  if (pid == 0) {
    if (!job.log_path.empty()) {
      const int fd = open(job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
    }
    execvp(args[0], args.data());
    // Only reached when exec failed; 127 is the shell's "command not found".
    const char* why = std::strerror(errno);
    (void)!write(STDERR_FILENO, why, std::strlen(why));
    _exit(127);
  }
  return pid;
}

}  // namespace

std::string failure_text(const JobResult& r) {
  if (!r.failure.empty()) return r.failure;
  return r.exit_status == 0 ? "" : "exit " + std::to_string(r.exit_status);
}

std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, unsigned parallel,
                                const std::function<void(std::size_t, const JobResult&)>& on_done) {
  if (parallel < 1) throw std::invalid_argument("run_jobs: parallel must be at least 1");
  std::vector<JobResult> results(jobs.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::vector<std::size_t> start_order(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) start_order[j] = j;
  std::stable_sort(start_order.begin(), start_order.end(),
                   [&](std::size_t a, std::size_t b) { return jobs[a].cost > jobs[b].cost; });
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && running.size() < parallel) {
      const std::size_t index = start_order[next++];
      results[index].name = jobs[index].name;
      const pid_t pid = start_job(jobs[index], results[index].failure);
      if (pid < 0) {
        if (on_done) on_done(index, results[index]);
        continue;
      }
      running[pid] = {index, Clock::now()};
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t done = waitpid(-1, &status, 0);
    if (done < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("run_jobs: waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;  // a child this pool did not start
    JobResult& r = results[it->second.first];
    r.wall_s = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    record_exit(status, jobs[it->second.first], r);
    const std::size_t index = it->second.first;
    running.erase(it);
    if (on_done) on_done(index, r);
  }
  return results;
}

}  // namespace emo::evaluation
