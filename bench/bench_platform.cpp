// SPDX-License-Identifier: Apache-2.0
// The whole of `make run`'s job, split into its parts, beside the bare RTL: one full
// complex/relaxed/2.0 attention cycle (2 M contributions, seed 1) on Stratix IV / PCIe with 8
// replicas, as `emocosim run` does it (the workload generated, the platform run, the report
// written), once as it runs and once with its parts timed (PlatformConfig::time_parts); then the
// same Verilated processor driven by a bare C++ loop that offers each beat at the cycle its bytes
// would have crossed the link. Prints wall times, the parts' shares and the platform's cost over
// the bare loop. Everything runs on one thread. (A plain program: SystemC elaborates once per
// process, so each platform run is a child process of its own.)
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <systemc>
#include <vector>

#include "cosim/platform.hpp"
#include "cosim/report.hpp"
#include "cosim/stream_format.hpp"
#include "host/link_stream.hpp"
#include "host/stream_scheduler.hpp"
#include "paper/platform_presets.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"
#include "workload/workload_source.hpp"

using namespace emo;
using namespace emo::cosim;

namespace {

constexpr const char* Scenario = "complex/relaxed/2.0";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What one run of the job measured; a child process writes it through a pipe.
struct JobTimes {
  double workload_s = 0, platform_s = 0, output_s = 0;
  double host_prep_s = 0;
  RunParts parts;
  bool ok = false;
  std::uint64_t processor_cycles = 0, evaluated_cycles = 0;
};

PlatformConfig job_config() {
  PlatformConfig config;  // stratix4 / pcie-paper, 8 replicas: make run's platform
  config.replicas = 8;
  return config;
}

// `emocosim run --scenario complex/relaxed/2.0 --platform stratix4-pcie --replicas 8`.
JobTimes run_job(bool time_parts) {
  JobTimes t;
  const auto workload_start = std::chrono::steady_clock::now();
  const workload::Workload work =
      workload::load_workload(workload::WorkloadRequest::from_scenario(Scenario));
  t.workload_s = seconds_since(workload_start);
  PlatformConfig config = job_config();
  config.budget_s = work.budget_s;
  config.time_parts = time_parts;
  const auto platform_start = std::chrono::steady_clock::now();
  const PlatformReport report = run_platform(config, work.cycles);
  t.platform_s = seconds_since(platform_start);
  const auto output_start = std::chrono::steady_clock::now();
  RunContext context{work.source, work.scenario, "stratix4-pcie", work.seed, work.seeded};
  std::ostringstream text;
  print_report(text, context, report);
  const std::string json = report_json(context, report);
  t.output_s = seconds_since(output_start);
  for (const auto& c : report.cycles) t.host_prep_s += c.host_prep_wall_s;
  t.parts = report.parts;
  t.ok = report.ok() && !text.str().empty() && !json.empty();
  if (!report.cycles.empty()) {
    t.processor_cycles = report.cycles[0].processor_cycles;
    t.evaluated_cycles = report.cycles[0].evaluated_cycles;
  }
  return t;
}

// run_job in a child process (a fresh SystemC kernel each time).
bool run_job_apart(bool time_parts, JobTimes& out) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    close(fds[0]);
    const JobTimes t = run_job(time_parts);
    const bool written = write(fds[1], &t, sizeof t) == static_cast<ssize_t>(sizeof t);
    _exit(written ? 0 : 1);
  }
  close(fds[1]);
  const bool read_all = read(fds[0], &out, sizeof out) == static_cast<ssize_t>(sizeof out);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return read_all && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The bare loop: the same beats, each offered once its last byte has crossed the link. Returns
// its wall time.
double bare_loop(std::uint64_t& cycles) {
  const workload::Workload work =
      workload::load_workload(workload::WorkloadRequest::from_scenario(Scenario));
  const AttentionCycle& cycle = work.cycles.at(0);
  const PlatformConfig config = job_config();
  const double period_s =
      1e-6 / paper::fmax_for(paper::find_device(config.device), config.replicas).mhz;
  const paper::LinkPreset& link = paper::find_link(config.link);
  const host::Schedule schedule = host::make_schedule(cycle, config.replicas);
  // The beats are parsed from the stream the CC packs, to know where each one's bytes end.
  const std::vector<std::uint8_t> stream = host::pack_stream(cycle, schedule, 1);
  StreamParser parser(config.replicas);
  std::vector<ParsedBeat> parsed;
  if (!parser.feed(stream.data(), stream.size(), parsed)) {
    std::fprintf(stderr, "bench_platform: %s\n", parser.error_text().c_str());
    return -1;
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
  verilated::ProcessorRunStats stats;
  const auto start = std::chrono::steady_clock::now();
  const auto results = verilated::run_beats(
      *dut, beats, cycle.emotion_count(),
      [&](std::uint64_t c) {
        return stats.beats_taken < beats.size() && c >= ready_cycle[stats.beats_taken];
      },
      [](std::uint64_t) { return true; }, stats, 1ull << 40);
  const double s = seconds_since(start);
  cycles = stats.cycles;
  return results.size() == cycle.emotion_count() ? s : -1;
}

void part(const char* name, double s, double whole) {
  std::printf("    %-46s %7.2f s  %5.1f %%\n", name, s, 100.0 * s / whole);
}

}  // namespace

int sc_main(int, char**) { return 0; }

int main() {
  JobTimes plain, timed;
  if (!run_job_apart(false, plain) || !run_job_apart(true, timed) || !plain.ok || !timed.ok) {
    std::fprintf(stderr, "bench_platform: the job failed\n");
    return 1;
  }
  std::uint64_t bare_cycles = 0;
  const double bare_s = bare_loop(bare_cycles);
  if (bare_s < 0) {
    std::fprintf(stderr, "bench_platform: the bare loop did not return every result\n");
    return 1;
  }

  std::printf("make run's job: one %s cycle, stratix4-pcie, 8 replicas, one thread\n", Scenario);
  const double plain_total = plain.workload_s + plain.platform_s + plain.output_s;
  std::printf("  as it runs: %.2f s (workload %.2f s, platform run %.2f s, report %.3f s)\n",
              plain_total, plain.workload_s, plain.platform_s, plain.output_s);
  const double total = timed.workload_s + timed.platform_s + timed.output_s;
  const RunParts& p = timed.parts;
  const double rest = timed.platform_s - timed.host_prep_s - p.latency_s - p.rtl_s - p.check_s;
  std::printf("  with its parts timed: %.2f s\n", total);
  part("workload (the agent simulator's trace)", timed.workload_s, total);
  part("host preparation (schedule, pack, CRC)", timed.host_prep_s, total);
  part("latency measurement (models of their own)", p.latency_s, total);
  part("RTL evaluation (the Verilated processor)", p.rtl_s, total);
  part("platform (SystemC, link, firmware, engines)", rest, total);
  part("golden model and scoreboard", p.check_s, total);
  part("output (the report, text and JSON)", timed.output_s, total);
  std::printf(
      "  bare C++ loop over the same beats: %.2f s, %llu cycles (the platform's: %llu, %llu "
      "evaluated)\n",
      bare_s, static_cast<unsigned long long>(bare_cycles),
      static_cast<unsigned long long>(plain.processor_cycles),
      static_cast<unsigned long long>(plain.evaluated_cycles));
  std::printf("  the platform run over the bare loop: %.1f %% (goal: under 30 %%)\n",
              100.0 * (plain.platform_s / bare_s - 1.0));
  return 0;
}
