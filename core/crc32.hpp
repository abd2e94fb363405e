// SPDX-License-Identifier: Apache-2.0
// CRC-32 (ISO-HDLC, the polynomial of zlib's crc32), as the trace format and the link stream use
// it (docs/design.md §6, §7).
#pragma once

#include <cstddef>
#include <cstdint>

namespace emo {

// `crc` continues an earlier call's result, so a stream arriving in packets can be checked as it
// comes.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace emo
