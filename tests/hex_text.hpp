// SPDX-License-Identifier: Apache-2.0
// A 32-bit pattern as the tests print it (0x3F800000), so that a bit-exact comparison that fails
// shows the bits, not a rounded decimal.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace emo::test {

inline std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

}  // namespace emo::test
