// SPDX-License-Identifier: Apache-2.0
// System registers at EMO_SYS_BASE: the firmware's state and current command (so waveforms and
// fault reports can name the stage), and the processor's replica count.
#pragma once

#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <systemc>
#include <tlm>

namespace emo::cosim {

class SysRegs : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<SysRegs> regs;

  SysRegs(sc_core::sc_module_name name, int replicas);

  std::uint32_t firmware_state() const { return fw_state_; }
  std::uint32_t firmware_command() const { return fw_command_; }
  const sc_core::sc_event& changed() const { return changed_; }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);

  std::uint32_t replicas_;
  std::uint32_t fw_state_ = 0, fw_command_ = 0;
  sc_core::sc_event changed_;
};

const char* firmware_state_name(std::uint32_t state);

}  // namespace emo::cosim
