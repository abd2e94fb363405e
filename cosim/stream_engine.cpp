// SPDX-License-Identifier: Apache-2.0
#include "cosim/stream_engine.hpp"

#include "core/crc32.hpp"
#include "core/emo_regs.h"
#include "cosim/register_target.hpp"

namespace emo::cosim {

using sc_core::sc_time;

StreamEngine::StreamEngine(sc_core::sc_module_name name, IrqLine& irq, int processor_replicas,
                           std::size_t rx_capacity, const TablePort& table)
    : sc_module(name),
      regs("regs"),
      rx_window("rx_window"),
      irq_(irq),
      table_(table),
      processor_replicas_(processor_replicas),
      rx_capacity_(rx_capacity),
      parser_(processor_replicas) {
  regs.register_b_transport(this, &StreamEngine::reg_transport);
  rx_window.register_b_transport(this, &StreamEngine::rx_transport);
  SC_HAS_PROCESS(StreamEngine);
  SC_METHOD(apply_pending_status);
  sensitive << pending_event_;
  dont_initialize();
}

bool StreamEngine::finished() const {
  return (status_ & (EMO_STATUS_DONE | EMO_STATUS_ERROR)) || aborted_;
}

void StreamEngine::reset_stream() {
  parser_ = StreamParser(processor_replicas_);
  queue_.clear();
  rx_level_ = 0;
  bytes_received_ = 0;
  beats_delivered_ = 0;
  crc_ = 0;
  header_checked_ = false;
  space_event_.notify(sc_core::SC_ZERO_TIME);
}

void StreamEngine::reg_transport(tlm::tlm_generic_payload& trans, sc_time&) {
  serve_registers(
      trans, 0xFF,
      [this](std::uint32_t offset, std::uint32_t v) {
        switch (offset) {
          case EMO_STREAM_CONTROL:
            control_irq_enable_ = v & EMO_CONTROL_IRQ_ENABLE;
            if (v & EMO_CONTROL_ABORT) abort();
            if (v & EMO_CONTROL_START) start();
            break;
          case EMO_STREAM_STATUS:
            status_ &= ~(v & (EMO_STATUS_DONE | EMO_STATUS_ERROR | 0xFF00u));
            if (!(status_ & EMO_STATUS_ERROR)) status_ &= ~0xFF00u;
            irq_.set(false);
            break;
          default:
            store_register(offset, v,
                           {{EMO_STREAM_REPLICAS, &replicas_},
                            {EMO_STREAM_BEATS, &beats_},
                            {EMO_STREAM_BYTES, &bytes_},
                            {EMO_STREAM_CRC, &crc_expected_},
                            {EMO_STREAM_SEQUENCE, &sequence_},
                            {EMO_STREAM_FORM, &form_}});
        }
      },
      [this](std::uint32_t offset) {
        return register_value(
            offset, {{EMO_STREAM_STATUS, status_},
                     {EMO_STREAM_REPLICAS, replicas_},
                     {EMO_STREAM_BEATS, beats_},
                     {EMO_STREAM_BYTES, bytes_},
                     {EMO_STREAM_CRC, crc_expected_},
                     {EMO_STREAM_SEQUENCE, sequence_},
                     {EMO_STREAM_FORM, form_},
                     {EMO_STREAM_BEATS_DONE, static_cast<std::uint32_t>(beats_delivered_)},
                     {EMO_STREAM_BYTES_DONE, static_cast<std::uint32_t>(bytes_received_)}});
      });
}

void StreamEngine::start() {
  started_ = true;
  aborted_ = false;
  status_ = EMO_STATUS_BUSY;
  error_text_.clear();
  const sc_time now = sc_core::sc_time_stamp();
  if (static_cast<int>(replicas_) > processor_replicas_ || replicas_ == 0) {
    fail(EMO_STREAM_ERR_REPLICAS, "programmed for " + std::to_string(replicas_) + " slots", now);
  }
  check_header();
  check_complete(now);
  start_event_.notify(sc_core::SC_ZERO_TIME);
}

void StreamEngine::abort() {
  aborted_ = true;
  started_ = false;
  status_ &= ~EMO_STATUS_BUSY;
  reset_stream();
  stop_event_.notify(sc_core::SC_ZERO_TIME);
}

void StreamEngine::fail(std::uint32_t code, const std::string& why, const sc_time& at) {
  if (status_ & EMO_STATUS_ERROR || pending_status_ & EMO_STATUS_ERROR) return;
  error_text_ = why;
  raise_at(EMO_STATUS_ERROR | (code << 8), at);
}

void StreamEngine::raise_at(std::uint32_t status_bits, const sc_time& at) {
  pending_status_ |= status_bits;
  const sc_time now = sc_core::sc_time_stamp();
  pending_event_.notify(at > now ? at - now : sc_core::SC_ZERO_TIME);
}

void StreamEngine::apply_pending_status() {
  status_ = (status_ & ~EMO_STATUS_BUSY) | pending_status_;
  pending_status_ = 0;
  started_ = false;
  if (control_irq_enable_) irq_.set(true);
  reset_stream();
  stop_event_.notify(sc_core::SC_ZERO_TIME);
}

void StreamEngine::check_header() {
  if (header_checked_ || !started_ || !parser_.header()) return;
  header_checked_ = true;
  const StreamHeader& h = *parser_.header();
  const sc_time now = sc_core::sc_time_stamp();
  if (h.sequence != sequence_) {
    fail(
        EMO_STREAM_ERR_SEQUENCE,
        "stream sequence " + std::to_string(h.sequence) + ", expected " + std::to_string(sequence_),
        now);
  } else if ((h.form == StreamForm::Compact) != (form_ == EMO_STREAM_FORM_COMPACT)) {
    fail(EMO_STREAM_ERR_FORMAT,
         std::string("stream packed in the ") + stream_form_name(h.form) +
             " form, programmed for the " +
             (form_ == EMO_STREAM_FORM_COMPACT ? "compact" : "paper") + " one",
         now);
  } else if (h.beats != beats_ || h.replicas != replicas_) {
    fail(EMO_STREAM_ERR_FORMAT,
         "stream header says " + std::to_string(h.beats) + " beats of " +
             std::to_string(h.replicas) + " slots, programmed " + std::to_string(beats_) + " of " +
             std::to_string(replicas_),
         now);
  }
}

void StreamEngine::check_complete(const sc_time& at) {
  if (!started_ || pending_status_ != 0) return;
  if (bytes_received_ == bytes_ && crc_ != crc_expected_) {
    fail(EMO_STREAM_ERR_CRC, "CRC-32 of the received stream does not match the descriptor", at);
    return;
  }
  if (bytes_received_ == bytes_ && beats_delivered_ == beats_) raise_at(EMO_STATUS_DONE, at);
}

void StreamEngine::rx_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
  if (!trans.is_write()) {
    trans.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  const std::size_t length = trans.get_data_length();
  while (rx_level_ + length > rx_capacity_ && rx_level_ > 0) sc_core::wait(space_event_);
  const sc_time arrival = sc_core::sc_time_stamp() + delay;
  const std::uint8_t* data = trans.get_data_ptr();
  crc_ = crc32(data, length, crc_);
  bytes_received_ += length;
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  if (started_ && bytes_received_ > bytes_) {
    fail(EMO_STREAM_ERR_FORMAT, "more bytes than the programmed " + std::to_string(bytes_),
         arrival);
    return;
  }
  const std::uint64_t consumed_before = parser_.bytes_consumed();
  parsed_.clear();
  parser_.set_table_entries(table_.entries());
  if (!parser_.feed(data, length, parsed_)) {
    const std::uint32_t code =
        parser_.error() == StreamParser::Error::Replicas ? EMO_STREAM_ERR_REPLICAS
        : parser_.error() == StreamParser::Error::Index  ? EMO_STREAM_ERR_INDEX
                                                         : EMO_STREAM_ERR_FORMAT;
    fail(code, parser_.error_text(), arrival);
    return;
  }
  // The buffer holds the records of queued beats; the header and a partial record are counted
  // as they stand.
  rx_level_ += parser_.bytes_consumed() - consumed_before;
  for (const ParsedBeat& b : parsed_) queue_.push_back({b.beat, arrival, b.bytes});
  if (!parsed_.empty()) data_event_.notify(delay);
  check_header();
  check_complete(arrival);
}

const Beat* StreamEngine::head(const sc_time& t) const {
  if (!started_ || queue_.empty() || queue_.front().ready > t) return nullptr;
  return &queue_.front().beat;
}

void StreamEngine::pop(const sc_time& t) {
  rx_level_ -= std::min<std::uint64_t>(rx_level_, queue_.front().bytes);
  queue_.pop_front();
  if (queue_.empty()) rx_level_ = 0;
  ++beats_delivered_;
  const sc_time now = sc_core::sc_time_stamp();
  space_event_.notify(t > now ? t - now : sc_core::SC_ZERO_TIME);
  check_complete(t);
}

}  // namespace emo::cosim
