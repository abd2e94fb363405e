// SPDX-License-Identifier: Apache-2.0
#include "cosim/processor_model.hpp"

#include <cmath>

#include "cosim/processor_timing.hpp"

namespace emo::cosim {

using sc_core::sc_time;

ProcessorModel::ProcessorModel(sc_core::sc_module_name name,
                               std::unique_ptr<verilated::ProcessorDriver> dut,
                               sc_time clock_period, sc_time lookahead, StreamEngine& stream,
                               TablePort& table, ResultEngine& results)
    : sc_module(name),
      dut_(std::move(dut)),
      period_(clock_period),
      lookahead_(lookahead),
      stream_(stream),
      table_(table),
      results_(results),
      idle_cycles_(processor_idle_cycles()) {
  SC_HAS_PROCESS(ProcessorModel);
  SC_THREAD(run);
}

void ProcessorModel::on_progress(std::function<void(std::uint64_t)> callback,
                                 std::uint64_t every_cycles) {
  progress_ = std::move(callback);
  progress_every_ = every_cycles;
}

bool ProcessorModel::pipeline_idle() const {
  const auto o = dut_->observe();
  return quiet_cycles_ > idle_cycles_ && o.in_level == 0 && o.out_level == 0;
}

namespace {

// Runs `step`, adding its wall time to `sum` when `timed`.
template <class Step>
void run_timed(bool timed, std::chrono::steady_clock::duration& sum, Step&& step) {
  if (!timed) {
    step();
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  step();
  sum += std::chrono::steady_clock::now() - start;
}

}  // namespace

void ProcessorModel::settle() {
  run_timed(time_evaluation_, rtl_wall_, [this] { dut_->settle(); });
}

void ProcessorModel::tick_at(const sc_time& t) {
  const auto rise_ps = static_cast<std::uint64_t>(t.value());  // SystemC's default resolution: 1 ps
  run_timed(time_evaluation_, rtl_wall_, [this, rise_ps] { dut_->tick_at(rise_ps); });
}

void ProcessorModel::cycle(const sc_time& t) {
  const Beat* beat = stream_.head(t);
  dut_->present(beat);
  dut_->set_out_ready(true);
  settle();
  const bool taken = beat != nullptr && dut_->in_ready();
  if (dut_->out_valid()) {
    dut_->read_results(out_);
    for (int r = 0; r < dut_->replicas(); ++r) {
      if (!out_.slots[r].valid) continue;
      results_.accept({out_.slots[r].tag, static_cast<std::uint8_t>(r), out_.slots[r].es}, t);
      ++stats_.results;
      stats_.last_result = t;
      stats_.result_times_ps.push_back(static_cast<std::uint64_t>(t.value()));
    }
  }
  const verilated::ProcessorObservation before = dut_->observe();
  if (before.stall) ++stats_.stall_cycles;
  if (probe_ && dut_->wave_open()) dut_->set_probe(probe_(t));
  tick_at(t);
  next_rise_ = t + period_;
  const unsigned in_level = dut_->observe().in_level;
  // A beat that left FIFO-in at this edge entered the replicas' lanes in the phase before it (a
  // compact beat an edge later, after its table read: docs/design.md §6).
  if (taken) compact_beats_ = beat->compact;
  if (before.in_level + (taken ? 1u : 0u) > in_level) {
    stats_.beat_lanes.push_back(
        static_cast<std::uint8_t>((before.phase + (compact_beats_ ? 1u : 0u)) % Lanes));
    stats_.beat_times_ps.push_back(static_cast<std::uint64_t>(t.value()));
  }
  // A beat waits in FIFO-in for its lane's phase before the replicas take it: nothing is known
  // to be drained until FIFO-in has been empty for a whole pipeline's latency.
  if (in_level != 0) quiet_cycles_ = 0;
  ++stats_.cycles;
  ++stats_.evaluated_cycles;
  ++quiet_cycles_;
  if (taken) {
    int used = 0;
    for (int r = 0; r < dut_->replicas(); ++r) used += beat->slots[r].valid ? 1 : 0;
    if (stats_.beats_taken == 0) stats_.first_beat = t;
    ++stats_.beats_taken;
    stats_.slots_used += static_cast<std::uint64_t>(used);
    if (used > 0) quiet_cycles_ = 0;
    stream_.pop(t);
  }
  if (progress_ && stats_.evaluated_cycles % progress_every_ == 0) progress_(stats_.slots_used);
}

sc_time ProcessorModel::next_edge(const sc_time& at) const {
  return std::max(next_rise_, period_ * std::ceil(at / period_));
}

void ProcessorModel::write_pending_table_entries() {
  sc_time t = next_edge(sc_core::sc_time_stamp());
  while (table_.has_pending_writes()) {
    const TableWrite w = table_.pop_write();
    dut_->present(nullptr);
    dut_->write_table(w.index, w.entry);
    settle();
    tick_at(t);
    t += period_;
  }
  next_rise_ = t;
}

void ProcessorModel::run() {
  // No beat will come any more, and the results are out or nothing is in flight (a missing
  // result will never come: the firmware's timeout reports it).
  auto run_over = [this] {
    const bool inputs_over = stream_.finished() || stream_.delivering_done();
    const bool results_over = !results_.started() || results_.finished();
    return inputs_over && (results_over || pipeline_idle());
  };
  auto hung = [this] { return hang_after_ != 0 && run_cycles_ >= hang_after_; };
  for (;;) {
    for (;;) {
      write_pending_table_entries();
      if (stream_.started()) break;
      sc_core::wait(stream_.start_event() | table_.write_event());
    }
    run_cycles_ = 0;
    sc_time t = next_edge(sc_core::sc_time_stamp());
    for (;;) {
      if (run_over()) break;
      if (hung()) {
        // A hung processor: no more clock until the firmware gives up and aborts the stream.
        while (!stream_.finished()) sc_core::wait(stream_.stop_event());
        break;
      }
      if (pipeline_idle() && !stream_.has_queued_beats()) {
        // Nothing to do until data arrives: sleep, then skip whole 14-cycle rounds (or, with the
        // skip off, evaluate those same rounds: the same cycles either way).
        const sc_time now = sc_core::sc_time_stamp();
        if (t > now) sc_core::wait(t - now);
        if (!stream_.has_queued_beats() && !stream_.finished()) {
          sc_core::wait(stream_.data_event() | stream_.stop_event());
        }
        const sc_time wake = stream_.has_queued_beats()
                                 ? std::max(sc_core::sc_time_stamp(), stream_.head_ready())
                                 : sc_core::sc_time_stamp();
        if (wake > t) {
          const auto idle = static_cast<std::uint64_t>((wake - t) / period_);
          const std::uint64_t skipped = idle - idle % static_cast<std::uint64_t>(Lanes);
          if (skip_idle_rounds_) {
            t += period_ * static_cast<double>(skipped);
            stats_.cycles += skipped;
            run_cycles_ += skipped;
          } else {
            for (std::uint64_t k = 0; k < skipped; ++k) {
              cycle(t);
              t += period_;
              ++run_cycles_;
            }
          }
        }
        continue;
      }
      // Run as far ahead as the inputs are known: a latency ahead of the present, or to the end
      // once the whole stream has arrived.
      const bool inputs_over = stream_.finished() || stream_.delivering_done();
      const sc_time horizon = (inputs_over || stream_.all_bytes_received())
                                  ? t + period_ * static_cast<double>(FreeRunCycles)
                                  : sc_core::sc_time_stamp() + lookahead_;
      while (t < horizon) {
        cycle(t);
        t += period_;
        ++run_cycles_;
        if (hung() || run_over()) break;
      }
      const sc_time now = sc_core::sc_time_stamp();
      if (t > now) sc_core::wait(t - now);
    }
  }
}

}  // namespace emo::cosim
