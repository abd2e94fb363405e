// SPDX-License-Identifier: Apache-2.0
// The result engine: drains FIFO-out and writes 8-byte result records into host memory over the
// link, in bursts of `burst_records`. Registers at EMO_RESULT_BASE. It is always ready: a result
// burst is small beside the stream that produced it, so FIFO-out never waits on the link here.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <optional>
#include <systemc>
#include <tlm>
#include <vector>

#include "cosim/irq_line.hpp"
#include "cosim/stream_format.hpp"

namespace emo::cosim {

class ResultEngine : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<ResultEngine> regs;
  tlm_utils::simple_initiator_socket<ResultEngine> to_host;  // through the link's upstream

  ResultEngine(sc_core::sc_module_name name, IrqLine& irq, std::size_t burst_records);

  bool started() const { return started_; }
  bool finished() const { return finished_; }
  // One result that left FIFO-out at time t (t at or after the current simulation time).
  void accept(const ResultRecord& record, const sc_core::sc_time& t);
  std::uint64_t results_written() const { return written_; }
  // Fault injection: the run's `record`-th result (from 0, over every cycle) leaves with the low
  // bit of its es flipped: a wrong result the RTL did not make, for the diagnosis's tests.
  void inject_es_flip(std::uint64_t record) { flip_record_ = record; }
  std::uint32_t status() const { return status_; }

 private:
  void reg_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void flush(const sc_core::sc_time& t);
  void apply_done();

  IrqLine& irq_;
  std::size_t burst_records_;
  std::uint32_t control_irq_enable_ = 0, status_ = 0;
  std::uint64_t host_address_ = 0;
  std::uint32_t count_ = 0;
  std::uint64_t accepted_ = 0, written_ = 0;
  std::optional<std::uint64_t> flip_record_;
  std::uint64_t results_seen_ = 0;  // over the whole run
  bool started_ = false, finished_ = false;
  std::vector<std::uint8_t> burst_;
  sc_core::sc_event done_event_;
};

}  // namespace emo::cosim
