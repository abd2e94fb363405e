// SPDX-License-Identifier: Apache-2.0
// Bit-exact model of hdl/fp_exp.sv. Each step names the RTL stage that performs it.
//
// Algorithm (range reduction, two tables, a short polynomial), all in fixed point:
//   x = k ln2 + r,  |r| <= ln2/2 + 2^-9,        k = round(x log2e) from a 14-bit view of x
//   r = r1 + r2 + r3,  r1 = i/128, r2 = j/2^14, 0 <= r3 < 2^-14
//   e^x = 2^k * T1[i] * T2[j] * (1 + r3 + r3^2/2 + r3^3/6 + r3^4/24)
// Tables are Q63 (error 2^-64), r is Q64 with ln2 carried to 80 bits, and every product keeps
// 64 fraction bits, so e^r is known to about 2^-61 relative before the final rounding: enough
// for correct rounding of every binary32 input (binary32 exp needs about 2^-53).
#include <cstdint>

#include "golden/fp_bits.hpp"
#include "golden/fp_exp_tables.hpp"
#include "golden/fp_ops.hpp"

namespace emo::golden {

namespace {

using i128 = __int128;
using u128 = unsigned __int128;

// Inputs with |x| < 2^-26 round to exactly 1; with |x| >= 2^7 they overflow or underflow.
constexpr int MinExpField = Bias - 26;
constexpr int MaxExpField = Bias + 7;
constexpr int FixedFracBits = 64;  // X and r are Q64
constexpr int KViewShift = 50;     // X >> 50 is the Q14 view used to pick k
constexpr int R3Bits = 64 - exp_tables::T2StepLog2;
constexpr int StickyBits = 63 - 24;  // below the guard bit of a Q63 value in [1, 2)

std::uint64_t mul_hi64(std::uint64_t a, std::uint64_t b) {
  return static_cast<std::uint64_t>((static_cast<u128>(a) * b) >> 64);
}

}  // namespace

std::uint32_t fp_exp(std::uint32_t a) {
  // Stage 1: unpack, special classes, x in fixed point, k.
  const bool sign = a >> 31;
  const int exp_field = static_cast<int>((a >> 23) & 0xFFu);
  const std::uint32_t frac = a & 0x7FFFFFu;
  if (exp_field == 255) return frac != 0 ? CanonicalNan : (sign ? 0u : PosInf);
  if (exp_field >= MaxExpField) return sign ? 0u : PosInf;
  if (exp_field < MinExpField) return PosOne;

  const int shift = exp_field - Bias - ManWidth + FixedFracBits;  // 15 .. 47
  i128 x = static_cast<i128>((1u << ManWidth) | frac) << shift;
  if (sign) x = -x;
  const std::int64_t x_view = static_cast<std::int64_t>(x >> KViewShift);
  const std::int64_t k_scaled = x_view * exp_tables::Log2eQ16;  // Q30
  const int k = static_cast<int>((k_scaled + (std::int64_t{1} << 29)) >> 30);

  // Stage 2: r = x - k ln2.
  const i128 k_ln2 = static_cast<i128>(k) * static_cast<i128>(exp_tables::Ln2Q80);  // Q80
  const std::int64_t r = static_cast<std::int64_t>(x - ((k_ln2 + (i128{1} << 15)) >> 16));

  // Stage 3: split r, look up the tables, square r3, multiply the table values.
  const int i = static_cast<int>(r >> (FixedFracBits - exp_tables::T1StepLog2));
  const std::uint64_t r_low =
      // i may be negative: a multiplication, not a left shift (undefined on a negative before
      // C++20).
      static_cast<std::uint64_t>(r -
                                 static_cast<std::int64_t>(i) *
                                     (std::int64_t{1} << (FixedFracBits - exp_tables::T1StepLog2)));
  const unsigned j = static_cast<unsigned>(r_low >> R3Bits);
  const std::uint64_t r3 = r_low & ((std::uint64_t{1} << R3Bits) - 1u);
  const std::uint64_t r3_sq = mul_hi64(r3, r3);
  const std::uint64_t t12 = static_cast<std::uint64_t>(
      (static_cast<u128>(exp_tables::T1[i + exp_tables::T1Offset]) * exp_tables::T2[j]) >> 63);

  // Stage 4: the polynomial e^r3 - 1.
  const std::uint64_t r3_cu = mul_hi64(r3_sq, r3);
  const std::uint64_t r3_qu = mul_hi64(r3_sq, r3_sq);
  const std::uint64_t poly = r3 + (r3_sq >> 1) + mul_hi64(r3_cu, exp_tables::Inv6Q64) +
                             mul_hi64(r3_qu, exp_tables::Inv24Q64);

  // Stage 5: e^r in Q63.
  std::uint64_t e_r = t12 + mul_hi64(t12, poly);

  // Stage 6: normalize into [1, 2) and round.
  int exp_biased = k + Bias;
  if ((e_r >> 63) == 0) {
    e_r <<= 1;
    --exp_biased;
  }
  const auto sig = static_cast<std::uint32_t>(e_r >> StickyBits);
  const bool sticky = (e_r & ((std::uint64_t{1} << StickyBits) - 1u)) != 0;
  return round_pack(false, exp_biased, sig, sticky);
}

}  // namespace emo::golden
