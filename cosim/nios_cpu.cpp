// SPDX-License-Identifier: Apache-2.0
#include "cosim/nios_cpu.hpp"

#include "core/emo_regs.h"
#include "firmware/emo_firmware.h"

namespace emo::cosim {

using sc_core::sc_time;

NiosCpu::NiosCpu(sc_core::sc_module_name name, sc_time clock_period,
                 std::array<const IrqLine*, NiosIrqLines> irq_lines)
    : sc_module(name), data_master("data_master"), period_(clock_period), irq_(irq_lines) {
  SC_HAS_PROCESS(NiosCpu);
  SC_THREAD(run);
}

void NiosCpu::run() {
  const emo_hal_t hal{this, &NiosCpu::hal_read32, &NiosCpu::hal_write32, &NiosCpu::hal_wait_irq};
  exit_code_ = emo_firmware_run(&hal);
  halted_ = true;
}

void NiosCpu::hang_if_due() {
  if (hang_after_commands_ != 0 && commands_read_ >= hang_after_commands_) {
    for (;;) sc_core::wait(never_);
  }
}

void NiosCpu::access(tlm::tlm_command command, std::uint32_t address, std::uint32_t& value) {
  hang_if_due();
  tlm::tlm_generic_payload trans;
  trans.set_command(command);
  trans.set_address(address);
  trans.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
  trans.set_data_length(4);
  trans.set_streaming_width(4);
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  sc_time delay = period_;  // the load/store instruction itself
  data_master->b_transport(trans, delay);
  ++accesses_;
  if (trans.get_response_status() != tlm::TLM_OK_RESPONSE) {
    ++bus_errors_;
    if (command == tlm::TLM_READ_COMMAND) value = 0xFFFFFFFFu;  // what an undecoded read returns
  }
  sc_core::wait(delay);
  if (command == tlm::TLM_READ_COMMAND && address == EMO_MBOX_CMD_BASE + EMO_MBOX_COMMAND)
    ++commands_read_;
}

std::uint32_t NiosCpu::read32(std::uint32_t address) {
  std::uint32_t value = 0;
  access(tlm::TLM_READ_COMMAND, address, value);
  return value;
}

void NiosCpu::write32(std::uint32_t address, std::uint32_t value) {
  access(tlm::TLM_WRITE_COMMAND, address, value);
}

std::uint32_t NiosCpu::wait_irq(std::uint32_t line_mask, std::uint32_t timeout_cycles) {
  hang_if_due();
  const sc_time deadline = sc_core::sc_time_stamp() + period_ * static_cast<double>(timeout_cycles);
  for (;;) {
    std::uint32_t asserted = 0;
    sc_core::sc_event_or_list any;
    for (int line = 0; line < NiosIrqLines; ++line) {
      if (!(line_mask >> line & 1u)) continue;
      if (irq_[line]->level()) asserted |= 1u << line;
      any |= irq_[line]->changed();
    }
    if (asserted != 0) return asserted;
    const sc_time now = sc_core::sc_time_stamp();
    if (timeout_cycles != 0 && now >= deadline) return 0;
    if (line_mask == 0) {
      sc_core::wait(deadline - now);
      return 0;
    }
    if (timeout_cycles != 0) {
      sc_core::wait(deadline - now, any);
    } else {
      sc_core::wait(any);
    }
  }
}

std::uint32_t NiosCpu::hal_read32(void* context, std::uint32_t address) {
  return static_cast<NiosCpu*>(context)->read32(address);
}
void NiosCpu::hal_write32(void* context, std::uint32_t address, std::uint32_t value) {
  static_cast<NiosCpu*>(context)->write32(address, value);
}
std::uint32_t NiosCpu::hal_wait_irq(void* context, std::uint32_t line_mask,
                                    std::uint32_t timeout_cycles) {
  return static_cast<NiosCpu*>(context)->wait_irq(line_mask, timeout_cycles);
}

}  // namespace emo::cosim
