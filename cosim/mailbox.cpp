// SPDX-License-Identifier: Apache-2.0
#include "cosim/mailbox.hpp"

#include "core/emo_regs.h"
#include "cosim/register_target.hpp"

namespace emo::cosim {

Mailbox::Mailbox(sc_core::sc_module_name name, IrqLine& irq)
    : sc_module(name), regs("regs"), irq_(irq) {
  regs.register_b_transport(this, &Mailbox::b_transport);
}

std::uint32_t Mailbox::status() const {
  return pending_ ? EMO_MBOX_STATUS_PENDING | EMO_MBOX_STATUS_FULL : 0u;
}

void Mailbox::update_irq() {
  const bool message = pending_ && (int_mask_ & EMO_MBOX_INT_MESSAGE);
  const bool space = !pending_ && (int_mask_ & EMO_MBOX_INT_SPACE);
  irq_.set(message || space);
}

void Mailbox::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
  serve_registers(
      trans, 0x1F,
      [this](std::uint32_t offset, std::uint32_t v) {
        if (offset == EMO_MBOX_POINTER) pointer_ = v;
        if (offset == EMO_MBOX_INTMASK) int_mask_ = v & (EMO_MBOX_INT_MESSAGE | EMO_MBOX_INT_SPACE);
        if (offset != EMO_MBOX_COMMAND) return;  // Status is read-only
        if (pending_) {
          ++refused_;  // the Altera core drops a message written while full
        } else {
          command_ = v;
          pending_ = true;
          ++posted_;
        }
      },
      [this](std::uint32_t offset) {
        const std::uint32_t v = register_value(offset, {{EMO_MBOX_POINTER, pointer_},
                                                        {EMO_MBOX_COMMAND, command_},
                                                        {EMO_MBOX_STATUS, status()},
                                                        {EMO_MBOX_INTMASK, int_mask_}});
        if (offset == EMO_MBOX_COMMAND) pending_ = false;  // reading the command frees the box
        return v;
      });
  update_irq();
}

}  // namespace emo::cosim
