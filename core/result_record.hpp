// SPDX-License-Identifier: Apache-2.0
// The result record the FPGA's result engine writes into host memory, one per emotion, in FIFO-out
// order: 8 bytes, little-endian {tag u16, replica u8, reserved u8, es u32} (docs/design.md §6).
#pragma once

#include <cstddef>
#include <cstdint>

namespace emo {

inline constexpr std::size_t ResultRecordBytes = 8;

struct ResultRecord {
  std::uint16_t tag = 0;
  std::uint8_t replica = 0;
  std::uint32_t es = 0;
};

void pack_result(const ResultRecord& record, std::uint8_t* out);
ResultRecord unpack_result(const std::uint8_t* in);

}  // namespace emo
