// SPDX-License-Identifier: Apache-2.0
#include "cosim/sys_regs.hpp"

#include "core/emo_regs.h"
#include "cosim/register_target.hpp"

namespace emo::cosim {

SysRegs::SysRegs(sc_core::sc_module_name name, int replicas)
    : sc_module(name), regs("regs"), replicas_(static_cast<std::uint32_t>(replicas)) {
  regs.register_b_transport(this, &SysRegs::b_transport);
}

void SysRegs::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
  std::uint32_t offset;
  if (!register_access(trans, 0xFF, offset)) return;
  if (trans.is_write()) {
    const std::uint32_t v = payload_word(trans);
    if (offset == EMO_SYS_FW_STATE) fw_state_ = v;
    if (offset == EMO_SYS_FW_COMMAND) fw_command_ = v;
    changed_.notify(sc_core::SC_ZERO_TIME);
    return;
  }
  std::uint32_t v = 0;
  if (offset == EMO_SYS_FW_STATE) v = fw_state_;
  if (offset == EMO_SYS_FW_COMMAND) v = fw_command_;
  if (offset == EMO_SYS_REPLICAS) v = replicas_;
  set_payload_word(trans, v);
}

const char* firmware_state_name(std::uint32_t state) {
  switch (state) {
    case EMO_FW_STATE_BOOT:
      return "BOOT";
    case EMO_FW_STATE_IDLE:
      return "IDLE";
    case EMO_FW_STATE_DECODE:
      return "DECODE";
    case EMO_FW_STATE_PROGRAM:
      return "PROGRAM";
    case EMO_FW_STATE_WAIT_STREAM:
      return "WAIT_STREAM";
    case EMO_FW_STATE_WAIT_RESULTS:
      return "WAIT_RESULTS";
    case EMO_FW_STATE_REPORT:
      return "REPORT";
    case EMO_FW_STATE_HALTED:
      return "HALTED";
    case EMO_FW_STATE_LOAD_TABLE:
      return "LOAD_TABLE";
    default:
      return "UNKNOWN";
  }
}

}  // namespace emo::cosim
