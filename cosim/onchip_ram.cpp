// SPDX-License-Identifier: Apache-2.0
#include "cosim/onchip_ram.hpp"

#include <cstring>

namespace emo::cosim {

OnchipRam::OnchipRam(sc_core::sc_module_name name, std::uint64_t base, std::size_t size)
    : sc_module(name), port("port"), base_(base), bytes_(size, 0) {
  port.register_b_transport(this, &OnchipRam::b_transport);
  port.register_transport_dbg(this, &OnchipRam::transport_dbg);
}

unsigned int OnchipRam::transport_dbg(tlm::tlm_generic_payload& trans) {
  const std::uint64_t offset = trans.get_address() - base_;
  const std::size_t length = trans.get_data_length();
  if (offset + length > bytes_.size() || trans.get_byte_enable_ptr() != nullptr) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  if (trans.is_write()) {
    std::memcpy(bytes_.data() + offset, trans.get_data_ptr(), length);
  } else {
    std::memcpy(trans.get_data_ptr(), bytes_.data() + offset, length);
  }
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  return static_cast<unsigned int>(length);
}

void OnchipRam::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
  transport_dbg(trans);
}

}  // namespace emo::cosim
