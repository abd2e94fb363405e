// SPDX-License-Identifier: Apache-2.0
#include "cosim/host_cc.hpp"
#include "cosim/register_target.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "core/byte_order.hpp"
#include "core/emo_regs.h"
#include "core/result_record.hpp"
#include "firmware/emo_firmware.h"

namespace emo::cosim {

using sc_core::SC_MS;
using sc_core::sc_time;

namespace {

constexpr std::uint32_t PingToken = 0x600DF00Du;
constexpr std::uint32_t UnknownCommand = 0xDEADBEEFu;
const sc_time PingTimeout(10, SC_MS);

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

const char* stream_error_name(std::uint32_t code) {
  return code_name(
      code,
      {{EMO_STREAM_ERR_CRC, "CRC-32 mismatch (corrupted transfer)"},
       {EMO_STREAM_ERR_SEQUENCE, "sequence mismatch"},
       {EMO_STREAM_ERR_FORMAT, "malformed stream"},
       {EMO_STREAM_ERR_REPLICAS, "stream packed for more slots than the processor has"},
       {EMO_STREAM_ERR_INDEX, "a compact slot names an entry beyond the loaded parameter table"}},
      "unknown error");
}

}  // namespace

HostCc::HostCc(sc_core::sc_module_name name, const PlatformConfig& config,
               const std::vector<AttentionCycle>& cycles, Link& link, HostMemory& memory,
               const IrqLine& response_irq, const StreamEngine& stream_view,
               const SysRegs& sys_view)
    : sc_module(name),
      link_port("link_port"),
      config_(config),
      cycles_(cycles),
      link_(link),
      memory_(memory),
      response_irq_(response_irq),
      stream_view_(stream_view),
      sys_view_(sys_view) {
  SC_HAS_PROCESS(HostCc);
  SC_THREAD(run);
}

void HostCc::write(std::uint64_t address, const std::uint8_t* data, std::size_t length) {
  tlm::tlm_generic_payload trans;
  trans.set_command(tlm::TLM_WRITE_COMMAND);
  trans.set_address(address);
  trans.set_data_ptr(const_cast<std::uint8_t*>(data));
  trans.set_data_length(static_cast<unsigned int>(length));
  trans.set_streaming_width(static_cast<unsigned int>(length));
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_time delay = sc_core::SC_ZERO_TIME;
  link_port->b_transport(trans, delay);
  sc_core::wait(delay);
  if (trans.get_response_status() != tlm::TLM_OK_RESPONSE) {
    throw std::runtime_error("link write to " + hex32(static_cast<std::uint32_t>(address)) +
                             " failed: " + trans.get_response_string());
  }
}

template <std::size_t N>
void HostCc::write_words(std::uint64_t address, const std::array<std::uint32_t, N>& words) {
  std::uint8_t bytes[4 * N];
  for (std::size_t w = 0; w < N; ++w) le::store_u32(bytes + 4 * w, words[w]);
  write(address, bytes, sizeof bytes);
}

void HostCc::write32(std::uint64_t address, std::uint32_t value) {
  std::uint8_t bytes[4];
  le::store_u32(bytes, value);
  write(address, bytes, 4);
}

std::uint32_t HostCc::read32(std::uint64_t address) {
  std::uint32_t value = 0;
  tlm::tlm_generic_payload trans;
  trans.set_command(tlm::TLM_READ_COMMAND);
  trans.set_address(address);
  trans.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
  trans.set_data_length(4);
  trans.set_streaming_width(4);
  sc_time delay = sc_core::SC_ZERO_TIME;
  link_port->b_transport(trans, delay);
  sc_core::wait(delay);
  if (trans.get_response_status() != tlm::TLM_OK_RESPONSE) {
    throw std::runtime_error("link read of " + hex32(static_cast<std::uint32_t>(address)) +
                             " failed");
  }
  return value;
}

void HostCc::post(std::uint32_t command, std::uint32_t pointer) {
  write32(EMO_MBOX_CMD_BASE + EMO_MBOX_POINTER, pointer);
  write32(EMO_MBOX_CMD_BASE + EMO_MBOX_COMMAND, command);
}

HostCc::Response HostCc::wait_response(const sc_time& timeout) {
  const sc_time deadline = sc_core::sc_time_stamp() + timeout;
  while (!response_irq_.level()) {
    const sc_time now = sc_core::sc_time_stamp();
    if (now >= deadline) return {};
    sc_core::wait(deadline - now, response_irq_.changed());
  }
  sc_core::wait(link_.latency());  // the interrupt crosses the link as an MSI
  Response r;
  r.arrived = true;
  r.detail = read32(EMO_MBOX_RESP_BASE + EMO_MBOX_POINTER);
  r.command = read32(EMO_MBOX_RESP_BASE + EMO_MBOX_COMMAND);
  return r;
}

HostCc::Response HostCc::command(std::uint32_t command, std::uint32_t pointer,
                                 const sc_time& timeout) {
  post(command, pointer);
  return wait_response(timeout);
}

std::string HostCc::firmware_situation() {
  return "firmware state " + std::string(firmware_state_name(sys_view_.firmware_state())) +
         ", stream engine " + std::to_string(stream_view_.beats_delivered()) +
         " beats delivered, " + std::to_string(stream_view_.bytes_received()) + " bytes received";
}

std::string HostCc::describe_response(const Response& r) const {
  switch (r.command) {
    case EMO_RESP_OK:
      return "OK";
    case EMO_RESP_ERR_TABLE:
      return std::string("parameter table load failed: ") +
             (r.detail == EMO_TABLE_FAULT_CRC ? "CRC-32 mismatch (corrupted transfer)"
              : r.detail == EMO_TABLE_FAULT_SHORT
                  ? "short load (the port holds fewer entries than sent)"
              : r.detail == EMO_TABLE_FAULT_REFUSED ? "the table port refused a word"
                                                    : "unknown fault " + hex32(r.detail));
    case EMO_RESP_ERR_UNKNOWN_CMD:
      return "firmware error: unknown command " + hex32(r.detail);
    case EMO_RESP_ERR_STREAM:
      return "stream engine error: " +
             std::string(stream_error_name(EMO_STATUS_ERROR_CODE(r.detail))) + " (status " +
             hex32(r.detail) + ")";
    case EMO_RESP_ERR_RESULT:
      return "result engine error (status " + hex32(r.detail) + ")";
    case EMO_RESP_ERR_TIMEOUT:
      return "timeout in stage " + std::string(firmware_state_name(r.detail)) +
             (r.detail == EMO_FW_STATE_WAIT_STREAM ? " (the stream engine never completed)"
                                                   : " (the result engine never completed)");
    case EMO_RESP_ERR_DESCRIPTOR:
      return "firmware refused the descriptor (word " + hex32(r.detail) + ")";
    default:
      return "unexpected response " + hex32(r.command);
  }
}

void HostCc::run() {
  try {
    write32(EMO_MBOX_RESP_BASE + EMO_MBOX_INTMASK, EMO_MBOX_INT_MESSAGE);
    const Response ping = command(EMO_CMD_PING, PingToken, PingTimeout);
    if (!ping.arrived || ping.command != EMO_RESP_OK || ping.detail != PingToken) {
      fatal_ = ping.arrived ? "firmware answered PING with " + describe_response(ping)
                            : "timeout: the Nios II firmware did not answer PING within 10 ms (" +
                                  firmware_situation() + ")";
    }
    if (fatal_.empty() && config_.faults.send_unknown_command) {
      const Response r = command(UnknownCommand, 0, PingTimeout);
      fatal_ = r.arrived ? describe_response(r)
                         : "timeout: no answer to command " + hex32(UnknownCommand);
    }
    bool last_ok = true;
    for (std::size_t i = 0;
         i < cycles_.size() && (fatal_.empty() || config_.faults.send_unknown_command); ++i) {
      CycleRecord record = run_cycle(i, cycles_[i]);
      last_ok = record.error.empty();
      if (done_) done_(cycles_[i], record);
      if (!last_ok) break;
    }
    if (last_ok) {
      const Response bye = command(EMO_CMD_SHUTDOWN, 0, PingTimeout);
      if (!bye.arrived && fatal_.empty()) fatal_ = "timeout: the firmware did not answer HALT";
    }
  } catch (const std::exception& e) {
    fatal_ = e.what();
  }
  finished_ = true;
  sc_core::sc_stop();
}

CycleRecord HostCc::run_cycle(std::size_t index, const AttentionCycle& cycle) {
  // The CC's work before the first byte: schedule, pack, checksum, descriptor. It takes no
  // simulated time unless the run counts a preparation time in (config_.host_prep_s); its wall
  // time on this machine is reported beside t_e either way.
  const sc_time available = sc_core::sc_time_stamp();
  const auto prep_started = std::chrono::steady_clock::now();
  host::CyclePlan plan =
      host::plan_cycle(cycle, config_.replicas, ++sequence_, {config_.stream, config_.table_depth},
                       loaded_table_ ? &*loaded_table_ : nullptr);
  const double prep_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - prep_started).count();
  if (config_.host_prep_s > 0) wait(sc_time(config_.host_prep_s, sc_core::SC_SEC));
  memory_.expect(cycle.emotion_count() * ResultRecordBytes);

  const LinkDirectionStats link_before = link_.downstream();
  const sc_time first_byte = sc_core::sc_time_stamp();
  current_cycle_ = static_cast<std::uint32_t>(index);
  cycle_active_ = true;
  // A changed parameter table goes first; the run only once it is loaded.
  std::uint64_t table_load_bytes = 0;
  std::string error;
  if (plan.load_table && config_.faults.skip_table_load) {
    loaded_table_ = plan.table;  // the CC's view of the table goes out of step with the processor's
  } else if (plan.load_table) {
    error = load_table(plan, index);
    table_load_bytes = plan.table.size() * ParameterEntryBytes + 4 * EMO_TDESC_WORDS;
  }
  const sc_time table_loaded = sc_core::sc_time_stamp();
  if (error.empty()) error = run_stream(plan, cycle.emotion_count(), index);
  cycle_active_ = false;
  const sc_time end =
      memory_.last_arrival() > first_byte ? memory_.last_arrival() : sc_core::sc_time_stamp();
  const sc_time busy = link_.downstream().busy - link_before.busy;
  return {index,
          std::move(plan),
          config_.host_prep_s > 0 ? available : first_byte,
          first_byte,
          end,
          prep_wall_s,
          busy,
          std::move(error),
          table_load_bytes,
          table_loaded - first_byte};
}

std::string HostCc::run_stream(const host::CyclePlan& plan, std::size_t emotions,
                               std::size_t index) {
  const std::vector<std::uint8_t>& stream = plan.stream;
  write_words(DescriptorAddress, plan.descriptor(emotions, HostResultBase));
  post(EMO_CMD_RUN_CYCLE, static_cast<std::uint32_t>(DescriptorAddress));
  for (std::size_t offset = 0; offset < stream.size(); offset += config_.host_chunk_bytes) {
    const std::size_t n = std::min(config_.host_chunk_bytes, stream.size() - offset);
    write(RxWindowBase + offset, stream.data() + offset, n);
  }
  // The firmware gives each of its two stages emo_fw_stage_timeout() Nios cycles; wait longer.
  const sc_time nios_period(1e6 / config_.nios_mhz, sc_core::SC_PS);
  const sc_time timeout =
      nios_period * (2.0 * emo_fw_stage_timeout(static_cast<std::uint32_t>(stream.size()))) +
      link_.serialization(stream.size()) * 2.0 + sc_time(1, SC_MS);
  const Response r = wait_response(timeout);
  if (!r.arrived) {
    fatal_ = "timeout: no answer from the Nios II firmware to RUN1 of cycle " +
             std::to_string(index) + " within " + timeout.to_string() + " (" +
             firmware_situation() + ")";
    return fatal_;
  }
  if (r.command != EMO_RESP_OK) {
    return describe_response(r) + " in cycle " + std::to_string(index) + " (" +
           firmware_situation() + ")";
  }
  return "";
}

std::string HostCc::load_table(const host::CyclePlan& plan, std::size_t index) {
  // Whatever happens next, the processor's table is no longer the one the CC last loaded.
  loaded_table_.reset();
  const std::vector<std::uint8_t> entries = plan.table.bytes();
  write(TableAddress, entries.data(), entries.size());
  write_words(TableDescriptorAddress,
              plan.table_descriptor(static_cast<std::uint32_t>(TableAddress)));
  // The firmware copies the table word by word over the Avalon bus: a few Nios II cycles a word.
  const sc_time timeout = PingTimeout;
  const Response r =
      command(EMO_CMD_LOAD_TABLE, static_cast<std::uint32_t>(TableDescriptorAddress), timeout);
  const std::string where = " loading the parameter table (" + std::to_string(plan.table.size()) +
                            " entries) of cycle " + std::to_string(index);
  if (!r.arrived) {
    fatal_ = "timeout: no answer from the Nios II firmware to TBL1" + where + " (" +
             firmware_situation() + ")";
    return fatal_;
  }
  if (r.command != EMO_RESP_OK) return describe_response(r) + where;
  loaded_table_ = plan.table;
  return "";
}

}  // namespace emo::cosim
