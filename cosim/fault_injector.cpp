// SPDX-License-Identifier: Apache-2.0
#include "cosim/fault_injector.hpp"

#include <algorithm>

#include "cosim/nios_cpu.hpp"
#include "cosim/processor_model.hpp"
#include "cosim/result_engine.hpp"

namespace emo::cosim {

FaultInjector::FaultInjector(sc_core::sc_module_name name, const FaultInjection& faults,
                             std::uint64_t stream_base, std::uint64_t stream_size,
                             std::uint64_t table_base, std::uint64_t table_size)
    : sc_module(name), from_link("from_link"), to_fpga("to_fpga"), faults_(faults) {
  from_link.register_b_transport(this, &FaultInjector::b_transport);
  from_link.register_transport_dbg(this, &FaultInjector::transport_dbg);
  if (faults.keep_stream_bytes || faults.flip_stream_byte) {
    write_faults_.push_back(
        {stream_base, stream_size, faults.keep_stream_bytes, faults.flip_stream_byte});
  }
  if (faults.keep_table_bytes || faults.flip_table_byte) {
    write_faults_.push_back(
        {table_base, table_size, faults.keep_table_bytes, faults.flip_table_byte});
  }
  if (faults.systemc_report != FaultInjection::SystemcReport::None)
    SC_THREAD(issue_injected_report);
}

void FaultInjector::arm(NiosCpu& nios, ProcessorModel& processor, ResultEngine& results) const {
  if (faults_.flip_result_record) results.inject_es_flip(*faults_.flip_result_record);
  if (faults_.nios_hang_after_commands != 0)
    nios.inject_hang_after_commands(faults_.nios_hang_after_commands);
  if (faults_.processor_hang_after_cycles != 0)
    processor.inject_hang_after(faults_.processor_hang_after_cycles);
}

void FaultInjector::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const std::uint64_t address = trans.get_address();
  const auto hit = std::find_if(write_faults_.begin(), write_faults_.end(), [&](const auto& f) {
    return address >= f.base && address < f.base + f.size;
  });
  if (!trans.is_write() || hit == write_faults_.end()) {
    to_fpga->b_transport(trans, delay);
    return;
  }
  // The host's bytes stay as they are; the FPGA gets a corrupted copy of them.
  WriteFault& fault = *hit;
  const std::uint64_t length = trans.get_data_length();
  copy_.assign(trans.get_data_ptr(), trans.get_data_ptr() + length);
  if (fault.flip_offset && *fault.flip_offset >= fault.written &&
      *fault.flip_offset < fault.written + length) {
    copy_[*fault.flip_offset - fault.written] ^= 1u;
  }
  std::uint64_t deliver = length;
  if (fault.keep_bytes) {
    deliver =
        *fault.keep_bytes > fault.written ? std::min(length, *fault.keep_bytes - fault.written) : 0;
  }
  fault.written += length;
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  if (deliver == 0) return;  // lost on the wire

  tlm::tlm_generic_payload packet;
  packet.set_command(tlm::TLM_WRITE_COMMAND);
  packet.set_address(address);
  packet.set_data_ptr(copy_.data());
  packet.set_data_length(static_cast<unsigned int>(deliver));
  packet.set_streaming_width(static_cast<unsigned int>(deliver));
  packet.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  to_fpga->b_transport(packet, delay);
  trans.set_response_status(packet.get_response_status());
}

unsigned int FaultInjector::transport_dbg(tlm::tlm_generic_payload& trans) {
  return to_fpga->transport_dbg(trans);
}

// Mid-run, from inside a process: where a report of SystemC's own would come from.
void FaultInjector::issue_injected_report() {
  wait(sc_core::sc_time(1, sc_core::SC_NS));
  constexpr const char* Type = "/emocosim/inject-fault";
  using Kind = FaultInjection::SystemcReport;
  const Kind kind = faults_.systemc_report;
  if (kind == Kind::Info) SC_REPORT_INFO(Type, "an injected info report");
  if (kind == Kind::Warning) SC_REPORT_WARNING(Type, "an injected warning");
  if (kind == Kind::Error) SC_REPORT_ERROR(Type, "an injected error");
  if (kind == Kind::Fatal) SC_REPORT_FATAL(Type, "an injected fatal error");
}

}  // namespace emo::cosim
