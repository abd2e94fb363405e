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
    store_register(offset, v, {{EMO_SYS_FW_STATE, &fw_state_}, {EMO_SYS_FW_COMMAND, &fw_command_}});
    changed_.notify(sc_core::SC_ZERO_TIME);
    return;
  }
  const std::uint32_t v = register_value(offset, {{EMO_SYS_FW_STATE, fw_state_},
                                                  {EMO_SYS_FW_COMMAND, fw_command_},
                                                  {EMO_SYS_REPLICAS, replicas_}});
  set_payload_word(trans, v);
}

const char* firmware_state_name(std::uint32_t state) {
  return code_name(state,
                   {{EMO_FW_STATE_BOOT, "BOOT"},
                    {EMO_FW_STATE_IDLE, "IDLE"},
                    {EMO_FW_STATE_DECODE, "DECODE"},
                    {EMO_FW_STATE_PROGRAM, "PROGRAM"},
                    {EMO_FW_STATE_WAIT_STREAM, "WAIT_STREAM"},
                    {EMO_FW_STATE_WAIT_RESULTS, "WAIT_RESULTS"},
                    {EMO_FW_STATE_REPORT, "REPORT"},
                    {EMO_FW_STATE_HALTED, "HALTED"},
                    {EMO_FW_STATE_LOAD_TABLE, "LOAD_TABLE"}},
                   "UNKNOWN");
}

}  // namespace emo::cosim
