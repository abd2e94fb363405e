// SPDX-License-Identifier: Apache-2.0
// binary32 bit patterns and the rounding step shared with the RTL (hdl/fp_round.sv).
#pragma once

#include <cstdint>
#include <cstring>

namespace emo::golden {

inline constexpr std::uint32_t CanonicalNan = 0x7FC00000u;
inline constexpr std::uint32_t PosInf = 0x7F800000u;
inline constexpr std::uint32_t PosOne = 0x3F800000u;
inline constexpr int Bias = 127;
inline constexpr int ManWidth = 23;

inline std::uint32_t bits_of(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

inline float float_of(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

inline bool is_nan_bits(std::uint32_t u) { return (u & 0x7FFFFFFFu) > PosInf; }

// Host results carry whatever NaN the FPU made (x86 makes 0xFFC00000); the units always give the
// canonical one.
inline std::uint32_t canonical(float f) {
  const std::uint32_t u = bits_of(f);
  return is_nan_bits(u) ? CanonicalNan : u;
}

// Round to nearest even and pack, exactly as hdl/fp_round.sv: the value is
// (-1)^sign * 2^(exp - Bias) * (sig / 2^24 + sticky epsilon), sig = {integer bit, 23 fraction
// bits, guard bit}.
inline std::uint32_t round_pack(bool sign, int exp, std::uint32_t sig, bool sticky) {
  constexpr int SigWidth = ManWidth + 2;
  if (exp < 1) {
    const int shift = (1 - exp > SigWidth) ? SigWidth : 1 - exp;
    const std::uint32_t lost = sig & ((1u << shift) - 1u);
    sticky = sticky || lost != 0;
    sig >>= shift;
    exp = 1;
  }
  const bool round_up = (sig & 1u) && (sticky || (sig & 2u));
  std::uint32_t rounded = (sig >> 1) + (round_up ? 1u : 0u);
  if (rounded >> (ManWidth + 1)) {
    rounded >>= 1;
    ++exp;
  }
  const std::uint32_t sign_bit = sign ? 0x80000000u : 0u;
  if (exp >= 255) return sign_bit | PosInf;
  const std::uint32_t exp_field = (rounded >> ManWidth) ? static_cast<std::uint32_t>(exp) : 0u;
  return sign_bit | exp_field << ManWidth | (rounded & ((1u << ManWidth) - 1u));
}

}  // namespace emo::golden
