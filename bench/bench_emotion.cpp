// SPDX-License-Identifier: Apache-2.0
// Golden emotion model speed, contributions per second: the scalar model, and the vectorised
// kernel on every Highway target this CPU runs (the dispatched one first), on one core and on two
// (each thread a half of the cycle); the ratio of each vector figure to the scalar one, measured
// in the same run, is printed at the end (the ratio is what carries to other machines); and the
// compact entry point (appraisals and u8 indices into a 19-entry parameter table) on a cycle of
// the same size in an agent's form. Also the
// Verilated processor's simulation speed per replica count.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/attention_cycle.hpp"
#include "golden/emotion_batch.hpp"
#include "golden/emotion_model.hpp"
#include "golden/vector_kernel.hpp"
#include "tb/contribution_classes.hpp"
#include "tb/emotion_stream.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"

namespace emo::tb {
namespace {

// Emotions of 1 to 6 typical contributions (no edge cases: they would measure the rare paths).
AttentionCycle make_cycle(std::size_t contributions) {
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int> size(1, 6);
  AttentionCycle cycle;
  std::vector<Contribution> e;
  while (cycle.contribution_count() < contributions) {
    e.resize(static_cast<std::size_t>(size(rng)));
    for (auto& c : e) c = random_contribution(rng, {0.0, 0.0});
    cycle.add_emotion(cycle.emotion_count(), e);
  }
  return cycle;
}

void BM_ScalarEmotions(benchmark::State& state, const AttentionCycle* shared) {
  const AttentionCycle& cycle = *shared;
  for (auto _ : state) {
    std::uint32_t acc = 0;
    for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
      acc ^= golden::emotion_value(cycle.contributions_of(e), cycle.contribution_count(e));
    }
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(
      static_cast<std::int64_t>(state.iterations() * cycle.contribution_count()));
  state.SetLabel("scalar");
}

// Thread t of n evaluates the emotions of the t-th n-th of the cycle (listed, as a core does).
void BM_VectorEmotions(benchmark::State& state, const AttentionCycle* shared,
                       golden::VectorKernel kernel) {
  const AttentionCycle& cycle = *shared;
  const std::size_t n = cycle.emotion_count(), threads = static_cast<std::size_t>(state.threads());
  const std::size_t first = n * static_cast<std::size_t>(state.thread_index()) / threads;
  const std::size_t last = n * static_cast<std::size_t>(state.thread_index() + 1) / threads;
  std::vector<std::uint32_t> emotions, out(last - first);
  std::size_t contributions = 0;
  for (std::size_t e = first; e < last; ++e) {
    emotions.push_back(static_cast<std::uint32_t>(e));
    contributions += cycle.contribution_count(e);
  }
  for (auto _ : state) {
    golden::listed_emotion_values(cycle, emotions.data(), emotions.size(), out.data(), kernel);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * contributions));
  state.SetLabel(kernel.name);
}

// The same cycle's size in an agent's form: every contribution's parameters one of 19 tuples (a
// generated agent cycle's count), its appraisal its own; and that cycle in compact form, the
// appraisals and each one's u8 index into the table, as the multicore blackboard's compact regions.
struct CompactCycle {
  AttentionCycle cycle;
  std::unique_ptr<golden::CompactParameterTable> table =
      std::make_unique<golden::CompactParameterTable>();
  std::vector<std::uint32_t> a;
  std::vector<std::uint8_t> index;
};

CompactCycle make_compact_cycle(std::size_t contributions, std::size_t tuples) {
  std::mt19937_64 rng(3);
  CompactCycle out;
  std::vector<Contribution> character(tuples);
  for (std::size_t t = 0; t < tuples; ++t) {
    character[t] = random_contribution(rng, {0.0, 0.0});
    out.table->x0[t] = character[t].x0;
    out.table->dx[t] = character[t].dx;
    out.table->y0[t] = character[t].y0;
    out.table->dy[t] = character[t].dy;
    out.table->w[t] = character[t].w;
  }
  out.table->size = tuples;
  std::uniform_int_distribution<int> size(1, 6);
  std::uniform_int_distribution<std::size_t> pick(0, tuples - 1);
  std::vector<Contribution> e;
  while (out.cycle.contribution_count() < contributions) {
    e.resize(static_cast<std::size_t>(size(rng)));
    for (auto& c : e) {
      const std::size_t t = pick(rng);
      c = character[t];
      c.a = random_contribution(rng, {0.0, 0.0}).a;
      out.a.push_back(c.a);
      out.index.push_back(static_cast<std::uint8_t>(t));
    }
    out.cycle.add_emotion(out.cycle.emotion_count(), e);
  }
  return out;
}

// Thread t of n evaluates the t-th n-th of the compact cycle's emotions (a core's region).
void BM_CompactEmotions(benchmark::State& state, const CompactCycle* shared,
                        golden::VectorKernel kernel) {
  const CompactCycle& c = *shared;
  const std::size_t n = c.cycle.emotion_count(),
                    threads = static_cast<std::size_t>(state.threads());
  const std::size_t first = n * static_cast<std::size_t>(state.thread_index()) / threads;
  const std::size_t last = n * static_cast<std::size_t>(state.thread_index() + 1) / threads;
  const golden::CompactRegion region{c.a.data(), c.index.data(),
                                     c.cycle.contribution_begins().data() + first, last - first,
                                     c.table.get()};
  std::vector<std::uint32_t> out(last - first);
  for (auto _ : state) {
    kernel.compact_emotion_values(region, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  const std::size_t contributions =
      c.cycle.contribution_begins()[last] - c.cycle.contribution_begins()[first];
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * contributions));
  state.SetLabel(std::string(kernel.name) + ", compact, a table of " +
                 std::to_string(c.table->size));
}

void BM_VerilatedProcessor(benchmark::State& state) {
  const int replicas = static_cast<int>(state.range(0));
  const EmotionList emotions = random_emotions(20000, 4, 2);
  const std::size_t contributions = emotions.size() * 4;
  const auto stream = build_emotion_stream(emotions, replicas, {}, 3);
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    auto dut = verilated::make_processor(replicas);
    verilated::ProcessorRunStats stats;
    auto results = verilated::run_beats(
        *dut, stream.beats, emotions.size(), [](std::uint64_t) { return true; },
        [](std::uint64_t) { return true; }, stats, 1u << 30);
    benchmark::DoNotOptimize(results.data());
    cycles += stats.cycles;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * contributions));
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.SetLabel("contributions/s through the Verilated processor");
}

// The console report, keeping each golden benchmark's rate for the ratios printed after it.
class RateKeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const auto rate = run.counters.find("items_per_second");
      if (rate != run.counters.end()) rates_[run.benchmark_name()] = rate->second.value;
    }
  }
  const std::map<std::string, double>& rates() const { return rates_; }

 private:
  std::map<std::string, double> rates_;
};

}  // namespace
}  // namespace emo::tb

int main(int argc, char** argv) {
  using namespace emo;
  const std::vector<golden::VectorKernel> kernels = golden::runnable_vector_kernels();
  const AttentionCycle cycle = tb::make_cycle(1u << 20);  // 24 MB of records, shared by the threads
  benchmark::RegisterBenchmark("BM_ScalarEmotions", tb::BM_ScalarEmotions, &cycle)
      ->Unit(benchmark::kMillisecond);
  // Each vector target on one core and on two.
  const auto per_target = [&kernels](const char* stem, auto bench, const auto* input) {
    for (const golden::VectorKernel& k : kernels) {
      for (int threads : {1, 2}) {
        const std::string name = std::string(stem) + "/" + k.name;
        benchmark::RegisterBenchmark(name.c_str(), bench, input, k)
            ->Threads(threads)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  };
  per_target("BM_VectorEmotions", tb::BM_VectorEmotions, &cycle);
  const tb::CompactCycle compact = tb::make_compact_cycle(1u << 20, 19);
  per_target("BM_CompactEmotions", tb::BM_CompactEmotions, &compact);
  benchmark::RegisterBenchmark("BM_VerilatedProcessor", tb::BM_VerilatedProcessor)
      ->Arg(1)
      ->Arg(8)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  tb::RateKeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const auto& rates = reporter.rates();
  const auto scalar = rates.find("BM_ScalarEmotions");
  if (scalar == rates.end() || scalar->second <= 0) return 0;  // filtered out
  std::printf(
      "golden model, M contributions/s (dispatched target %s; the scalar model %.1f on one "
      "core):\n",
      golden::dispatched_vector_kernel().name, scalar->second / 1e6);
  for (const golden::VectorKernel& k : kernels) {
    for (int threads : {1, 2}) {
      const std::string name = "BM_VectorEmotions/" + std::string(k.name) + "/real_time/threads:";
      const auto r = rates.find(name + std::to_string(threads));
      if (r == rates.end()) continue;
      std::printf("  vector %-6s %-9s %7.1f  x%.1f the scalar model on one core\n", k.name,
                  threads == 1 ? "one core" : "two cores", r->second / 1e6,
                  r->second / scalar->second);
    }
  }
  for (const golden::VectorKernel& k : kernels) {
    for (int threads : {1, 2}) {
      const std::string name = "BM_CompactEmotions/" + std::string(k.name) + "/real_time/threads:";
      const auto r = rates.find(name + std::to_string(threads));
      if (r == rates.end()) continue;
      std::printf(
          "  compact %-6s %-9s %7.1f  x%.1f the scalar model on one core (19 tuples, u8 indices)\n",
          k.name, threads == 1 ? "one core" : "two cores", r->second / 1e6,
          r->second / scalar->second);
    }
  }
  return 0;
}
