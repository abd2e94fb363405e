// SPDX-License-Identifier: Apache-2.0
// Reading and writing one field of a Verilated port, whatever C++ type Verilator chose for it
// (CData/SData/IData/QData up to 64 bits, VlWide beyond). Fields never straddle a 32-bit word:
// the processor's per-replica fields are 1, 16 or 32 bits wide at multiples of their width.
#pragma once

#include <verilated.h>

#include <cassert>
#include <cstdint>
#include <type_traits>

namespace emo::verilated {

template <class Port>
void set_field(Port& port, unsigned lsb, unsigned width, std::uint32_t value) {
  const std::uint64_t mask = (width >= 32) ? 0xFFFFFFFFull : ((1ull << width) - 1u);
  if constexpr (std::is_integral_v<Port>) {
    const std::uint64_t cleared = static_cast<std::uint64_t>(port) & ~(mask << lsb);
    port = static_cast<Port>(cleared | ((value & mask) << lsb));
  } else {
    assert(lsb / 32 == (lsb + width - 1) / 32);
    auto& word = port[lsb / 32];
    const unsigned shift = lsb % 32;
    word = static_cast<std::uint32_t>((word & ~(mask << shift)) | ((value & mask) << shift));
  }
}

template <class Port>
std::uint32_t get_field(const Port& port, unsigned lsb, unsigned width) {
  const std::uint64_t mask = (width >= 32) ? 0xFFFFFFFFull : ((1ull << width) - 1u);
  if constexpr (std::is_integral_v<Port>) {
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(port) >> lsb) & mask);
  } else {
    assert(lsb / 32 == (lsb + width - 1) / 32);
    return static_cast<std::uint32_t>((port[lsb / 32] >> (lsb % 32)) & mask);
  }
}

}  // namespace emo::verilated
