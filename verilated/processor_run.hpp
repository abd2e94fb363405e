// SPDX-License-Identifier: Apache-2.0
// Runs a beat stream through a ProcessorDriver with ready/valid handshakes on both FIFOs and
// collects every result, with the cycle it was taken at.
#pragma once

#include <cstdint>
#include <vector>

#include "verilated/processor_driver.hpp"

namespace emo::verilated {

struct ProcessorResult {
  int replica = 0;
  std::uint16_t tag = 0;
  std::uint32_t es = 0;
  std::uint64_t cycle = 0;  // the edge (1-based) at which FIFO-out handed it over
};

struct ProcessorRunStats {
  std::uint64_t cycles = 0;
  std::uint64_t stall_cycles = 0;
  std::uint64_t beats_taken = 0;
  bool timed_out = false;
};

// `offer(cycle)` says whether the source presents its next beat this cycle (bursts);
// `ready(cycle)` is FIFO-out's out_ready. Stops once `expected_results` results are out, or
// after `max_cycles` (timed_out).
template <class Offer, class Ready>
std::vector<ProcessorResult> run_beats(ProcessorDriver& dut, const std::vector<Beat>& beats,
                                       std::size_t expected_results, Offer&& offer, Ready&& ready,
                                       ProcessorRunStats& stats, std::uint64_t max_cycles) {
  std::vector<ProcessorResult> results;
  results.reserve(expected_results);
  std::size_t next = 0;
  ResultBeat out;
  for (std::uint64_t cycle = 1; results.size() < expected_results; ++cycle) {
    if (cycle > max_cycles) {
      stats.timed_out = true;
      break;
    }
    const bool presenting = next < beats.size() && offer(cycle);
    dut.present(presenting ? &beats[next] : nullptr);
    const bool out_ready = ready(cycle);
    dut.set_out_ready(out_ready);
    dut.settle();
    const bool beat_taken = presenting && dut.in_ready();
    if (dut.out_valid() && out_ready) {
      dut.read_results(out);
      for (int r = 0; r < dut.replicas(); ++r) {
        if (out.slots[r].valid) results.push_back({r, out.slots[r].tag, out.slots[r].es, cycle});
      }
    }
    if (dut.observe().stall) ++stats.stall_cycles;
    dut.tick();
    stats.cycles = cycle;
    if (beat_taken) {
      ++next;
      ++stats.beats_taken;
    }
  }
  return results;
}

}  // namespace emo::verilated
