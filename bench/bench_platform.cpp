// SPDX-License-Identifier: Apache-2.0
// The platform's cost over the RTL it wraps: one full complex/relaxed/2.0 attention cycle
// (2 M contributions) on Stratix IV / PCIe with 8 replicas, through the whole SystemC platform,
// and through the same Verilated processor driven by a bare C++ loop that offers each beat at the
// cycle its bytes would have crossed the link. Prints wall times, contributions per second and
// the overhead. (A plain program: SystemC elaborates once per process.)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <systemc>
#include <vector>

#include "cosim/platform.hpp"
#include "cosim/stream_format.hpp"
#include "host/link_stream.hpp"
#include "host/stream_scheduler.hpp"
#include "paper/platform_presets.hpp"
#include "paper/scenario.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"
#include "workload/agent/agent_simulator.hpp"

using namespace emo;
using namespace emo::cosim;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int sc_main(int, char**) { return 0; }

int main() {
  const paper::Scenario scenario = paper::parse_scenario("complex/relaxed/2.0");
  workload::AgentSimulator agent(scenario, workload::default_character(), 1);
  const AttentionCycle& cycle = agent.cycle();
  PlatformConfig config;  // stratix4 / pcie-paper
  config.replicas = 8;
  const double period_s =
      1e-6 / paper::fmax_for(paper::find_device(config.device), config.replicas).mhz;
  const paper::LinkPreset& link = paper::find_link(config.link);

  // The bare loop: the same beats, each offered once its last byte has crossed the link.
  const host::Schedule schedule = host::make_schedule(cycle, config.replicas);
  // The beats are parsed from the stream the CC packs, to know where each one's bytes end.
  const std::vector<std::uint8_t> stream = host::pack_stream(cycle, schedule, 1);
  StreamParser parser(config.replicas);
  std::vector<ParsedBeat> parsed;
  if (!parser.feed(stream.data(), stream.size(), parsed)) {
    std::fprintf(stderr, "bench_platform: %s\n", parser.error_text().c_str());
    return 1;
  }
  std::vector<Beat> beats;
  beats.reserve(parsed.size());
  std::vector<std::uint64_t> ready_cycle(parsed.size());
  std::uint64_t offset = stream_prefix_bytes(config.replicas);
  for (std::size_t b = 0; b < parsed.size(); ++b) {
    beats.push_back(parsed[b].beat);
    offset += parsed[b].bytes;
    const double packets = std::ceil(static_cast<double>(offset) / link.max_payload_bytes);
    const double arrival =
        (static_cast<double>(offset) + packets * link.overhead_bytes) * 8.0 / link.bit_rate_bps +
        link.latency_ns * 1e-9;
    ready_cycle[b] = static_cast<std::uint64_t>(std::ceil(arrival / period_s));
  }
  auto dut = verilated::make_processor(config.replicas);
  verilated::ProcessorRunStats bare_stats;
  const auto bare_start = std::chrono::steady_clock::now();
  const auto results = verilated::run_beats(
      *dut, beats, cycle.emotion_count(),
      [&](std::uint64_t c) {
        return bare_stats.beats_taken < beats.size() && c >= ready_cycle[bare_stats.beats_taken];
      },
      [](std::uint64_t) { return true; }, bare_stats, 1ull << 40);
  const double bare_s = seconds_since(bare_start);

  const auto platform_start = std::chrono::steady_clock::now();
  const PlatformReport report = run_platform(config, {cycle});
  const double platform_s = seconds_since(platform_start);

  const double n = static_cast<double>(cycle.contribution_count());
  std::printf(
      "platform overhead, one complex/relaxed/2.0 cycle (%zu contributions), stratix4-pcie, 8 "
      "replicas\n",
      cycle.contribution_count());
  std::printf("  bare C++ loop   %8.2f s  %10.0f contributions/s  %llu cycles, %zu results\n",
              bare_s, n / bare_s, static_cast<unsigned long long>(bare_stats.cycles),
              results.size());
  if (!report.cycles.empty()) {
    std::printf(
        "  SystemC platform %7.2f s  %10.0f contributions/s  %llu cycles (%llu evaluated), %s, t_e "
        "%.3f ms\n",
        platform_s, n / platform_s,
        static_cast<unsigned long long>(report.cycles[0].processor_cycles),
        static_cast<unsigned long long>(report.cycles[0].evaluated_cycles),
        report.ok() ? "PASS" : "FAIL", report.cycles[0].t_e_s * 1e3);
  }
  std::printf("  overhead        %7.1f %% (goal: under 30 %%)\n",
              100.0 * (platform_s / bare_s - 1.0));
  return report.ok() ? 0 : 1;
}
