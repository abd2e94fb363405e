// SPDX-License-Identifier: Apache-2.0
#include "cosim/table_port.hpp"

#include "core/byte_order.hpp"
#include "core/crc32.hpp"
#include "cosim/register_target.hpp"

namespace emo::cosim {

TablePort::TablePort(sc_core::sc_module_name name, std::uint32_t depth)
    : sc_module(name), regs("regs"), depth_(depth) {
  regs.register_b_transport(this, &TablePort::reg_transport);
}

TableWrite TablePort::pop_write() {
  const TableWrite w = pending_.front();
  pending_.pop_front();
  return w;
}

void TablePort::clear() {
  entries_ = 0;
  crc_ = 0;
  refused_ = false;
  word_count_ = 0;
}

void TablePort::take_word(std::uint32_t word) {
  if (entries_ == depth_) {
    refused_ = true;
    return;
  }
  std::uint8_t bytes[4];
  le::store_u32(bytes, word);
  crc_ = crc32(bytes, sizeof bytes, crc_);
  words_[word_count_++] = word;
  if (word_count_ < EMO_TABLE_ENTRY_WORDS) return;
  word_count_ = 0;
  pending_.push_back({static_cast<std::uint16_t>(entries_),
                      {words_[0], words_[1], words_[2], words_[3], words_[4]}});
  ++entries_;
  write_event_.notify(sc_core::SC_ZERO_TIME);
}

void TablePort::reg_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) {
  serve_registers(
      trans, 0xFF,
      [this](std::uint32_t offset, std::uint32_t v) {
        if (offset == EMO_TABLE_CONTROL && (v & EMO_TABLE_CONTROL_CLEAR)) clear();
        if (offset == EMO_TABLE_DATA) take_word(v);
      },
      [this](std::uint32_t offset) {
        return register_value(offset, {{EMO_TABLE_ENTRIES, entries_},
                                       {EMO_TABLE_CRC, crc_},
                                       {EMO_TABLE_DEPTH, depth_},
                                       {EMO_TABLE_STATUS, refused_ ? EMO_STATUS_ERROR : 0u}});
      });
}

}  // namespace emo::cosim
