// SPDX-License-Identifier: Apache-2.0
// A level-sensitive interrupt line between a device model and the Nios II (or, through an MSI,
// the host). Devices set its level; waiters block on `changed`.
#pragma once

#include <systemc>

namespace emo::cosim {

class IrqLine {
 public:
  void set(bool level) {
    if (level == level_) return;
    level_ = level;
    changed_.notify(sc_core::SC_ZERO_TIME);
  }
  bool level() const { return level_; }
  const sc_core::sc_event& changed() const { return changed_; }

 private:
  bool level_ = false;
  sc_core::sc_event changed_;
};

}  // namespace emo::cosim
