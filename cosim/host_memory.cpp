// SPDX-License-Identifier: Apache-2.0
#include "cosim/host_memory.hpp"

#include <algorithm>
#include <cstring>

namespace emo::cosim {

HostMemory::HostMemory(sc_core::sc_module_name name, std::uint64_t base)
    : sc_module(name), port("port"), base_(base) {
  port.register_b_transport(this, &HostMemory::b_transport);
}

void HostMemory::expect(std::size_t bytes) {
  bytes_.assign(bytes, 0);
  written_ = 0;
  last_arrival_ = sc_core::SC_ZERO_TIME;
}

void HostMemory::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const std::uint64_t offset = trans.get_address() - base_;
  const std::size_t length = trans.get_data_length();
  if (!trans.is_write() || trans.get_address() < base_ || offset + length > bytes_.size()) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  std::memcpy(bytes_.data() + offset, trans.get_data_ptr(), length);
  written_ += length;
  last_arrival_ = std::max(last_arrival_, sc_core::sc_time_stamp() + delay);
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace emo::cosim
