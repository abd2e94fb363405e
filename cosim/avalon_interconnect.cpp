// SPDX-License-Identifier: Apache-2.0
#include "cosim/avalon_interconnect.hpp"

namespace emo::cosim {

AvalonInterconnect::AvalonInterconnect(sc_core::sc_module_name name,
                                       sc_core::sc_time access_latency)
    : sc_module(name), masters("masters"), slaves("slaves"), access_latency_(access_latency) {
  masters.register_b_transport(this, &AvalonInterconnect::b_transport);
  masters.register_transport_dbg(this, &AvalonInterconnect::transport_dbg);
}

void AvalonInterconnect::map(const std::string& slave, std::uint64_t base, std::uint64_t size,
                             tlm::tlm_target_socket<>& target) {
  // The n-th window is slave port n: the order of windows_ is the order of binding.
  windows_.push_back({slave, base, size});
  slaves.bind(target);
}

int AvalonInterconnect::decode(std::uint64_t address) const {
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    if (address >= windows_[i].base && address - windows_[i].base < windows_[i].size) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void AvalonInterconnect::b_transport(int, tlm::tlm_generic_payload& trans,
                                     sc_core::sc_time& delay) {
  const int port = decode(trans.get_address());
  if (port < 0) {
    ++decode_errors_;
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  delay += access_latency_;
  slaves[port]->b_transport(trans, delay);
}

unsigned int AvalonInterconnect::transport_dbg(int, tlm::tlm_generic_payload& trans) {
  const int port = decode(trans.get_address());
  return port < 0 ? 0 : slaves[port]->transport_dbg(trans);
}

}  // namespace emo::cosim
