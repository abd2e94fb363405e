// SPDX-License-Identifier: Apache-2.0
// What a platform run is asked to do, and what it reports back.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/link_stream_layout.hpp"
#include "tb/mismatch_diagnosis.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/wave_dump.hpp"

namespace emo::cosim {

// Faults a test can inject to prove they are reported, not hidden.
struct FaultInjection {
  std::optional<std::uint64_t> keep_stream_bytes;  // the link loses every later stream byte
  std::optional<std::uint64_t> flip_stream_byte;   // the link flips a bit of this stream byte
  std::optional<std::uint64_t> keep_table_bytes;   // the same for a parameter table load's bytes
  std::optional<std::uint64_t> flip_table_byte;
  bool skip_table_load = false;  // the CC takes its table for loaded without loading it
  std::uint32_t nios_hang_after_commands = 0;       // the Nios II stops after reading n commands
  std::uint64_t processor_hang_after_cycles = 0;    // the processor's clock stops
  bool send_unknown_command = false;                // the CC sends a command the firmware lacks
  std::optional<std::uint64_t> flip_result_record;  // the result engine flips a bit of result n
  // SystemC's report handler gets one report of this kind at the first nanosecond of the run.
  enum class SystemcReport { None, Info, Warning, Error, Fatal };
  SystemcReport systemc_report = SystemcReport::None;
};

struct PlatformConfig {
  std::string device = "stratix4";
  std::string link = "pcie-paper";
  int replicas = 8;
  double nios_mhz = 100.0;                   // Nios II / Avalon clock
  std::size_t rx_buffer_bytes = 256 * 1024;  // the stream engine's receive buffer
  std::size_t host_chunk_bytes = 64 * 1024;  // the CC's DMA write size
  std::size_t result_burst_records = 32;
  double budget_s = 0;  // the scenario's t_e budget; 0 when none applies
  // A reduced cycle (fewer contributions than the scenario's Mopc) is held against the scenario's
  // required MOPS instead of the full cycle's budget; 0 when none applies.
  double required_mops = 0;
  // The CC schedules and packs a cycle in zero simulated time: as if it overlapped the previous
  // cycle. This many seconds of preparation are counted into t_e instead (its start moves back to
  // the moment the cycle's trace is available); 0 keeps the overlap.
  double host_prep_s = 0;
  // The stream's form (core/link_stream_layout.hpp); a compact cycle whose distinct parameter
  // tuples exceed table_depth entries runs in the paper's form (reported per cycle).
  StreamForm stream = StreamForm::Paper;
  std::size_t table_depth = MaxTableDepth;
  FaultInjection faults;
  // Wrong results of a cycle whose facts are gathered for a diagnosis (docs/design.md §6, "When a
  // result is wrong"); every one is counted whatever this is.
  std::size_t diagnose_count = 3;
  verilated::WaveOptions wave;  // dump the processor and the platform's activity
  // The simulation's shortcuts, each with a switch that turns it off; the suite requires the same
  // results, cycle counts and t_e both ways (docs/design.md §6).
  bool skip_idle_rounds = true;  // clock no whole 14-cycle round in which nothing is in flight
  verilated::StageGating stage_gating =
      verilated::StageGating::Gated;  // Ungated: the reference model
  // Time the run's parts into PlatformReport::parts (bench/bench_platform): the processor model's
  // every settle and clock edge is timed, two clock reads each; off, nothing is.
  bool time_parts = false;
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;  // contributions
};

struct CycleReport {
  std::size_t index = 0;
  std::uint64_t emotions = 0, contributions = 0;
  std::uint64_t stream_bytes = 0, beats = 0;
  StreamForm form = StreamForm::Paper;  // as run: the paper's when a compact cycle fell back
  std::string fallback;                 // why a cycle asked to be compact ran in the paper's form
  std::uint64_t table_entries = 0;      // the parameter table the cycle used (compact)
  std::uint64_t table_load_bytes =
      0;                     // a table load before the cycle: its bytes on the link; 0 if none
  double table_load_s = 0;   // and its time, which t_e includes
  double t_e_s = 0;          // CC's first byte (or trace available, host_prep_s) to its last result
  double budget_s = 0;       // what t_e is held against; 0 when it is not (a reduced cycle)
  double required_mops = 0;  // what a reduced cycle's MOPS is held against; 0 when not
  bool budget_met = false;   // t_e <= budget_s, or for a reduced cycle MOPS >= required_mops
  double host_prep_wall_s = 0;     // the CC's schedule and pack, this machine's wall time
  double host_prep_counted_s = 0;  // the part of t_e that is host preparation (host_prep_s)
  double mops = 0;                 // contributions / t_e, in millions per second
  std::uint64_t processor_cycles = 0, evaluated_cycles = 0, stall_cycles = 0;
  double slot_utilization = 0;       // contributions / (beats x R)
  double scheduler_utilization = 0;  // the same for the schedule as planned
  double link_utilization = 0;       // downstream wire busy / t_e
  std::uint64_t matched = 0, mismatched = 0, missing = 0, unexpected = 0;
  std::vector<std::string> problems;  // scoreboard lines
  // The first wrong results as the run saw them, and their diagnoses (cosim/mismatch_triage);
  // both empty while every result matches.
  std::vector<tb::EmotionMismatch> mismatch_facts;
  std::vector<tb::MismatchDiagnosis> diagnoses;
  std::string error;                   // a platform fault; empty when the cycle completed
  std::vector<std::uint32_t> results;  // es per emotion in input order (hardware's)
};

struct LatencyCheck {
  std::string what;
  int expected = 0, measured = 0;
  bool ok() const { return expected == measured; }
};

// Where a run's wall time went, this machine's seconds (PlatformConfig::time_parts; zero when
// not timed). The CC's preparation is in each cycle's host_prep_wall_s; the rest of wall_s is the
// platform itself: the SystemC kernel, the link, the firmware and the engines.
struct RunParts {
  double latency_s = 0;  // measuring the latencies, on models of their own, before the run
  double rtl_s = 0;      // the Verilated processor: its settles and clock edges
  double check_s = 0;    // the golden model and the scoreboard, at each cycle's end
};

struct PlatformReport {
  std::string device, link;
  int replicas = 0;
  double fmax_mhz = 0;
  bool fmax_extrapolated = false;
  double link_contribution_rate = 0;          // contributions/s the link carries at 24 B each
  StreamForm stream = StreamForm::Paper;      // the form asked for
  double compact_link_contribution_rate = 0;  // the same at the compact form's bytes
  std::vector<LatencyCheck> latencies;
  std::vector<CycleReport> cycles;
  std::string firmware_error;  // the firmware or platform stopped answering
  std::string wave_path;       // the dump written, if one was asked for
  // What SystemC's report handler counted during the run; an error fails it.
  int systemc_warnings = 0, systemc_errors = 0;
  double wall_s = 0;
  RunParts parts;

  bool ok() const;
};

}  // namespace emo::cosim
