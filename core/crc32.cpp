// SPDX-License-Identifier: Apache-2.0
#include "core/crc32.hpp"

#include <zlib.h>
#include <algorithm>

namespace emo {

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  const auto* p = static_cast<const Bytef*>(data);
  // zlib takes uInt lengths; feed large buffers in pieces.
  while (size > 0) {
    const uInt piece = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, p, piece));
    p += piece;
    size -= piece;
  }
  return crc;
}

}  // namespace emo
