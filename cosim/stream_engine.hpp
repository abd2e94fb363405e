// SPDX-License-Identifier: Apache-2.0
// The stream engine: takes the CC's packed beat stream from the link's receive window, checks
// it (header sequence, beat count, length, CRC-32) and hands its beats to the processor's
// FIFO-in, each no earlier than the moment its last byte arrived. Registers at EMO_STREAM_BASE.
//
// The receive buffer holds `rx_capacity` bytes; a link write that does not fit waits for room
// (the link's flow control), which the processor frees as FIFO-in takes beats.
#pragma once

#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <deque>
#include <string>
#include <systemc>
#include <tlm>

#include "core/beat.hpp"
#include "core/emo_regs.h"
#include "cosim/irq_line.hpp"
#include "cosim/stream_format.hpp"
#include "cosim/table_port.hpp"

namespace emo::cosim {

class StreamEngine : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<StreamEngine> regs;
  tlm_utils::simple_target_socket<StreamEngine> rx_window;

  // `table`: the parameter table a compact stream's indices must stay within.
  StreamEngine(sc_core::sc_module_name name, IrqLine& irq, int processor_replicas,
               std::size_t rx_capacity, const TablePort& table);

  // The processor's side. A beat is available at time t once its bytes have arrived by t.
  bool started() const { return started_; }
  bool finished() const;
  const sc_core::sc_event& start_event() const { return start_event_; }
  const sc_core::sc_event& data_event() const { return data_event_; }
  const sc_core::sc_event& stop_event() const { return stop_event_; }
  const Beat* head(const sc_core::sc_time& t) const;
  bool has_queued_beats() const { return !queue_.empty(); }
  const sc_core::sc_time& head_ready() const { return queue_.front().ready; }
  void pop(const sc_core::sc_time& t);  // FIFO-in took the head beat at t
  // Every beat of the programmed stream has been taken (or the stream is in error / aborted).
  bool delivering_done() const { return finished() || (started_ && beats_delivered_ == beats_); }

  // Every byte of the programmed stream is here: nothing more will arrive for it.
  bool all_bytes_received() const { return started_ && bytes_received_ >= bytes_; }
  std::uint64_t beats_delivered() const { return beats_delivered_; }
  std::uint64_t bytes_received() const { return bytes_received_; }
  std::uint32_t status() const { return status_; }
  const std::string& error_text() const { return error_text_; }
  std::uint64_t rx_level() const { return rx_level_; }

 private:
  struct TimedBeat {
    Beat beat;
    sc_core::sc_time ready;
    std::size_t bytes;
  };

  void reg_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void rx_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void start();
  void abort();
  void fail(std::uint32_t code, const std::string& why, const sc_core::sc_time& at);
  void check_header();
  void check_complete(const sc_core::sc_time& at);
  void raise_at(std::uint32_t status_bits, const sc_core::sc_time& at);
  void apply_pending_status();  // SC_METHOD: the status change falls due
  void reset_stream();

  IrqLine& irq_;
  const TablePort& table_;
  int processor_replicas_;
  std::size_t rx_capacity_;

  // Registers.
  std::uint32_t control_irq_enable_ = 0, status_ = 0;
  std::uint32_t replicas_ = 0, beats_ = 0, bytes_ = 0, crc_expected_ = 0, sequence_ = 0;
  std::uint32_t form_ = EMO_STREAM_FORM_PAPER;

  // The stream in flight.
  StreamParser parser_;
  std::deque<TimedBeat> queue_;
  std::vector<ParsedBeat> parsed_;
  std::uint64_t rx_level_ = 0;  // bytes held: queued beats and the partial record
  std::uint64_t bytes_received_ = 0, beats_delivered_ = 0;
  std::uint32_t crc_ = 0;
  bool started_ = false, aborted_ = false, header_checked_ = false;
  std::string error_text_;

  std::uint32_t pending_status_ = 0;
  sc_core::sc_event pending_event_, start_event_, data_event_, stop_event_, space_event_;
};

}  // namespace emo::cosim
