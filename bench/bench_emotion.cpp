// Golden emotion model speed (scalar and the Eigen batch path, contributions per second on one
// core) and the Verilated processor's simulation speed per replica count.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "golden/emotion_batch.hpp"
#include "golden/emotion_model.hpp"
#include "tb/contribution_classes.hpp"
#include "tb/emotion_stream.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"

namespace emo::tb {
namespace {

golden::ContributionBatch make_batch(std::size_t contributions) {
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int> size(1, 6);
  golden::ContributionBatch batch;
  std::vector<Contribution> e;
  while (batch.contributions() < contributions) {
    e.resize(static_cast<std::size_t>(size(rng)));
    for (auto& c : e) c = random_contribution(rng, {0.0, 0.0});
    batch.add_emotion(e.data(), e.size());
  }
  return batch;
}

void BM_GoldenBatchEmotions(benchmark::State& state) {
  const golden::ContributionBatch batch = make_batch(1u << 20);
  for (auto _ : state) {
    auto out = golden::batch_emotion_values(batch);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batch.contributions()));
  state.SetLabel("contributions/s, Eigen batch, one core");
}
BENCHMARK(BM_GoldenBatchEmotions)->Unit(benchmark::kMillisecond);

void BM_GoldenScalarEmotions(benchmark::State& state) {
  const golden::ContributionBatch batch = make_batch(1u << 18);
  std::vector<Contribution> e;
  for (auto _ : state) {
    std::uint32_t acc = 0;
    for (std::size_t k = 0; k < batch.emotions(); ++k) {
      e.clear();
      for (std::size_t i = batch.offsets[k]; i < batch.offsets[k + 1]; ++i) {
        e.push_back({batch.a[i], batch.x0[i], batch.dx[i], batch.y0[i], batch.dy[i], batch.w[i]});
      }
      acc ^= golden::emotion_value(e);
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batch.contributions()));
  state.SetLabel("contributions/s, scalar, one core");
}
BENCHMARK(BM_GoldenScalarEmotions)->Unit(benchmark::kMillisecond);

void BM_VerilatedProcessor(benchmark::State& state) {
  const int replicas = static_cast<int>(state.range(0));
  std::mt19937_64 rng(2);
  EmotionList emotions(20000);
  std::size_t contributions = 0;
  for (auto& e : emotions) {
    e.resize(4);
    for (auto& c : e) c = random_contribution(rng, {0.0, 0.0});
    contributions += e.size();
  }
  const auto stream = build_emotion_stream(emotions, replicas, {}, 3);
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    auto dut = verilated::make_processor(replicas);
    verilated::ProcessorRunStats stats;
    auto results = verilated::run_beats(*dut, stream.beats, emotions.size(), [](std::uint64_t) { return true; },
                             [](std::uint64_t) { return true; }, stats, 1u << 30);
    benchmark::DoNotOptimize(results.data());
    cycles += stats.cycles;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * contributions));
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.SetLabel("contributions/s through the Verilated processor");
}
BENCHMARK(BM_VerilatedProcessor)->Arg(1)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace emo::tb

BENCHMARK_MAIN();
