// SPDX-License-Identifier: Apache-2.0
#include "multicore/multicore_processor.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "golden/emotion_batch.hpp"
#include "golden/emotion_model.hpp"
#include "multicore/blackboard.hpp"
#include "multicore/core_affinity.hpp"

namespace emo::multicore {

namespace {

using Nanoseconds = std::int64_t;

Nanoseconds monotonic_now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Nanoseconds>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

// Absolute sleep, so that releases do not drift by the time each cycle took.
void sleep_until(Nanoseconds when) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(when / 1000000000);
  ts.tv_nsec = static_cast<long>(when % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {}
}

// The workers pin themselves, report ready, and wait here for the common start instant.
class StartGate {
 public:
  explicit StartGate(std::size_t workers) : expected_(workers) {}
  Nanoseconds arrive_and_wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++arrived_;
    ready_.notify_all();
    started_.wait(lock, [this] { return start_set_; });
    return start_;
  }
  void wait_for_all_then_start(Nanoseconds lead) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return arrived_ == expected_; });
    start_ = monotonic_now() + lead;
    start_set_ = true;
    started_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, started_;
  std::size_t expected_;
  std::size_t arrived_ = 0;
  bool start_set_ = false;
  Nanoseconds start_ = 0;
};

// Evaluates core `core`'s processes of one cycle, in their Worst Fit order (RM with one period:
// all equal priority, each to completion), into the core's own region.
void run_core_processes(CycleBlackboard& board, std::size_t core, EmotionKernel kernel,
                        const golden::VectorKernel& vector_kernel) {
  std::vector<std::uint32_t>& states = board.states_of_core(core);
  if (kernel == EmotionKernel::Vector && board.compact()) {
    vector_kernel.compact_emotion_values(board.compact_region_of_core(core), states.data());
    return;
  }
  const AttentionCycle& region = board.appraisals_of_core(core);
  if (kernel == EmotionKernel::Vector) {
    golden::cycle_emotion_values(region, states.data(), vector_kernel);
    return;
  }
  for (std::size_t k = 0; k < region.emotion_count(); ++k) {
    states[k] = golden::emotion_value(region.contributions_of(k), region.contribution_count(k));
  }
}

// Per-core state, each on its own cache lines: the workers write their timings while running.
struct alignas(64) CoreWorker {
  CoreSetup setup;
  std::vector<CoreCycleTiming> timings;
};

double seconds(Nanoseconds ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

const char* kernel_name(EmotionKernel kernel) {
  return kernel == EmotionKernel::Vector ? "vector" : "scalar";
}

std::size_t MulticoreRun::compact_cycles() const {
  return static_cast<std::size_t>(
      std::count_if(cycles.begin(), cycles.end(), [](const CycleTiming& c) { return c.compact; }));
}

double MulticoreRun::median_mops() const {
  if (cycles.empty()) return 0;
  std::vector<double> m;
  for (const auto& c : cycles) m.push_back(c.mops);
  std::sort(m.begin(), m.end());
  const std::size_t n = m.size();
  return n % 2 ? m[n / 2] : 0.5 * (m[n / 2 - 1] + m[n / 2]);
}

double MulticoreRun::min_mops() const {
  double m = cycles.empty() ? 0 : cycles.front().mops;
  for (const auto& c : cycles) m = std::min(m, c.mops);
  return m;
}

bool MulticoreRun::all_pinned() const {
  return std::all_of(cores.begin(), cores.end(), [](const CoreSetup& c) { return c.pinned; });
}

bool MulticoreRun::all_realtime() const {
  return std::all_of(cores.begin(), cores.end(), [](const CoreSetup& c) { return c.realtime; });
}

MulticoreRun run_periodic(const MulticoreConfig& config,
                          const std::vector<AttentionCycle>& cycles) {
  if (config.cores < 1)
    throw std::invalid_argument("the multicore processor needs at least one core");
  if (!(config.period_s > 0))
    throw std::invalid_argument("the attention cycle period must be positive");
  const std::size_t cores = config.cores;

  MulticoreRun run;
  std::vector<int> cpus = config.cpus;
  if (cpus.empty()) {
    const std::vector<int> allowed = allowed_cpus();
    for (std::size_t c = 0; c < cores; ++c)
      cpus.push_back(allowed.empty() ? 0 : allowed[c % allowed.size()]);
    run.oversubscribed = allowed.size() < cores;
  } else if (cpus.size() != cores) {
    throw std::invalid_argument("give one CPU per core (" + std::to_string(cores) + "), got " +
                                std::to_string(cpus.size()));
  }

  // The attention core's work before the first release: every cycle's Worst Fit partition and
  // blackboard, so that the periodic part measures only the emotion processes.
  const Nanoseconds partition_start = monotonic_now();
  std::vector<std::unique_ptr<CycleBlackboard>> boards;
  boards.reserve(cycles.size());
  const RegionForm form = config.kernel == EmotionKernel::Vector && config.compact_blackboard
                              ? RegionForm::Compact
                              : RegionForm::Full;
  for (const auto& cycle : cycles)
    boards.push_back(std::make_unique<CycleBlackboard>(cycle, cores, form));
  run.partition_s = seconds(monotonic_now() - partition_start);

  const golden::VectorKernel vector_kernel = config.vector_kernel.contribution_values
                                                 ? config.vector_kernel
                                                 : golden::dispatched_vector_kernel();
  run.vector_target = config.kernel == EmotionKernel::Vector ? vector_kernel.name : "";

  const Nanoseconds period = static_cast<Nanoseconds>(config.period_s * 1e9);
  std::vector<CoreWorker> workers(cores);
  for (auto& w : workers) w.timings.resize(cycles.size());
  StartGate gate(cores);
  std::vector<std::thread> threads;
  threads.reserve(cores);
  for (std::size_t core = 0; core < cores; ++core) {
    threads.emplace_back([&, core] {
      CoreWorker& me = workers[core];
      const PinOutcome pin = pin_calling_thread(cpus[core]);
      me.setup.cpu = cpus[core];
      me.setup.pinned = pin.pinned;
      me.setup.note = pin.pinned ? "pinned to CPU " + std::to_string(cpus[core]) : pin.error;
      if (config.realtime) {
        const PriorityOutcome prio = request_fifo_priority(config.realtime_priority);
        me.setup.realtime = prio.realtime;
        me.setup.note += "; " + prio.note;
      } else {
        me.setup.note += "; normal priority (real time not requested)";
      }
      const Nanoseconds start = gate.arrive_and_wait();
      for (std::size_t k = 0; k < boards.size(); ++k) {
        const Nanoseconds release = start + static_cast<Nanoseconds>(k) * period;
        sleep_until(release);
        const Nanoseconds begin = monotonic_now();
        run_core_processes(*boards[k], core, config.kernel, vector_kernel);
        const Nanoseconds end = monotonic_now();
        CoreCycleTiming& t = me.timings[k];
        t.start_s = seconds(begin - start);
        t.finish_s = seconds(end - start);
        t.emotions = boards[k]->partition().processes_of_core[core].size();
        t.contributions = boards[k]->partition().load_of_core[core];
      }
    });
  }
  // A short lead so that every worker is asleep in clock_nanosleep before the first release.
  gate.wait_for_all_then_start(/*lead=*/5000000);
  for (auto& t : threads) t.join();

  for (auto& w : workers) run.cores.push_back(w.setup);
  for (std::size_t k = 0; k < boards.size(); ++k) {
    CycleTiming c;
    c.release_s = static_cast<double>(k) * config.period_s;
    c.emotions = cycles[k].emotion_count();
    c.contributions = cycles[k].contribution_count();
    c.compact = boards[k]->compact();
    c.parameter_entries = boards[k]->parameter_table().size;
    double last_finish = c.release_s;
    for (auto& w : workers) {
      c.cores.push_back(w.timings[k]);
      last_finish = std::max(last_finish, w.timings[k].finish_s);
    }
    c.t_e_s = last_finish - c.release_s;
    c.mops = c.t_e_s > 0 ? static_cast<double>(c.contributions) / c.t_e_s / 1e6 : 0;
    c.deadline_met = c.t_e_s <= config.period_s;
    run.cycles.push_back(std::move(c));
    run.states.push_back(boards[k]->states_in_emotion_order());
  }
  return run;
}

}  // namespace emo::multicore
