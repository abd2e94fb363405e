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
  std::uint32_t offset;
  if (!register_access(trans, 0x1F, offset)) return;
  if (trans.is_write()) {
    const std::uint32_t v = payload_word(trans);
    switch (offset) {
      case EMO_MBOX_POINTER:
        pointer_ = v;
        break;
      case EMO_MBOX_COMMAND:
        if (pending_) {
          ++refused_;  // the Altera core drops a message written while full
        } else {
          command_ = v;
          pending_ = true;
          ++posted_;
        }
        break;
      case EMO_MBOX_INTMASK:
        int_mask_ = v & (EMO_MBOX_INT_MESSAGE | EMO_MBOX_INT_SPACE);
        break;
      default:
        break;  // Status is read-only
    }
  } else {
    std::uint32_t v = 0;
    switch (offset) {
      case EMO_MBOX_POINTER:
        v = pointer_;
        break;
      case EMO_MBOX_COMMAND:
        v = command_;
        pending_ = false;
        break;
      case EMO_MBOX_STATUS:
        v = status();
        break;
      case EMO_MBOX_INTMASK:
        v = int_mask_;
        break;
      default:
        break;
    }
    set_payload_word(trans, v);
  }
  update_irq();
}

}  // namespace emo::cosim
