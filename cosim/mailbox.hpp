// SPDX-License-Identifier: Apache-2.0
// A register-level model of Altera's Avalon Mailbox (simple): Command, Pointer, Status,
// Interrupt mask at byte offsets 0x0, 0x4, 0x8, 0xC (core/emo_regs.h). The sender writes
// Pointer then Command (the Command write posts the message); the receiver reads Pointer then
// Command (the Command read frees the mailbox). One message deep, as the Altera core.
#pragma once

#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <functional>
#include <string>
#include <systemc>
#include <tlm>

#include "cosim/irq_line.hpp"

namespace emo::cosim {

class Mailbox : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<Mailbox> regs;

  Mailbox(sc_core::sc_module_name name, IrqLine& irq);

  bool pending() const { return pending_; }
  std::uint32_t status() const;  // the Status register's value
  std::uint32_t command() const { return command_; }
  std::uint64_t messages_posted() const { return posted_; }
  std::uint64_t messages_refused() const { return refused_; }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void update_irq();

  IrqLine& irq_;
  std::uint32_t command_ = 0, pointer_ = 0, int_mask_ = 0;
  bool pending_ = false;
  std::uint64_t posted_ = 0, refused_ = 0;
};

}  // namespace emo::cosim
