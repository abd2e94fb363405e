// SPDX-License-Identifier: Apache-2.0
// Helpers for memory-mapped register targets: 32-bit aligned single-word accesses only.
#pragma once

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <tlm>
#include <utility>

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

// Serves one access to a register block at `trans`'s address within `base_mask`: a write calls
// `write(offset, value)`, a read answers `read(offset)`; an access that is not one aligned word
// gets an address error and reaches neither.
template <class Write, class Read>
void serve_registers(tlm::tlm_generic_payload& trans, std::uint64_t base_mask, Write write,
                     Read read) {
  std::uint32_t offset;
  if (!register_access(trans, base_mask, offset)) return;
  if (trans.is_write()) {
    write(offset, payload_word(trans));
  } else {
    set_payload_word(trans, read(offset));
  }
}

// A register block's readable words, as (offset, value) pairs: the value of the one at `offset`,
// 0 where the block has none (reads of an unmapped word return 0, as on Avalon's simple slaves).
inline std::uint32_t register_value(
    std::uint32_t offset, std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> words) {
  for (const auto& [at, value] : words) {
    if (at == offset) return value;
  }
  return 0;
}

// A register block's plain writable words, as (offset, storage) pairs: stores `v` into the one at
// `offset`, if there is one. A write to any other word changes nothing here.
inline void store_register(std::uint32_t offset, std::uint32_t v,
                           std::initializer_list<std::pair<std::uint32_t, std::uint32_t*>> words) {
  for (const auto& [at, storage] : words) {
    if (at == offset) *storage = v;
  }
}

// The name of a register's code among (code, name) pairs; `unknown` where none is.
inline const char* code_name(std::uint32_t code,
                             std::initializer_list<std::pair<std::uint32_t, const char*>> names,
                             const char* unknown) {
  for (const auto& [at, name] : names) {
    if (at == code) return name;
  }
  return unknown;
}

}  // namespace emo::cosim
