// SPDX-License-Identifier: Apache-2.0
// The Nios II running the firmware (firmware/emo_firmware.c) unchanged: the firmware's HAL
// (IORD/IOWR) becomes TLM transactions on the Avalon interconnect, each costing the bus's
// latency plus one Nios clock, and wait_irq blocks on the interrupt lines.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <array>
#include <cstdint>
#include <systemc>
#include <tlm>

#include "cosim/irq_line.hpp"
#include "firmware/emo_hal.h"

namespace emo::cosim {

inline constexpr int NiosIrqLines = 3;  // EMO_IRQ_MBOX_CMD, EMO_IRQ_STREAM, EMO_IRQ_RESULT

class NiosCpu : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<NiosCpu> data_master;

  NiosCpu(sc_core::sc_module_name name, sc_core::sc_time clock_period,
          std::array<const IrqLine*, NiosIrqLines> irq_lines);

  bool halted() const { return halted_; }
  int exit_code() const { return exit_code_; }
  std::uint64_t bus_accesses() const { return accesses_; }
  std::uint64_t bus_errors() const { return bus_errors_; }
  // Fault injection: the CPU stops (no more instructions) once it has read `n` commands.
  void inject_hang_after_commands(std::uint32_t n) { hang_after_commands_ = n; }

 private:
  void run();
  std::uint32_t read32(std::uint32_t address);
  void write32(std::uint32_t address, std::uint32_t value);
  std::uint32_t wait_irq(std::uint32_t line_mask, std::uint32_t timeout_cycles);
  void access(tlm::tlm_command command, std::uint32_t address, std::uint32_t& value);
  void hang_if_due();

  static std::uint32_t hal_read32(void* context, std::uint32_t address);
  static void hal_write32(void* context, std::uint32_t address, std::uint32_t value);
  static std::uint32_t hal_wait_irq(void* context, std::uint32_t line_mask,
                                    std::uint32_t timeout_cycles);

  sc_core::sc_time period_;
  std::array<const IrqLine*, NiosIrqLines> irq_;
  bool halted_ = false;
  int exit_code_ = 0;
  std::uint64_t accesses_ = 0, bus_errors_ = 0;
  std::uint32_t commands_read_ = 0, hang_after_commands_ = 0;
  sc_core::sc_event never_;
};

}  // namespace emo::cosim
