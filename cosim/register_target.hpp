// SPDX-License-Identifier: Apache-2.0
// Helpers for memory-mapped register targets: 32-bit aligned single-word accesses only.
#pragma once

#include <cstdint>
#include <cstring>
#include <tlm>

namespace emo::cosim {

// Checks a register access and returns its offset within the block; sets the response status
// (address error for unaligned or wide accesses) and returns false when it is not one.
inline bool register_access(tlm::tlm_generic_payload& trans, std::uint64_t base_mask,
                            std::uint32_t& offset) {
  offset = static_cast<std::uint32_t>(trans.get_address() & base_mask);
  if (trans.get_data_length() != 4 || (offset & 3u) != 0 ||
      trans.get_byte_enable_ptr() != nullptr) {
    trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return false;
  }
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  return true;
}

inline std::uint32_t payload_word(const tlm::tlm_generic_payload& trans) {
  std::uint32_t v;
  std::memcpy(&v, trans.get_data_ptr(), 4);
  return v;
}

inline void set_payload_word(tlm::tlm_generic_payload& trans, std::uint32_t v) {
  std::memcpy(trans.get_data_ptr(), &v, 4);
}

}  // namespace emo::cosim
