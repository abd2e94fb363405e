// SPDX-License-Identifier: Apache-2.0
#include "core/result_record.hpp"

#include "core/byte_order.hpp"

namespace emo {

void pack_result(const ResultRecord& record, std::uint8_t* out) {
  le::store_u16(out, record.tag);
  out[2] = record.replica;
  out[3] = 0;
  le::store_u32(out + 4, record.es);
}

ResultRecord unpack_result(const std::uint8_t* in) {
  return {le::get_u16(in), in[2], le::get_u32(in + 4)};
}

}  // namespace emo
