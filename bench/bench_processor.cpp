// SPDX-License-Identifier: Apache-2.0
// What one replica-cycle of the Verilated processor costs, busy (every slot of every beat carries
// a contribution) and bubble (no beat at all, as in a link-bound run), for R = 1, 8 and 16 and
// for the ungated reference model, beside the golden model's cost per contribution: a replica
// evaluates one contribution per busy cycle, so their ratio is what simulating the RTL costs over
// computing the same numbers in C++. Best of a few runs of each; prints one table.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "golden/emotion_model.hpp"
#include "tb/contribution_classes.hpp"
#include "verilated/processor_driver.hpp"

using namespace emo;

namespace {

constexpr int Repeats = 3;
constexpr std::uint64_t BusyBeats = 20'000;
constexpr std::uint64_t BubbleCycles = 200'000;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Beats whose every slot is a one-contribution emotion: the replicas take one each cycle.
std::vector<Beat> dense_beats(int replicas, std::uint64_t count) {
  std::mt19937_64 rng(1);
  std::vector<Beat> beats(count);
  for (std::uint64_t b = 0; b < count; ++b) {
    for (int r = 0; r < replicas; ++r) {
      beats[b].slots[r] = {true, true, true, static_cast<std::uint16_t>(b),
                           tb::random_contribution(rng, {0.0, 0.0})};
    }
  }
  return beats;
}

// ns per replica-cycle of `cycles` cycles, offering `beats` (busy) or nothing (bubbles).
double ns_per_replica_cycle(int replicas, verilated::StageGating gating,
                            const std::vector<Beat>* beats, std::uint64_t cycles) {
  double best = 1e300;
  for (int k = 0; k < Repeats; ++k) {
    auto dut = verilated::make_processor(replicas, gating);
    dut->set_out_ready(true);
    std::uint64_t next = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::uint64_t c = 0; c < cycles; ++c) {
      const Beat* beat = beats != nullptr ? &(*beats)[next % beats->size()] : nullptr;
      dut->present(beat);
      dut->settle();
      if (beat != nullptr && dut->in_ready()) ++next;
      dut->tick();
    }
    best = std::min(best, seconds_since(start));
  }
  return best * 1e9 / (static_cast<double>(cycles) * replicas);
}

double golden_ns_per_contribution() {
  std::mt19937_64 rng(2);
  std::vector<Contribution> contributions(1u << 18);
  for (auto& c : contributions) c = tb::random_contribution(rng, {0.0, 0.0});
  double best = 1e300;
  std::uint32_t sink = 0;
  for (int k = 0; k < Repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    for (const auto& c : contributions) sink ^= golden::contribution_value(c);
    best = std::min(best, seconds_since(start));
  }
  if (sink == 0x12345678u) std::printf(" ");  // keep the loop
  return best * 1e9 / static_cast<double>(contributions.size());
}

void row(const std::string& model, int replicas, verilated::StageGating gating, double golden_ns) {
  const std::vector<Beat> beats = dense_beats(replicas, 4096);
  const double busy = ns_per_replica_cycle(replicas, gating, &beats, BusyBeats);
  const double bubble = ns_per_replica_cycle(replicas, gating, nullptr, BubbleCycles);
  std::printf("  %-26s %3d %12.1f %12.1f %14.1f %9.1f\n", model.c_str(), replicas, busy, bubble,
              golden_ns, busy / golden_ns);
  std::fflush(stdout);
}

}  // namespace

int main() {
  const double golden_ns = golden_ns_per_contribution();
  std::printf(
      "bench_processor: ns per replica-cycle of the Verilated processor (best of %d), and the "
      "golden\n"
      "model's ns per contribution (scalar, one core); ratio = busy / golden\n",
      Repeats);
  std::printf("  %-26s %3s %12s %12s %14s %9s\n", "model", "R", "busy ns", "bubble ns",
              "golden ns/c", "ratio");
  const std::vector<int>& built = verilated::built_replica_counts();
  for (int r : {1, 8, 16}) {
    if (std::find(built.begin(), built.end(), r) == built.end()) continue;
    row("emo_processor_r" + std::to_string(r), r, verilated::StageGating::Gated, golden_ns);
  }
  const int u = verilated::ungated_replica_count();
  if (std::find(built.begin(), built.end(), u) != built.end()) {
    row("emo_processor_r" + std::to_string(u), u, verilated::StageGating::Gated, golden_ns);
  }
  row("emo_processor_ungated_r" + std::to_string(u) + " (ref)", u, verilated::StageGating::Ungated,
      golden_ns);
  return 0;
}
