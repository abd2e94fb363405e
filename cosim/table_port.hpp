// SPDX-License-Identifier: Apache-2.0
// The parameter table port at EMO_TABLE_BASE (core/emo_regs.h): the firmware writes the processor's
// parameter table through it word by word (docs/design.md §6, "The compact stream"). Each whole
// entry becomes one write of the RTL's table port, which the processor model applies at its next
// clock edge; the port counts the entries and keeps the CRC-32 of the words, which the firmware
// checks against the load's descriptor, and the stream engine refuses a compact slot whose index
// is not below the count.
#pragma once

#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <deque>
#include <systemc>
#include <tlm>

#include "core/emo_regs.h"
#include "core/parameter_table.hpp"

namespace emo::cosim {

struct TableWrite {
  std::uint16_t index = 0;
  ParameterTuple entry;
};

class TablePort : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<TablePort> regs;

  TablePort(sc_core::sc_module_name name, std::uint32_t depth);

  std::uint32_t entries() const { return entries_; }
  std::uint32_t depth() const { return depth_; }
  // The processor model's side: entries written and not yet clocked into the RTL.
  bool has_pending_writes() const { return !pending_.empty(); }
  TableWrite pop_write();
  const sc_core::sc_event& write_event() const { return write_event_; }

 private:
  void reg_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void clear();
  void take_word(std::uint32_t word);

  std::uint32_t depth_;
  std::uint32_t entries_ = 0, crc_ = 0;
  bool refused_ = false;
  std::uint32_t words_[EMO_TABLE_ENTRY_WORDS] = {};
  unsigned word_count_ = 0;  // words of the entry being written
  std::deque<TableWrite> pending_;
  sc_core::sc_event write_event_;
};

}  // namespace emo::cosim
