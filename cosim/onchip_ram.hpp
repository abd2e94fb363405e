// SPDX-License-Identifier: Apache-2.0
// On-chip RAM on the Avalon interconnect: where the CC leaves command descriptors.
#pragma once

#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <systemc>
#include <tlm>
#include <vector>

namespace emo::cosim {

class OnchipRam : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<OnchipRam> port;

  OnchipRam(sc_core::sc_module_name name, std::uint64_t base, std::size_t size);

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& trans);

  std::uint64_t base_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace emo::cosim
