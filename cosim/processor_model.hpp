// SPDX-License-Identifier: Apache-2.0
// The Verilated emo_processor inside the platform, clocked at its preset's Fmax.
//
// One SystemC thread advances the RTL many cycles per activation in a plain C++ loop (an
// sc_clock edge per cycle would cost more than the RTL itself), ahead of SystemC time as
// TLM-2.0 temporal decoupling allows. It may run ahead only as far as it knows its inputs:
// anything the link has not delivered yet arrives at least one link latency after the present,
// so each activation covers up to one latency of cycles; once the whole stream has arrived it
// runs freely to the end. Results go to the result engine stamped with their cycle's time.
//
// When the pipeline is empty and no beat is waiting, the thread sleeps until data or a stop
// instead of clocking idle cycles, and on waking skips a multiple of 14 idle cycles without
// evaluating them: the lanes, the phase and every valid bit are then exactly as if it had
// clocked them (an idle cycle adds -0.0 to each lane sum and changes no bit).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <systemc>
#include <vector>

#include "cosim/result_engine.hpp"
#include "cosim/stream_engine.hpp"
#include "cosim/table_port.hpp"
#include "verilated/processor_driver.hpp"

namespace emo::cosim {

struct ProcessorStats {
  std::uint64_t cycles = 0;            // clock cycles of simulated time while running
  std::uint64_t evaluated_cycles = 0;  // of which the RTL was evaluated (the rest were idle)
  std::uint64_t stall_cycles = 0;      // replicas held: FIFO-out full
  std::uint64_t beats_taken = 0;
  std::uint64_t slots_used = 0;  // contributions taken into the replicas
  std::uint64_t results = 0;
  sc_core::sc_time first_beat = sc_core::SC_ZERO_TIME, last_result = sc_core::SC_ZERO_TIME;
  // For the diagnosis of a wrong result (docs/design.md §6, "When a result is wrong"): the
  // accumulator lane of each beat and when it left FIFO-in, in stream order, and when each result
  // left FIFO-out, in the order the result records reach host memory (picoseconds of simulated
  // time). A push_back a beat and a result: within the noise of a run (docs/results.md).
  std::vector<std::uint8_t> beat_lanes;
  std::vector<std::uint64_t> beat_times_ps;
  std::vector<std::uint64_t> result_times_ps;
};

class ProcessorModel : public sc_core::sc_module {
 public:
  ProcessorModel(sc_core::sc_module_name name, std::unique_ptr<verilated::ProcessorDriver> dut,
                 sc_core::sc_time clock_period, sc_core::sc_time lookahead, StreamEngine& stream,
                 TablePort& table, ResultEngine& results);

  int replicas() const { return dut_->replicas(); }
  sc_core::sc_time clock_period() const { return period_; }
  const ProcessorStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }
  // Called every `every_cycles` evaluated cycles with the contributions taken so far.
  void on_progress(std::function<void(std::uint64_t)> callback, std::uint64_t every_cycles);
  // Fault injection: after `cycles` cycles of a run the clock stops (a hung processor).
  void inject_hang_after(std::uint64_t cycles) { hang_after_ = cycles; }
  // Off: every cycle is evaluated, idle ones too (the idle-round skip's switch).
  void skip_idle_rounds(bool skip) { skip_idle_rounds_ = skip; }
  verilated::ProcessorDriver& driver() { return *dut_; }
  // On: the wall time spent evaluating the model (its settles and edges) is summed, rtl_wall_s().
  void time_evaluation(bool on) { time_evaluation_ = on; }
  double rtl_wall_s() const { return std::chrono::duration<double>(rtl_wall_).count(); }
  // While a waveform dump is open, the platform's activity at each cycle's time goes into it, as
  // the probe words that `source` fills (their meaning: platform_probe.hpp).
  void probe_platform(std::function<verilated::ProbeVector(const sc_core::sc_time&)> source) {
    probe_ = std::move(source);
  }

 private:
  void run();
  bool pipeline_idle() const;
  void cycle(const sc_core::sc_time& t);
  // The model's settle() and tick_at(), timed when asked to be.
  void settle();
  void tick_at(const sc_core::sc_time& t);
  // Clocks the table port's pending entries into the RTL, one an edge, while no stream runs (the
  // firmware loads the table between runs; the RTL asserts no write meets a compact beat).
  void write_pending_table_entries();
  // The first clock edge at or after `at`: edges fall on multiples of the period from time zero,
  // and never before the RTL's last one.
  sc_core::sc_time next_edge(const sc_core::sc_time& at) const;

  std::unique_ptr<verilated::ProcessorDriver> dut_;
  sc_core::sc_time period_, lookahead_;
  StreamEngine& stream_;
  TablePort& table_;
  ResultEngine& results_;
  sc_core::sc_time next_rise_ = sc_core::SC_ZERO_TIME;  // no edge of the RTL before this
  ProcessorStats stats_;
  std::uint64_t quiet_cycles_ = 0;  // cycles since a contribution last entered or waited in FIFO-in
  std::uint64_t run_cycles_ = 0;
  std::uint64_t hang_after_ = 0;
  bool skip_idle_rounds_ = true;
  std::uint64_t idle_cycles_;  // processor_idle_cycles(), asked once, not every cycle
  std::function<void(std::uint64_t)> progress_;
  std::uint64_t progress_every_ = 0;
  std::function<verilated::ProbeVector(const sc_core::sc_time&)> probe_;
  verilated::ResultBeat out_;
  bool compact_beats_ = false;  // the form of the beats in FIFO-in (one form per attention cycle)
  bool time_evaluation_ = false;
  std::chrono::steady_clock::duration rtl_wall_{};  // in the model's settles and edges, when timed
};

}  // namespace emo::cosim
