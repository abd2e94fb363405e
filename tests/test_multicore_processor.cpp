// SPDX-License-Identifier: Apache-2.0
// The multicore emotional processor: Worst Fit, rate-monotonic priorities, pinning,
// and states equal bit for bit to the golden model and to the co-simulated RTL's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"
#include "golden/vector_kernel.hpp"
#include "multicore/blackboard.hpp"
#include "multicore/core_affinity.hpp"
#include "multicore/multicore_processor.hpp"
#include "multicore/rate_monotonic.hpp"
#include "multicore/worst_fit.hpp"
#include "tests/shell_command.hpp"
#include "tests/test_seed.hpp"
#include "tests/trace_test_files.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/csv_trace.hpp"
#include "workload/workload_source.hpp"

using namespace emo;
using namespace emo::multicore;

namespace {

const std::string Traces = EMO_SOURCE_DIR "/workload/traces/";

MulticoreConfig test_config(std::size_t cores, EmotionKernel kernel = EmotionKernel::Vector) {
  MulticoreConfig config;
  config.cores = cores;
  config.period_s = 0.002;
  // Real-time threads would take the CPUs from the rest of a parallel test run.
  config.realtime = false;
  config.kernel = kernel;
  return config;
}

// The ways a core can read its region: the vector kernel on compact regions (the default) or on
// full ones, and the scalar model (always full).
struct ReadMode {
  EmotionKernel kernel;
  bool compact;
  const char* name;
};
constexpr ReadMode ReadModes[] = {{EmotionKernel::Vector, true, "vector, compact regions"},
                                  {EmotionKernel::Vector, false, "vector, full regions"},
                                  {EmotionKernel::Scalar, false, "scalar"}};

MulticoreConfig test_config(std::size_t cores, const ReadMode& mode) {
  MulticoreConfig config = test_config(cores, mode.kernel);
  config.compact_blackboard = mode.compact;
  return config;
}

// A cycle of `tuples` distinct (x0, dx, y0, dy, w), emotions of 1 to 6 contributions.
AttentionCycle cycle_of_distinct_tuples(std::size_t tuples) {
  AttentionCycle cycle;
  std::vector<Contribution> e;
  for (std::size_t t = 0; t < 3 * tuples;) {
    e.resize(1 + t % MaxContributionsPerEmotion);
    for (Contribution& c : e) {
      const std::size_t k = t++ % tuples;
      const float f = static_cast<float>(k);
      c = {golden::bits_of(0.01f * static_cast<float>(t % 97)),
           golden::bits_of(0.5f),
           golden::bits_of(3.0f + f),
           golden::bits_of(-0.25f),
           golden::bits_of(0.5f),
           golden::bits_of(0.3f)};
    }
    cycle.add_emotion(cycle.emotion_count(), e);
  }
  return cycle;
}

// Each contribution of core c's compact region, rebuilt from its appraisal and table entry.
std::vector<Contribution> rebuilt_contributions(const CycleBlackboard& board, std::size_t core,
                                                std::vector<std::uint32_t>& begins) {
  const golden::CompactRegion r = board.compact_region_of_core(core);
  std::vector<Contribution> out;
  begins.assign(r.begins, r.begins + r.emotion_count + 1);
  for (std::uint32_t i = r.begins[0]; i < r.begins[r.emotion_count]; ++i) {
    const std::uint8_t k = r.index[i];
    EXPECT_LT(k, r.table->size);
    out.push_back(
        {r.a[i], r.table->x0[k], r.table->dx[k], r.table->y0[k], r.table->dy[k], r.table->w[k]});
  }
  return out;
}

using emo::test::read_file;

}  // namespace

TEST(MulticoreWorstFit, EachProcessGoesToTheLeastLoadedCore) {
  const CorePartition p = partition_worst_fit({5, 1, 1, 1, 6, 2, 2}, 2);
  // 5->c0 (0,0); 1->c1 (5,1); 1->c1 (5,2); 1->c1 (5,3); 6->c1 (5,9); 2->c0 (7,9); 2->c0 (9,9).
  EXPECT_EQ(p.processes_of_core[0], (std::vector<std::uint32_t>{0, 5, 6}));
  EXPECT_EQ(p.processes_of_core[1], (std::vector<std::uint32_t>{1, 2, 3, 4}));
  EXPECT_EQ(p.load_of_core, (std::vector<std::uint64_t>{9, 9}));
  for (std::uint32_t proc = 0; proc < 7; ++proc) {
    EXPECT_EQ(p.processes_of_core[p.core_of_process[proc]][p.slot_of_process[proc]], proc);
  }
}

TEST(MulticoreWorstFit, TiesGoToTheLowestCoreAndOneCoreTakesAll) {
  const CorePartition p = partition_worst_fit({1, 1, 1, 1}, 4);
  for (std::uint32_t proc = 0; proc < 4; ++proc) EXPECT_EQ(p.core_of_process[proc], proc);
  const CorePartition one = partition_worst_fit({3, 2, 1}, 1);
  EXPECT_EQ(one.processes_of_core[0], (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_THROW(partition_worst_fit({1}, 0), std::invalid_argument);
}

TEST(MulticoreWorstFit, AnAgentCycleIsBalancedWithinOneProcess) {
  const auto cycles = workload::load_workload(workload::WorkloadRequest::from_trace(
                                                  Traces + "agent_complex_relaxed_2.0.bin"))
                          .cycles;
  for (std::size_t cores : {2u, 3u, 4u}) {
    const CycleBlackboard board(cycles.front(), cores);
    std::uint64_t lo = ~0ull, hi = 0, total = 0;
    for (auto l : board.partition().load_of_core) {
      lo = std::min(lo, l);
      hi = std::max(hi, l);
      total += l;
    }
    EXPECT_EQ(total, cycles.front().contribution_count());
    EXPECT_LE(hi - lo, MaxContributionsPerEmotion) << cores << " cores";
  }
}

TEST(MulticoreBlackboard, CompactRegionsHoldEachCoresContributionsInItsWorstFitOrder) {
  const auto cycles = workload::load_workload(workload::WorkloadRequest::from_trace(
                                                  Traces + "agent_complex_relaxed_2.0.bin"))
                          .cycles;
  for (const AttentionCycle& cycle : cycles) {
    std::set<std::array<std::uint32_t, 5>> tuples;
    for (const Contribution& c : cycle.contributions())
      tuples.insert({c.x0, c.dx, c.y0, c.dy, c.w});
    for (std::size_t cores : {1u, 2u, 3u}) {
      const CycleBlackboard full(cycle, cores, RegionForm::Full),
          compact(cycle, cores, RegionForm::Compact);
      EXPECT_FALSE(full.compact());
      ASSERT_TRUE(compact.compact());
      EXPECT_EQ(compact.parameter_table().size, tuples.size());
      EXPECT_EQ(compact.partition().processes_of_core, full.partition().processes_of_core);
      for (std::size_t c = 0; c < cores; ++c) {
        EXPECT_EQ(compact.appraisals_of_core(c).contribution_count(), 0u)
            << "a compact board copies no records";
        std::vector<std::uint32_t> begins;
        const std::vector<Contribution> rebuilt = rebuilt_contributions(compact, c, begins);
        EXPECT_EQ(rebuilt, full.appraisals_of_core(c).contributions())
            << cores << " cores, core " << c;
        EXPECT_EQ(begins, full.appraisals_of_core(c).contribution_begins())
            << cores << " cores, core " << c;
      }
    }
  }
  std::printf("an agent cycle of %zu contributions: a table of %zu entries\n",
              cycles.front().contribution_count(),
              CycleBlackboard(cycles.front(), 1, RegionForm::Compact).parameter_table().size);
}

// 256 distinct tuples fill the table; one more and the cycle's cores read full regions, with the
// same states.
TEST(MulticoreBlackboard, ACycleOfMoreTuplesThanTheTableHoldsGetsFullRegionsAndTheSameStates) {
  const AttentionCycle fits = cycle_of_distinct_tuples(golden::CompactTableEntries);
  const AttentionCycle overflows = cycle_of_distinct_tuples(golden::CompactTableEntries + 1);
  const AttentionCycle one = cycle_of_distinct_tuples(1);
  const CycleBlackboard a(fits, 2, RegionForm::Compact), b(overflows, 2, RegionForm::Compact),
      c(one, 2, RegionForm::Compact);
  ASSERT_TRUE(a.compact());
  EXPECT_EQ(a.parameter_table().size, golden::CompactTableEntries);
  EXPECT_FALSE(b.compact());
  EXPECT_EQ(b.parameter_table().size, 0u);
  EXPECT_EQ(
      b.appraisals_of_core(0).contribution_count() + b.appraisals_of_core(1).contribution_count(),
      overflows.contribution_count());
  ASSERT_TRUE(c.compact());
  EXPECT_EQ(c.parameter_table().size, 1u);
  for (std::size_t cores : {1u, 2u}) {
    const MulticoreRun run = run_periodic(test_config(cores), {fits, overflows, one});
    ASSERT_EQ(run.cycles.size(), 3u);
    EXPECT_TRUE(run.cycles[0].compact);
    EXPECT_EQ(run.cycles[0].parameter_entries, golden::CompactTableEntries);
    EXPECT_FALSE(run.cycles[1].compact);
    EXPECT_EQ(run.cycles[1].parameter_entries, 0u);
    EXPECT_TRUE(run.cycles[2].compact);
    EXPECT_EQ(run.compact_cycles(), 2u);
    EXPECT_EQ(run.states[0], golden::golden_results(fits)) << cores << " cores";
    EXPECT_EQ(run.states[1], golden::golden_results(overflows)) << cores << " cores";
    EXPECT_EQ(run.states[2], golden::golden_results(one)) << cores << " cores";
  }
}

TEST(MulticoreRateMonotonic, ShorterPeriodsRunFirstAndEqualPeriodsKeepTheirOrder) {
  const std::vector<PeriodicProcess> processes = {
      {0, 0.2}, {1, 0.1}, {2, 0.2}, {3, 0.05}, {4, 0.1}};
  EXPECT_EQ(rate_monotonic_order(processes), (std::vector<std::uint32_t>{3, 1, 4, 0, 2}));
  // One period, as in every scenario: RM leaves the assignment order alone.
  EXPECT_EQ(rate_monotonic_order({{7, 0.1}, {3, 0.1}, {5, 0.1}}),
            (std::vector<std::uint32_t>{7, 3, 5}));
  const std::vector<double> periods = {0.2, 0.1, 0.2, 0.05};
  EXPECT_EQ(rate_monotonic_priority(0.05, periods, 1, 50), 50);
  EXPECT_EQ(rate_monotonic_priority(0.1, periods, 1, 50), 49);
  EXPECT_EQ(rate_monotonic_priority(0.2, periods, 1, 50), 48);
  EXPECT_EQ(rate_monotonic_priority(0.2, periods, 49, 50), 49);
  EXPECT_NEAR(liu_layland_bound(1), 1.0, 1e-12);
  EXPECT_NEAR(liu_layland_bound(2), 0.8284271, 1e-6);
}

TEST(MulticoreAffinity, AWorkerIsPinnedToTheCpuItAskedFor) {
  const std::vector<int> cpus = allowed_cpus();
  ASSERT_FALSE(cpus.empty());
  std::thread worker([&] {
    const PinOutcome pin = pin_calling_thread(cpus.back());
    ASSERT_TRUE(pin.pinned) << pin.error;
    EXPECT_EQ(current_cpu(), cpus.back());
    EXPECT_EQ(allowed_cpus(), std::vector<int>{cpus.back()});
  });
  worker.join();
  EXPECT_FALSE(pin_calling_thread(-1).pinned);
}

TEST(MulticoreProcessor, StatesEqualTheGoldenModelOnEveryCommittedTrace) {
  for (const char* name : {"agent_simple_stressed_0.1.bin", "agent_normal_normal_1.0.bin",
                           "agent_complex_relaxed_2.0.bin"}) {
    const auto cycles =
        workload::load_workload(workload::WorkloadRequest::from_trace(Traces + name)).cycles;
    for (std::size_t cores : {1u, 2u, 3u}) {
      for (const ReadMode& mode : ReadModes) {
        const MulticoreRun run = run_periodic(test_config(cores, mode), cycles);
        const std::string what =
            std::string(name) + ", " + std::to_string(cores) + " cores, " + mode.name;
        EXPECT_EQ(run.vector_target.empty(), mode.kernel == EmotionKernel::Scalar) << what;
        // The agent's cycles fit the table.
        EXPECT_EQ(run.compact_cycles(), mode.compact ? cycles.size() : 0u) << what;
        ASSERT_EQ(run.states.size(), cycles.size());
        ASSERT_EQ(run.cycles.size(), cycles.size());
        EXPECT_TRUE(run.all_pinned());
        for (std::size_t k = 0; k < cycles.size(); ++k) {
          EXPECT_EQ(run.states[k], golden::golden_results(cycles[k])) << what << ", cycle " << k;
          std::uint64_t contributions = 0;
          for (const auto& c : run.cycles[k].cores) contributions += c.contributions;
          EXPECT_EQ(contributions, cycles[k].contribution_count());
          EXPECT_GT(run.cycles[k].t_e_s, 0);
        }
      }
    }
  }
}

TEST(MulticoreProcessor, StatesEqualTheGoldenModelOnEdgeCasesAndAGeneratedCycle) {
  std::vector<AttentionCycle> cycles;
  cycles.push_back(workload::read_csv_trace(Traces + "handmade_edge_cases.csv"));
  const std::uint64_t seed = test::test_seed("multicore generated cycle");
  workload::AgentSimulator agent(paper::parse_scenario("normal/relaxed/1.0"),
                                 workload::default_character(), seed, 30000);
  cycles.push_back(agent.cycle());
  agent.advance();
  cycles.push_back(agent.cycle());
  for (std::size_t cores : {1u, 2u}) {
    for (const ReadMode& mode : ReadModes) {
      const MulticoreRun run = run_periodic(test_config(cores, mode), cycles);
      for (std::size_t k = 0; k < cycles.size(); ++k) {
        EXPECT_EQ(run.states[k], golden::golden_results(cycles[k])) << k << ", " << mode.name;
      }
    }
  }
}

// The processor's cores on each Highway target in turn (forced, not the dispatched one).
TEST(MulticoreProcessor, StatesEqualTheGoldenModelOnEveryVectorTarget) {
  const auto cycles = workload::load_workload(workload::WorkloadRequest::from_trace(
                                                  Traces + "agent_complex_relaxed_2.0.bin"))
                          .cycles;
  for (const golden::VectorKernel& target : golden::runnable_vector_kernels()) {
    MulticoreConfig config = test_config(2);
    config.vector_kernel = target;
    const MulticoreRun run = run_periodic(config, cycles);
    EXPECT_EQ(run.vector_target, target.name);
    EXPECT_EQ(run.compact_cycles(), cycles.size()) << target.name;
    for (std::size_t k = 0; k < cycles.size(); ++k) {
      EXPECT_EQ(run.states[k], golden::golden_results(cycles[k])) << target.name << " cycle " << k;
    }
  }
}

TEST(MulticoreProcessor, ReleasesArePeriodic) {
  const auto cycles = workload::load_workload(workload::WorkloadRequest::from_trace(
                                                  Traces + "agent_normal_normal_1.0.bin"))
                          .cycles;
  MulticoreConfig config = test_config(2);
  config.period_s = 0.02;
  const MulticoreRun run = run_periodic(config, cycles);
  // Every cycle of the trace is released once, a period after the one before.
  ASSERT_GE(cycles.size(), 2u);
  ASSERT_EQ(run.cycles.size(), cycles.size());
  ASSERT_EQ(run.states.size(), cycles.size());
  for (std::size_t k = 0; k < run.cycles.size(); ++k) {
    EXPECT_DOUBLE_EQ(run.cycles[k].release_s, 0.02 * static_cast<double>(k));
    EXPECT_EQ(run.cycles[k].emotions, cycles[k].emotion_count());
    // A job never starts before its release (absolute sleeps on CLOCK_MONOTONIC).
    for (const auto& c : run.cycles[k].cores) EXPECT_GE(c.start_s, run.cycles[k].release_s);
  }
  MulticoreConfig no_period = test_config(1), no_cores = test_config(1);
  no_period.period_s = 0;
  no_cores.cores = 0;
  EXPECT_THROW(run_periodic(no_period, cycles), std::invalid_argument);
  EXPECT_THROW(run_periodic(no_cores, cycles), std::invalid_argument);
}

// Where SCHED_FIFO is refused the run goes on at normal priority, says so, and its states are
// unchanged. A forked child gives up the right first: as root it becomes nobody (which drops
// CAP_SYS_NICE), and with RLIMIT_RTPRIO 0 no unprivileged thread may ask for a real-time policy.
TEST(MulticoreProcessor, RefusedRealtimePriorityFallsBackToNormalAndSaysSo) {
  const auto cycles = workload::load_workload(workload::WorkloadRequest::from_trace(
                                                  Traces + "agent_simple_stressed_0.1.bin"))
                          .cycles;
  const auto expected = golden::golden_results(cycles.front());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit none{0, 0};
    if (setrlimit(RLIMIT_RTPRIO, &none) != 0) _exit(10);
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(11);
    MulticoreConfig config = test_config(2);
    config.realtime = true;
    const MulticoreRun run = run_periodic(config, {cycles.front()});
    if (run.all_realtime()) _exit(12);
    for (const CoreSetup& core : run.cores)
      if (core.realtime || core.note.find("SCHED_FIFO refused") == std::string::npos) _exit(13);
    if (!run.all_pinned()) _exit(14);
    if (run.states.at(0) != expected) _exit(15);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  // 10/11: could not give up the right; 12/13: a worker still got or claimed SCHED_FIFO;
  // 14: not pinned; 15: different states.
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// The RTL's results, as the co-simulation writes them, and the multicore processor's are the
// same file byte for byte.
TEST(MulticoreProcessor, StatesEqualTheCosimulatedRtlsResultsFile) {
  const std::string trace = Traces + "agent_normal_normal_1.0.bin";
  const std::string dir = ::testing::TempDir();
  const std::string rtl = dir + "/multicore_rtl.results.csv",
                    mc = dir + "/multicore_mc.results.csv";
  const std::string cosim = std::string(EMOCOSIM_BINARY) + " run --trace " + trace +
                            " --platform stratix4-pcie --replicas 2 --no-progress --results " +
                            rtl + " > /dev/null";
  ASSERT_EQ(std::system(cosim.c_str()), 0) << cosim;
  const std::string multicore = std::string(EMOMULTICORE_BINARY) + " --trace " + trace +
                                " --cores 2 --period 0.005 --no-realtime --results " + mc +
                                " > /dev/null";
  ASSERT_EQ(std::system(multicore.c_str()), 0) << multicore;
  const std::string a = read_file(rtl), b = read_file(mc);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

// emomulticore `args` ends with `status` and one line on stderr that says `must_say`.
void expect_one_line_failure(const std::string& args, int status, const std::string& must_say) {
  const std::string cmd = std::string(EMOMULTICORE_BINARY) + " " + args + " 2>&1 > /dev/null";
  const emo::test::ShellResult r = emo::test::run_shell(cmd);
  EXPECT_EQ(r.status, status) << cmd;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(must_say), std::string::npos) << r.output;
}

// A results file that cannot be written ends the run with one line naming it and status 1.
TEST(MulticoreProcessor, AnUnwritableResultsFileIsOneLineAndExitOne) {
  expect_one_line_failure("--trace " + Traces +
                              "agent_simple_stressed_0.1.bin --cores 1 --period 0.005 --no-realtime"
                              " --results /nonexistent-dir/r.csv",
                          1, "/nonexistent-dir/r.csv");
}

// emomulticore --kernel: scalar and vector write the same results file; anything else is refused
// with one line and status 2.
TEST(MulticoreProcessor, TheToolsKernelsWriteTheSameStatesAndAnUnknownKernelIsRefused) {
  const std::string dir = ::testing::TempDir();
  const std::string trace = Traces + "agent_complex_relaxed_2.0.bin";
  // The scalar model, and the vector kernel on compact and on full blackboard regions.
  const char* modes[3] = {"--kernel scalar", "--kernel vector --blackboard compact",
                          "--kernel vector --blackboard full"};
  std::string files[3];
  for (int k = 0; k < 3; ++k) {
    files[k] = dir + "/multicore_kernel_" + std::to_string(k) + ".results.csv";
    const std::string out = dir + "/multicore_kernel_" + std::to_string(k) + ".out";
    const std::string cmd = std::string(EMOMULTICORE_BINARY) + " --trace " + trace +
                            " --cores 2 --period 0.005" + " --no-realtime " + modes[k] +
                            " --results " + files[k] + " > " + out;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    if (k > 0) {
      // Every committed cycle fits the table: compact regions in all of them, or in none when
      // asked.
      const std::string text = read_file(out);
      const std::size_t at = text.find("compact blackboard in ");
      ASSERT_NE(at, std::string::npos) << text;
      const std::string count = text.substr(at + 22, text.find(" of", at + 22) - at - 22);
      EXPECT_EQ(count == "0", k == 2) << modes[k] << ": " << text.substr(at);
    }
  }
  EXPECT_FALSE(read_file(files[0]).empty());
  EXPECT_EQ(read_file(files[0]), read_file(files[1]));
  EXPECT_EQ(read_file(files[0]), read_file(files[2]));
  expect_one_line_failure("--trace " + trace + " --kernel simd", 2,
                          "--kernel must be vector or scalar, not 'simd'");
  expect_one_line_failure("--trace " + trace + " --blackboard half", 2,
                          "--blackboard must be compact or full, not 'half'");
}
