// SPDX-License-Identifier: Apache-2.0
// The host stream scheduler's time for one full complex attention cycle (2 M contributions) on
// one core, against the tightest t_e budget of Table 4 (10 ms), and the agent simulator's time
// to generate such a cycle.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/crc32.hpp"
#include "host/cycle_plan.hpp"
#include "host/link_stream.hpp"
#include "host/stream_scheduler.hpp"
#include "workload/agent/agent_simulator.hpp"

namespace {

const emo::AttentionCycle& complex_cycle() {
  // Built once for all scheduler benchmarks: complex/relaxed/2.0, seed 1, 2 M contributions.
  static const auto agent = std::make_unique<emo::workload::AgentSimulator>(
      emo::paper::parse_scenario("complex/relaxed/2.0"), emo::workload::default_character(), 1);
  return agent->cycle();
}

// The assignment of emotions to (replica, lane) queues alone.
void BM_ScheduleAssign2M(benchmark::State& state) {
  const emo::AttentionCycle& cycle = complex_cycle();
  const int replicas = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(emo::host::make_schedule(cycle, replicas));
  state.counters["contributions"] = static_cast<double>(cycle.contribution_count());
  state.counters["utilization_%"] = 100.0 * emo::host::make_schedule(cycle, replicas).utilization();
}

// Assignment plus emitting every input beat, unpacked (the testbench's form, 512-byte Beats),
// into a reused 1024-beat buffer.
void BM_ScheduleAndEmitBeats2M(benchmark::State& state) {
  const emo::AttentionCycle& cycle = complex_cycle();
  const int replicas = static_cast<int>(state.range(0));
  std::vector<emo::Beat> buffer(1024);
  for (auto _ : state) {
    const emo::host::Schedule schedule = emo::host::make_schedule(cycle, replicas);
    emo::host::BeatEmitter emitter(cycle, schedule);
    std::size_t beats = 0;
    while (std::size_t n = emitter.emit(buffer.data(), buffer.size())) beats += n;
    benchmark::DoNotOptimize(buffer.data());
    benchmark::DoNotOptimize(beats);
  }
  state.counters["contributions"] = static_cast<double>(cycle.contribution_count());
}

// Assignment plus packing the link stream the CC sends, into a reused 256 KB DMA buffer: the
// whole of the CC's per-cycle scheduling work (the goal: under 10 ms).
void BM_ScheduleAndPackStream2M(benchmark::State& state) {
  const emo::AttentionCycle& cycle = complex_cycle();
  const int replicas = static_cast<int>(state.range(0));
  std::vector<std::uint8_t> buffer(256 * 1024);
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    const emo::host::Schedule schedule = emo::host::make_schedule(cycle, replicas);
    emo::host::StreamPacker packer(cycle, schedule, 1);
    bytes = 0;
    while (std::size_t n = packer.pack(buffer.data(), buffer.size())) bytes += n;
    benchmark::DoNotOptimize(buffer.data());
  }
  state.counters["contributions"] = static_cast<double>(cycle.contribution_count());
  state.counters["bytes_per_contribution"] =
      static_cast<double>(bytes) / static_cast<double>(cycle.contribution_count());
}

// What the co-simulated CC does before a cycle's first byte (host::plan_cycle): the schedule,
// the whole stream in one buffer, its CRC-32 and the result map. More than the DMA-chunked
// packing above, which is what a CC overlapping the previous cycle would do; the platform
// reports this one's wall time beside t_e.
void BM_PlanCycle2M(benchmark::State& state) {
  const emo::AttentionCycle& cycle = complex_cycle();
  const int replicas = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(emo::host::plan_cycle(cycle, replicas, 1));
  state.counters["contributions"] = static_cast<double>(cycle.contribution_count());
}

// Its CRC-32 alone, over the 48 MB stream of that cycle at 8 replicas.
void BM_StreamCrc2M(benchmark::State& state) {
  const emo::host::CyclePlan plan = emo::host::plan_cycle(complex_cycle(), 8, 1);
  for (auto _ : state) benchmark::DoNotOptimize(emo::crc32(plan.stream.data(), plan.stream.size()));
  state.counters["MB"] = static_cast<double>(plan.stream.size()) / 1e6;
}

// The agent: bootstrap and build cycle 0 of complex/relaxed/2.0 (2 M contributions).
void BM_AgentFirstComplexCycle(benchmark::State& state) {
  for (auto _ : state) {
    emo::workload::AgentSimulator agent(emo::paper::parse_scenario("complex/relaxed/2.0"),
                                        emo::workload::default_character(), 1);
    benchmark::DoNotOptimize(agent.cycle().contribution_count());
  }
}

// The agent: one closed-loop step on a full complex cycle (golden evaluation of 2 M
// contributions, decisions, appraisal moves, building the next cycle).
void BM_AgentNextComplexCycle(benchmark::State& state) {
  emo::workload::AgentSimulator agent(emo::paper::parse_scenario("complex/relaxed/2.0"),
                                      emo::workload::default_character(), 1);
  for (auto _ : state) {
    agent.advance();
    benchmark::DoNotOptimize(agent.cycle().contribution_count());
  }
}

}  // namespace

BENCHMARK(BM_ScheduleAssign2M)->Arg(1)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScheduleAndPackStream2M)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(7)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCycle2M)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamCrc2M)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScheduleAndEmitBeats2M)->Arg(1)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AgentFirstComplexCycle)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_AgentNextComplexCycle)->Unit(benchmark::kMillisecond)->Iterations(5);

BENCHMARK_MAIN();
