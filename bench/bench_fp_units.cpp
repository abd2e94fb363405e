// SPDX-License-Identifier: Apache-2.0
// Simulation speed of each Verilated unit (operations per second through the RTL, one per
// cycle), the golden models' speed, and the time of the exhaustive exp check.
#include <benchmark/benchmark.h>

#include <random>
#include <thread>
#include <vector>

#include "golden/exp_exhaustive.hpp"
#include "tb/operand_classes.hpp"
#include "tb/stall_pattern.hpp"
#include "verilated/unit_harness.hpp"

namespace emo::tb {
namespace {

constexpr std::size_t StreamLength = 1u << 18;

std::vector<verilated::FpOperands> bench_operands(bool unary) {
  std::mt19937_64 rng(1);
  std::vector<verilated::FpOperands> ops(StreamLength);
  for (auto& op : ops) {
    if (unary) {
      op.a = random_exp_input(rng);
    } else {
      std::tie(op.a, op.b) = random_operand_pair(UnitKind::AddSub, rng);
    }
  }
  return ops;
}

template <class Unit>
void BM_VerilatedUnit(benchmark::State& state) {
  const auto ops = bench_operands(std::is_same_v<Unit, verilated::ExpUnit>);
  verilated::UnitHarness<Unit> h;
  for (auto _ : state) {
    auto results = h.stream(ops, always_enabled);
    benchmark::DoNotOptimize(results.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * ops.size()));
  state.SetLabel("ops/s through the RTL");
}
BENCHMARK_TEMPLATE(BM_VerilatedUnit, verilated::AddSubUnit)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_VerilatedUnit, verilated::MulUnit)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_VerilatedUnit, verilated::DivUnit)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_VerilatedUnit, verilated::ExpUnit)->Unit(benchmark::kMillisecond);

void BM_GoldenExp(benchmark::State& state) {
  const auto ops = bench_operands(true);
  for (auto _ : state) {
    std::uint32_t acc = 0;
    for (const auto& op : ops) acc ^= golden::fp_exp(op.a);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * ops.size()));
}
BENCHMARK(BM_GoldenExp)->Unit(benchmark::kMillisecond);

void BM_ExpExhaustiveCheck(benchmark::State& state) {
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  for (auto _ : state) {
    const auto r = golden::check_exp_range(0, std::uint64_t{1} << 32, threads);
    if (r.mismatches != 0) state.SkipWithError("exp model mismatches MPFR");
    state.counters["mpfr_calls"] = static_cast<double>(r.mpfr_calls);
  }
  state.counters["threads"] = threads;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) << 32);
}
BENCHMARK(BM_ExpExhaustiveCheck)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace emo::tb

BENCHMARK_MAIN();
