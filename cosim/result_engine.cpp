// SPDX-License-Identifier: Apache-2.0
#include "cosim/result_engine.hpp"

#include "core/emo_regs.h"
#include "cosim/register_target.hpp"

namespace emo::cosim {

using sc_core::sc_time;

ResultEngine::ResultEngine(sc_core::sc_module_name name, IrqLine& irq, std::size_t burst_records)
    : sc_module(name), regs("regs"), to_host("to_host"), irq_(irq), burst_records_(burst_records) {
  regs.register_b_transport(this, &ResultEngine::reg_transport);
  SC_HAS_PROCESS(ResultEngine);
  SC_METHOD(apply_done);
  sensitive << done_event_;
  dont_initialize();
}

void ResultEngine::reg_transport(tlm::tlm_generic_payload& trans, sc_time&) {
  serve_registers(
      trans, 0xFF,
      [this](std::uint32_t offset, std::uint32_t v) {
        switch (offset) {
          case EMO_RESULT_CONTROL:
            control_irq_enable_ = v & EMO_CONTROL_IRQ_ENABLE;
            if (v & EMO_CONTROL_ABORT) {
              started_ = false;
              finished_ = true;
              status_ &= ~EMO_STATUS_BUSY;
              burst_.clear();
            }
            if (v & EMO_CONTROL_START) {
              started_ = true;
              finished_ = false;
              status_ = EMO_STATUS_BUSY;
              accepted_ = written_ = 0;
              burst_.clear();
            }
            break;
          case EMO_RESULT_STATUS:
            status_ &= ~(v & (EMO_STATUS_DONE | EMO_STATUS_ERROR));
            irq_.set(false);
            break;
          case EMO_RESULT_HOST_LO:
            host_address_ = (host_address_ & ~0xFFFFFFFFull) | v;
            break;
          case EMO_RESULT_HOST_HI:
            host_address_ = (host_address_ & 0xFFFFFFFFull) | std::uint64_t{v} << 32;
            break;
          default:
            store_register(offset, v, {{EMO_RESULT_COUNT, &count_}});
        }
      },
      [this](std::uint32_t offset) {
        return register_value(
            offset, {{EMO_RESULT_STATUS, status_},
                     {EMO_RESULT_HOST_LO, static_cast<std::uint32_t>(host_address_)},
                     {EMO_RESULT_HOST_HI, static_cast<std::uint32_t>(host_address_ >> 32)},
                     {EMO_RESULT_COUNT, count_},
                     {EMO_RESULT_COUNT_DONE, static_cast<std::uint32_t>(written_)}});
      });
}

void ResultEngine::accept(const ResultRecord& record, const sc_time& t) {
  if (!started_) return;  // results after an abort are dropped, as the hardware would
  const std::size_t at = burst_.size();
  burst_.resize(at + ResultRecordBytes);
  ResultRecord sent = record;
  if (flip_record_ && *flip_record_ == results_seen_) sent.es ^= 1u;
  ++results_seen_;
  pack_result(sent, burst_.data() + at);
  ++accepted_;
  if (burst_.size() >= burst_records_ * ResultRecordBytes || accepted_ == count_) flush(t);
}

void ResultEngine::flush(const sc_time& t) {
  if (burst_.empty()) return;
  tlm::tlm_generic_payload trans;
  trans.set_command(tlm::TLM_WRITE_COMMAND);
  trans.set_address(host_address_ + written_ * ResultRecordBytes);
  trans.set_data_ptr(burst_.data());
  trans.set_data_length(static_cast<unsigned int>(burst_.size()));
  trans.set_streaming_width(static_cast<unsigned int>(burst_.size()));
  const sc_time now = sc_core::sc_time_stamp();
  sc_time delay = t > now ? t - now : sc_core::SC_ZERO_TIME;
  to_host->b_transport(trans, delay);
  written_ += burst_.size() / ResultRecordBytes;
  burst_.clear();
  if (trans.get_response_status() != tlm::TLM_OK_RESPONSE) {
    status_ = (status_ & ~EMO_STATUS_BUSY) | EMO_STATUS_ERROR;
    started_ = false;
    finished_ = true;
    if (control_irq_enable_) irq_.set(true);
    return;
  }
  if (written_ >= count_) {
    started_ = false;
    finished_ = true;
    done_event_.notify(delay);  // done once the last burst has left the wire
  }
}

void ResultEngine::apply_done() {
  status_ = (status_ & ~EMO_STATUS_BUSY) | EMO_STATUS_DONE;
  if (control_irq_enable_) irq_.set(true);
}

}  // namespace emo::cosim
