// SPDX-License-Identifier: Apache-2.0
// An Avalon-MM-like interconnect: any number of masters (the Nios II data master, the link's
// host window) reach the slaves through one address map. Each access costs a fixed latency; an
// address no slave decodes gets TLM_ADDRESS_ERROR_RESPONSE.
#pragma once

#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <cstdint>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

namespace emo::cosim {

class AvalonInterconnect : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<AvalonInterconnect> masters;
  tlm_utils::multi_passthrough_initiator_socket<AvalonInterconnect> slaves;

  AvalonInterconnect(sc_core::sc_module_name name, sc_core::sc_time access_latency);

  // Maps [base, base + size) to `target` and binds it. Addresses reach the slave unchanged (each
  // slave masks what it decodes).
  void map(const std::string& slave, std::uint64_t base, std::uint64_t size,
           tlm::tlm_target_socket<>& target);

  std::uint64_t decode_errors() const { return decode_errors_; }

 private:
  struct Window {
    std::string slave;
    std::uint64_t base, size;
  };
  void b_transport(int master, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned int transport_dbg(int master, tlm::tlm_generic_payload& trans);
  int decode(std::uint64_t address) const;

  sc_core::sc_time access_latency_;
  std::vector<Window> windows_;
  std::uint64_t decode_errors_ = 0;
};

}  // namespace emo::cosim
