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
  serve_registers(
      trans, 0xFF,
      [this](std::uint32_t offset, std::uint32_t v) {
        store_register(offset, v,
                       {{EMO_SYS_FW_STATE, &fw_state_}, {EMO_SYS_FW_COMMAND, &fw_command_}});
        changed_.notify(sc_core::SC_ZERO_TIME);
      },
      [this](std::uint32_t offset) {
        return register_value(offset, {{EMO_SYS_FW_STATE, fw_state_},
                                       {EMO_SYS_FW_COMMAND, fw_command_},
                                       {EMO_SYS_REPLICAS, replicas_}});
      });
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
