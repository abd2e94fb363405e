// SPDX-License-Identifier: Apache-2.0
// The vectorised emotion kernel and its exp, compiled once per Highway target (foreach_target.h
// re-includes this file for each), dispatched at run time. The numerics (docs/design.md §2, "The
// vectorised kernel"):
//
// - The binary32 steps of th*(a) and c = w th*(a) are Highway's lane-wise IEEE operations (Sub,
//   Mul, Div: one rounding each, subnormals kept; the project builds with -ffp-contract=off and
//   nothing here calls MulAdd, so no step is fused), the tanh clamp is two ordered comparisons
//   (false for NaN, so NaN passes as in the RTL), and NaNs are made canonical once at the end.
// - exp is evaluated in double precision (a 64-entry table and a degree-4 polynomial) with a
//   relative error under 2^-44.3 and rounded to binary32 twice, from just below and just above:
//   when both give the same binary32, that is the correctly rounded e^x, i.e. fp_exp's result;
//   the rare lanes where they differ (at most one in 250 000) are recomputed by the scalar fp_exp.
// - An emotion's sum is the host's binary32 additions in contribution order from -0, the missing
//   terms of a short emotion -0 (which adds exactly nothing), made canonical once at the end.
// - A compact region's parameters are gathered from its table by each lane's index: bit copies,
//   so the values are those of the same contributions stored whole.
//
// On x86 the targets are AVX3 (AVX-512), AVX2, SSE4 (which the paper's i7-980X has) and the
// one-lane SCALAR fallback; SSSE3, which only Core 2 and the first Atoms would pick, is left out:
// it would add a fifth to the exhaustive exp test's time for machines nobody measures on.
#ifndef HWY_DISABLED_TARGETS
#define HWY_DISABLED_TARGETS HWY_SSSE3
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "golden/vector_kernel.cpp"
#include <hwy/cache_control.h>
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"
#include "golden/fp_ops.hpp"
#include "golden/vector_kernel.hpp"

HWY_BEFORE_NAMESPACE();
namespace emo::golden {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// e^x = 2^(k/64) e^r, k = round(64 x / ln2), r = x - k ln2/64 in two parts (Cody and Waite):
// Ln2By64High has 39 significant bits, so k Ln2By64High (|k| <= 9603, 14 bits) and
// x - k Ln2By64High are exact in double; 2^(k/64) = 2^floor(k/64) 2^(j/64), j = k mod 64, the last
// from a table of 64 doubles.
constexpr double SixtyFourByLn2 = 0x1.71547652b82fep+6;
constexpr double Ln2By64High = 0x1.62e42fefa0000p-7;
constexpr double Ln2By64Low = 0x1.cf79abc9e3b3ap-46;
constexpr int TableBits = 6;
// Adding 1.5 x 2^52 rounds a double of magnitude below 2^51 to an integer, which then sits in
// the low bits of the sum's pattern.
constexpr double RoundingShifter = 0x1.8p52;
// e^r on |r| <= ln2/128 = 0.00542 by its Taylor polynomial of degree 4: truncation under 4e-14
// relative (2^-44.5).
// The double result's relative error is under 2^-44.3 (docs/design.md §2, "The vectorised
// kernel"); rounding from y (1 -+ 2^-43) covers it with the products' own rounding to spare.
constexpr double BelowFactor = 1.0 - 0x1p-43;
constexpr double AboveFactor = 1.0 + 0x1p-43;

// 2^(j/64), j = 0..63, each within an ulp of double (exp2l's 64-bit result rounded once).
HWY_INLINE const double* ExpTable() {
  static const auto table = [] {
    std::array<double, std::size_t{1} << TableBits> t{};
    for (std::size_t j = 0; j < t.size(); ++j) {
      t[j] = static_cast<double>(std::exp2l(static_cast<long double>(j) / t.size()));
    }
    return t;
  }();
  return table.data();
}
// Arguments outside [-104, 0x42B17217] are replaced by 0 before the evaluation, and their results
// set after it: below -104, +0 (e^-104 < 2^-150); above 0x42B17217 = 88.7228317..., the largest
// binary32 whose e^x is finite, +inf (set explicitly because Highway's portable DemoteTo
// saturates at FLT_MAX). This keeps k small and subnormal doubles, which x86 handles in microcode
// at a hundred times the cost, out of the arithmetic. NaN goes through the evaluation as NaN.
constexpr float UnderflowBelow = -104.0f;
constexpr std::uint32_t LargestFiniteArgument = 0x42B17217u;

// e^x in double for x in [-104, 88.8], relative error under 2^-44.3; NaN gives NaN.
template <class DD>
HWY_INLINE hn::Vec<DD> ExpInDouble(DD dd, hn::Vec<DD> x) {
  const hn::RebindToUnsigned<DD> du;
  const hn::RebindToSigned<DD> di;
  const auto shifter = hn::Set(dd, RoundingShifter);
  const auto k_shifted = hn::Add(hn::Mul(x, hn::Set(dd, SixtyFourByLn2)), shifter);
  const auto k = hn::Sub(k_shifted, shifter);
  const auto r = hn::Sub(hn::Sub(x, hn::Mul(k, hn::Set(dd, Ln2By64High))),
                         hn::Mul(k, hn::Set(dd, Ln2By64Low)));
  // 1 + r + r^2/2 + r^3/6 + r^4/24 in Estrin's scheme (a dependency chain of 4 operations).
  const auto r2 = hn::Mul(r, r);
  const auto low = hn::Add(hn::Set(dd, 1.0), r);
  const auto mid = hn::Add(hn::Set(dd, 0.5), hn::Mul(hn::Set(dd, 1.0 / 6), r));
  const auto p = hn::Add(low, hn::Mul(r2, hn::Add(mid, hn::Mul(r2, hn::Set(dd, 1.0 / 24)))));
  // k's integer sits in the low bits of k_shifted: its low 6 bits pick 2^(j/64), the rest plus
  // 1023 is 2^floor(k/64)'s exponent field.
  const auto k_bits = hn::BitCast(du, k_shifted);
  const auto table_value = hn::GatherIndex(
      dd, ExpTable(), hn::BitCast(di, hn::And(k_bits, hn::Set(du, std::uint64_t{63}))));
  const auto two_to_k =
      hn::BitCast(dd, hn::ShiftLeft<52>(hn::Add(hn::ShiftRight<TableBits>(k_bits),
                                                hn::Set(du, std::uint64_t{1023}))));
  return hn::Mul(hn::Mul(table_value, p), two_to_k);
}

// e^x rounded to binary32 from just below and just above, for clamped non-NaN arguments.
template <class DF>
HWY_INLINE void ExpRoundedBothWays(DF df, hn::Vec<DF> x, hn::Vec<DF>& below, hn::Vec<DF>& above) {
#if HWY_TARGET == HWY_SCALAR
  // The one-lane fallback: its lane in double directly.
  const hn::Rebind<double, DF> dd;
  const auto y = ExpInDouble(dd, hn::PromoteTo(dd, x));
  below = hn::DemoteTo(df, hn::Mul(y, hn::Set(dd, BelowFactor)));
  above = hn::DemoteTo(df, hn::Mul(y, hn::Set(dd, AboveFactor)));
#else
  // Each half of the float lanes fills a vector of doubles.
  const hn::Half<DF> dh;
  const hn::Rebind<double, decltype(dh)> dd;
  const auto y_low = ExpInDouble(dd, hn::PromoteTo(dd, hn::LowerHalf(dh, x)));
  const auto y_high = ExpInDouble(dd, hn::PromoteTo(dd, hn::UpperHalf(dh, x)));
  const auto round = [&](auto y, double factor) {
    return hn::DemoteTo(dh, hn::Mul(y, hn::Set(dd, factor)));
  };
  below = hn::Combine(df, round(y_high, BelowFactor), round(y_low, BelowFactor));
  above = hn::Combine(df, round(y_high, AboveFactor), round(y_low, AboveFactor));
#endif
}

// e^x in every lane: the bits of fp_exp, except that a NaN argument gives a NaN of any payload.
// kArgumentsInRange: the caller guarantees every argument is NaN or within [-104, 88.72] (the
// tanh block's are within [-32, 32]); the range masks would then be all false, so leaving them
// out changes no result.
template <bool kArgumentsInRange, class DF>
HWY_INLINE hn::Vec<DF> ExpLanes(DF df, hn::Vec<DF> x) {
  const hn::RebindToUnsigned<DF> du;
  hn::Vec<DF> below, above, result;
  if (kArgumentsInRange) {
    ExpRoundedBothWays(df, x, below, above);
    result = below;
  } else {
    const auto underflows = hn::Lt(x, hn::Set(df, UnderflowBelow));
    const auto overflows = hn::Gt(x, hn::Set(df, float_of(LargestFiniteArgument)));
    ExpRoundedBothWays(df, hn::IfThenZeroElse(hn::Or(underflows, overflows), x), below, above);
    result = hn::IfThenElse(overflows, hn::BitCast(df, hn::Set(du, PosInf)),
                            hn::IfThenZeroElse(underflows, below));
  }
  // NaN lanes give the same NaN both ways, so only a real rounding ambiguity differs.
  const auto ambiguous = hn::Ne(hn::BitCast(du, below), hn::BitCast(du, above));
  if (HWY_UNLIKELY(!hn::AllFalse(du, ambiguous))) {
    HWY_ALIGN std::uint32_t args[hn::MaxLanes(du)], values[hn::MaxLanes(du)],
        flags[hn::MaxLanes(du)];
    hn::Store(hn::BitCast(du, x), du, args);
    hn::Store(hn::BitCast(du, result), du, values);
    hn::Store(hn::VecFromMask(du, ambiguous), du, flags);
    for (std::size_t i = 0; i < hn::Lanes(du); ++i) {
      if (flags[i] != 0) values[i] = fp_exp(args[i]);
    }
    result = hn::BitCast(df, hn::Load(du, values));
  }
  return result;
}

template <class DF>
HWY_INLINE hn::Vec<DF> CanonicalNans(DF df, hn::Vec<DF> v) {
  const hn::RebindToUnsigned<DF> du;
  return hn::IfThenElse(hn::IsNaN(v), hn::BitCast(df, hn::Set(du, CanonicalNan)), v);
}

// c = w th*(a) in every lane, the bits of contribution_value (NaN canonical).
template <class DF, class V = hn::Vec<DF>>
HWY_INLINE V ContributionLanes(DF df, V a, V x0, V dx, V y0, V dy, V w) {
  const auto clamp = hn::Set(df, float_of(TanhClampBits));
  const auto negative_clamp = hn::Set(df, -float_of(TanhClampBits));
  const auto u = hn::Mul(hn::Sub(a, x0), dx);
  auto v = hn::Mul(u, hn::Set(df, 2.0f));
  v = hn::IfThenElse(hn::Gt(v, clamp), clamp,
                     hn::IfThenElse(hn::Lt(v, negative_clamp), negative_clamp, v));
  const auto e = ExpLanes</*kArgumentsInRange=*/true>(df, v);
  const auto one = hn::Set(df, 1.0f);
  const auto th = hn::Div(hn::Sub(e, one), hn::Add(e, one));
  return CanonicalNans(df, hn::Mul(hn::Mul(hn::Sub(th, y0), dy), w));
}

// One vector of contributions as the cycle stores them (six words each): as three 64-bit words
// each, (a, x0), (dx, y0), (dy, w), de-interleaved in two halves and split into their 32-bit
// halves, so that no scalar transposition is needed (the one-lane fallback loads each field).
template <class DF>
HWY_INLINE hn::Vec<DF> ContributionLanesOfRecords(DF df, const Contribution* in) {
  const hn::RebindToUnsigned<DF> du;
#if HWY_TARGET == HWY_SCALAR
  // One lane: each field is a one-lane load.
  const auto field = [&](const std::uint32_t& word) {
    return hn::BitCast(df, hn::LoadU(du, &word));
  };
  return ContributionLanes(df, field(in->a), field(in->x0), field(in->dx), field(in->y0),
                           field(in->dy), field(in->w));
#else
  const hn::Repartition<std::uint64_t, DF> d64;
  static_assert(sizeof(Contribution) == 3 * sizeof(std::uint64_t), "six 32-bit words");
  const auto* words = reinterpret_cast<const std::uint64_t*>(in);
  hn::Vec<decltype(d64)> p0, p1, p2, q0, q1, q2;
  hn::LoadInterleaved3(d64, words, p0, p1, p2);
  hn::LoadInterleaved3(d64, words + 3 * hn::Lanes(d64), q0, q1, q2);
  const auto even = [&](auto low, auto high) {
    return hn::BitCast(df, hn::ConcatEven(du, hn::BitCast(du, high), hn::BitCast(du, low)));
  };
  const auto odd = [&](auto low, auto high) {
    return hn::BitCast(df, hn::ConcatOdd(du, hn::BitCast(du, high), hn::BitCast(du, low)));
  };
  return ContributionLanes(df, even(p0, q0), odd(p0, q0), even(p1, q1), odd(p1, q1), even(p2, q2),
                           odd(p2, q2));
#endif
}

void ExpOfBits(const std::uint32_t* in, std::uint32_t* out, std::size_t count) {
  const hn::ScalableTag<float> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const std::size_t lanes = hn::Lanes(df);
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) {
    const auto e =
        ExpLanes</*kArgumentsInRange=*/false>(df, hn::BitCast(df, hn::LoadU(du, in + i)));
    hn::StoreU(hn::BitCast(du, CanonicalNans(df, e)), du, out + i);
  }
  if (i < count) {
    HWY_ALIGN std::uint32_t tail[hn::MaxLanes(du)] = {};
    std::copy(in + i, in + count, tail);
    const auto e = ExpLanes</*kArgumentsInRange=*/false>(df, hn::BitCast(df, hn::Load(du, tail)));
    hn::Store(hn::BitCast(du, CanonicalNans(df, e)), du, tail);
    std::copy(tail, tail + (count - i), out + i);
  }
}

constexpr std::size_t RecordPrefetchBytes = 8192;

void ContributionValuesOfRecords(const Contribution* in, std::size_t count, std::uint32_t* out) {
  const hn::ScalableTag<float> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const std::size_t lanes = hn::Lanes(df);
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) {
    // Records read straight from a cycle stream from memory: keep the lines some way ahead coming.
    const auto* ahead = reinterpret_cast<const std::uint8_t*>(in + i) + RecordPrefetchBytes;
    for (std::size_t line = 0; line < lanes * sizeof(Contribution); line += 64)
      hwy::Prefetch(ahead + line);
    hn::StoreU(hn::BitCast(du, ContributionLanesOfRecords(df, in + i)), du, out + i);
  }
  if (i < count) {
    // Zero contributions pad the tail (their value, -0 * 0, is computed and dropped).
    Contribution tail[hn::MaxLanes(df)] = {};
    HWY_ALIGN std::uint32_t values[hn::MaxLanes(du)];
    std::copy(in + i, in + count, tail);
    hn::Store(hn::BitCast(du, ContributionLanesOfRecords(df, tail)), du, values);
    std::copy(values, values + (count - i), out + i);
  }
}

void ContributionValuesOfColumns(const ContributionColumns& in, std::size_t count,
                                 std::uint32_t* out) {
  const hn::ScalableTag<float> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const std::size_t lanes = hn::Lanes(df);
  const auto load = [&](const std::uint32_t* column, std::size_t i) {
    return hn::BitCast(df, hn::LoadU(du, column + i));
  };
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) {
    const auto c = ContributionLanes(df, load(in.a, i), load(in.x0, i), load(in.dx, i),
                                     load(in.y0, i), load(in.dy, i), load(in.w, i));
    hn::StoreU(hn::BitCast(du, c), du, out + i);
  }
  if (i < count) {
    Contribution tail[hn::MaxLanes(df)] = {};
    for (std::size_t k = i; k < count; ++k) {
      tail[k - i] = {in.a[k], in.x0[k], in.dx[k], in.y0[k], in.dy[k], in.w[k]};
    }
    HWY_ALIGN std::uint32_t values[hn::MaxLanes(du)];
    hn::Store(hn::BitCast(du, ContributionLanesOfRecords(df, tail)), du, values);
    std::copy(values, values + (count - i), out + i);
  }
}

constexpr std::size_t PrefetchDistance = 256;  // emotions

std::size_t GatherEmotions(const EmotionSource& source, const std::uint32_t* emotions,
                           std::size_t count, std::size_t capacity, Contribution* records,
                           std::uint32_t* offsets, std::uint32_t* counts) {
  // An emotion of up to six contributions is copied as whole byte vectors (144 bytes rounded up:
  // three on AVX-512), which needs no loop on its size; the next emotion overwrites the excess.
  const hn::ScalableTag<std::uint8_t> d8;
  const std::size_t vector_bytes = hn::Lanes(d8);
  constexpr std::size_t EmotionBytes = MaxContributionsPerEmotion * sizeof(Contribution);
  const std::size_t copy_vectors = (EmotionBytes + vector_bytes - 1) / vector_bytes;
  static_assert(GatherSlack * sizeof(Contribution) >= 192, "room for three 64-byte vectors");
  const auto* source_end =
      reinterpret_cast<const std::uint8_t*>(source.contributions + source.contribution_count);
  std::size_t filled = 0, k = 0;
  for (; k < count && k < capacity; ++k) {
    // The emotions a core gets are scattered over the cycle (Worst Fit alternates them), which
    // the hardware prefetcher follows badly: ask for one some way ahead, its three cache lines.
    if (k + PrefetchDistance < count) {
      const Contribution* later =
          source.contributions + source.begins[emotions[k + PrefetchDistance]];
      const auto* ahead = reinterpret_cast<const std::uint8_t*>(later);
      hwy::Prefetch(ahead);
      hwy::Prefetch(ahead + 64);
      hwy::Prefetch(ahead + 128);
    }
    const std::uint32_t begin = source.begins[emotions[k]];
    const std::size_t n = source.begins[emotions[k] + 1] - begin;
    if (filled + n > capacity) break;
    const auto* from = reinterpret_cast<const std::uint8_t*>(source.contributions + begin);
    auto* to = reinterpret_cast<std::uint8_t*>(records + filled);
    if (n <= MaxContributionsPerEmotion && from + copy_vectors * vector_bytes <= source_end) {
      for (std::size_t v = 0; v < copy_vectors; ++v) {
        hn::StoreU(hn::LoadU(d8, from + v * vector_bytes), d8, to + v * vector_bytes);
      }
    } else {
      std::copy(source.contributions + begin, source.contributions + begin + n, records + filled);
    }
    offsets[k] = static_cast<std::uint32_t>(filled);
    counts[k] = static_cast<std::uint32_t>(n);
    filled += n;
  }
  return k;
}

// One vector of emotions, lane j summing emotion j: six gathers, the missing terms -0 (x + -0 = x
// for every x, +0 and NaN included), in contribution order.
template <class DF>
HWY_INLINE hn::Vec<DF> SumLanes(DF df, const float* values, hn::Vec<hn::RebindToSigned<DF>> offset,
                                hn::Vec<hn::RebindToSigned<DF>> count) {
  const hn::RebindToSigned<DF> di;
  const auto nothing = hn::Set(df, float_of(AccumulatorStart));
  auto sum = nothing;
  for (int i = 0; i < static_cast<int>(MaxContributionsPerEmotion); ++i) {
    const auto c = hn::GatherIndex(df, values, hn::Add(offset, hn::Set(di, i)));
    sum =
        hn::Add(sum, hn::IfThenElse(hn::RebindMask(df, hn::Gt(count, hn::Set(di, i))), c, nothing));
  }
  return CanonicalNans(df, sum);
}

void EmotionSums(const std::uint32_t* values, const std::uint32_t* offsets,
                 const std::uint32_t* counts, std::size_t emotions, std::uint32_t* out) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const std::size_t lanes = hn::Lanes(df);
  const auto* floats = reinterpret_cast<const float*>(values);
  const auto load = [&](const std::uint32_t* p) { return hn::BitCast(di, hn::LoadU(du, p)); };
  std::size_t k = 0;
  for (; k + lanes <= emotions; k += lanes) {
    hn::StoreU(hn::BitCast(du, SumLanes(df, floats, load(offsets + k), load(counts + k))), du,
               out + k);
  }
  if (k < emotions) {
    // Padding lanes sum nothing from offset 0.
    HWY_ALIGN std::uint32_t tail_offsets[hn::MaxLanes(du)] = {}, tail_counts[hn::MaxLanes(du)] = {},
                            sums[hn::MaxLanes(du)];
    std::copy(offsets + k, offsets + emotions, tail_offsets);
    std::copy(counts + k, counts + emotions, tail_counts);
    hn::Store(hn::BitCast(du, SumLanes(df, floats, load(tail_offsets), load(tail_counts))), du,
              sums);
    std::copy(sums, sums + (emotions - k), out + k);
  }
}

// ---- the compact region: appraisals and table indices ------------------------------------------

// One vector of compact contributions: the appraisals loaded, the five parameters gathered from
// the table's columns by the lanes' u8 indices (widened to 32 bits; the table is in L1). For any
// table; a small one is faster looked up in registers (TableLookup below).
struct TableGather {
  template <class DF>
  HWY_INLINE hn::Vec<DF> operator()(DF df, const std::uint32_t* words,
                                    hn::Vec<hn::RebindToSigned<DF>> entry,
                                    std::size_t column) const {
    (void)column;
    return hn::GatherIndex(df, reinterpret_cast<const float*>(words), entry);
  }
};

// A table of at most kVectors x lanes entries held in registers: each column's entry chosen by a
// lane permutation within each vector (TableLookupLanes, on the index's low bits), the vector by
// the index's high bits (later vectors overriding earlier ones where the index reaches them).
template <class DF, std::size_t kVectors>
struct TableLookup {
  hn::Vec<DF> columns[5][kVectors];
  TableLookup(DF df, const CompactParameterTable& table) {
    const std::uint32_t* words[5] = {table.x0, table.dx, table.y0, table.dy, table.w};
    const hn::RebindToUnsigned<DF> du;
    for (std::size_t c = 0; c < 5; ++c) {
      for (std::size_t v = 0; v < kVectors; ++v) {
        columns[c][v] = hn::BitCast(df, hn::LoadU(du, words[c] + v * hn::Lanes(df)));
      }
    }
  }
  HWY_INLINE hn::Vec<DF> operator()(DF df, const std::uint32_t* words,
                                    hn::Vec<hn::RebindToSigned<DF>> entry,
                                    std::size_t column) const {
    (void)words;
    const hn::RebindToSigned<DF> di;
    const auto within = hn::IndicesFromVec(
        df, hn::And(entry, hn::Set(di, static_cast<std::int32_t>(hn::Lanes(df) - 1))));
    auto value = hn::TableLookupLanes(columns[column][0], within);
    for (std::size_t v = 1; v < kVectors; ++v) {
      const auto reached = hn::RebindMask(
          df, hn::Gt(entry, hn::Set(di, static_cast<std::int32_t>(v * hn::Lanes(df) - 1))));
      value = hn::IfThenElse(reached, hn::TableLookupLanes(columns[column][v], within), value);
    }
    return value;
  }
};

template <class DF, class Parameters>
HWY_INLINE hn::Vec<DF> CompactLanes(DF df, const std::uint32_t* a, const std::uint8_t* index,
                                    const CompactParameterTable& table,
                                    const Parameters& parameters) {
  const hn::RebindToUnsigned<DF> du;
  const hn::RebindToSigned<DF> di;
  const hn::Rebind<std::uint8_t, DF> d8;
  const auto entry = hn::BitCast(di, hn::PromoteTo(du, hn::LoadU(d8, index)));
  return ContributionLanes(df, hn::BitCast(df, hn::LoadU(du, a)),
                           parameters(df, table.x0, entry, 0), parameters(df, table.dx, entry, 1),
                           parameters(df, table.y0, entry, 2), parameters(df, table.dy, entry, 3),
                           parameters(df, table.w, entry, 4));
}

template <class DF, class Parameters>
HWY_INLINE void CompactValuesWith(DF df, const std::uint32_t* a, const std::uint8_t* index,
                                  std::size_t count, const CompactParameterTable& table,
                                  const Parameters& parameters, std::uint32_t* out) {
  const hn::RebindToUnsigned<DF> du;
  const std::size_t lanes = hn::Lanes(df);
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) {
    hn::StoreU(hn::BitCast(du, CompactLanes(df, a + i, index + i, table, parameters)), du, out + i);
  }
  if (i < count) {
    // The tail padded with appraisal 0 and entry 0 (any entry is readable), its values dropped.
    HWY_ALIGN std::uint32_t tail_a[hn::MaxLanes(du)] = {}, values[hn::MaxLanes(du)];
    std::uint8_t tail_index[hn::MaxLanes(du)] = {};
    std::copy(a + i, a + count, tail_a);
    std::copy(index + i, index + count, tail_index);
    hn::Store(hn::BitCast(du, CompactLanes(df, tail_a, tail_index, table, parameters)), du, values);
    std::copy(values, values + (count - i), out + i);
  }
}

// Tables of up to this many vectors are looked up in registers, larger ones gathered (and every
// table on the one-lane fallback, where a gather is one load).
constexpr std::size_t MaxLookupVectors = 4;

void CompactContributionValues(const std::uint32_t* a, const std::uint8_t* index, std::size_t count,
                               const CompactParameterTable& table, std::uint32_t* out) {
  const hn::ScalableTag<float> df;
  const std::size_t lanes = hn::Lanes(df);
  const std::size_t vectors = (std::max<std::size_t>(table.size, 1) + lanes - 1) / lanes;
#if HWY_TARGET != HWY_SCALAR
  const auto with = [&](auto lookup) {
    CompactValuesWith(df, a, index, count, table, lookup, out);
  };
  using D = decltype(df);
  switch (vectors) {
    case 1:
      return with(TableLookup<D, 1>(df, table));
    case 2:
      return with(TableLookup<D, 2>(df, table));
    case 3:
      return with(TableLookup<D, 3>(df, table));
    case 4:
      return with(TableLookup<D, 4>(df, table));
    default:
      break;
  }
  static_assert(MaxLookupVectors == 4, "a case per vector count");
#else
  (void)vectors;
#endif
  CompactValuesWith(df, a, index, count, table, TableGather(), out);
}

// Contributions evaluated per block of a compact region: their values stay in L1 for the sums.
constexpr std::size_t CompactBlock = 1024;

// s = AccumulatorStart + c[0] + c[1] + ..., one binary32 addition at a time, in order.
HWY_INLINE float SumInOrder(float sum, const std::uint32_t* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) sum += float_of(values[i]);
  return sum;
}

// The sums of emotions begins[0 .. emotions) of a block whose values start at contribution
// `base`: lane j sums emotion j's first six (SumLanes); an emotion of more is summed again whole.
void CompactSums(const std::uint32_t* values, const std::uint32_t* begins, std::uint32_t base,
                 std::size_t emotions, std::uint32_t* out) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const std::size_t lanes = hn::Lanes(df);
  const auto* floats = reinterpret_cast<const float*>(values);
  const auto sums = [&](const std::uint32_t* b, std::uint32_t* to) {
    const auto first = hn::Sub(hn::LoadU(du, b), hn::Set(du, base));
    const auto count =
        hn::BitCast(di, hn::Sub(hn::Sub(hn::LoadU(du, b + 1), hn::Set(du, base)), first));
    hn::StoreU(hn::BitCast(du, SumLanes(df, floats, hn::BitCast(di, first), count)), du, to);
    return !hn::AllFalse(
        di, hn::Gt(count, hn::Set(di, static_cast<std::int32_t>(MaxContributionsPerEmotion))));
  };
  const auto resum_long = [&](const std::uint32_t* b, std::size_t n, std::uint32_t* to) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t c = b[j + 1] - b[j];
      if (c > MaxContributionsPerEmotion) {
        to[j] = canonical(SumInOrder(float_of(AccumulatorStart), values + (b[j] - base), c));
      }
    }
  };
  std::size_t k = 0;
  for (; k + lanes <= emotions; k += lanes) {
    if (HWY_UNLIKELY(sums(begins + k, out + k))) resum_long(begins + k, lanes, out + k);
  }
  if (k < emotions) {
    // Padding lanes: emotions of no contributions at the block's end.
    HWY_ALIGN std::uint32_t tail_begins[hn::MaxLanes(du) + 1], tail_out[hn::MaxLanes(du)];
    std::fill(tail_begins, tail_begins + lanes + 1, begins[emotions]);
    std::copy(begins + k, begins + emotions + 1, tail_begins);
    if (HWY_UNLIKELY(sums(tail_begins, tail_out))) resum_long(tail_begins, emotions - k, tail_out);
    std::copy(tail_out, tail_out + (emotions - k), out + k);
  }
}

void CompactEmotionValues(const CompactRegion& region, std::uint32_t* out) {
  // Zeroed once: the sums read (and drop) up to five words past an emotion's values.
  HWY_ALIGN std::uint32_t values[CompactBlock + GatherSlack] = {};
  const std::uint32_t* begins = region.begins;
  const std::size_t n = region.emotion_count;
  std::size_t first = 0;
  while (first < n) {
    const std::uint32_t base = begins[first];
    if (begins[first + 1] - base > CompactBlock) {
      // An emotion larger than a block: its values in block-sized pieces, the sum carried.
      float sum = float_of(AccumulatorStart);
      for (std::uint32_t from = base; from < begins[first + 1]; from += CompactBlock) {
        const std::size_t count = std::min<std::size_t>(CompactBlock, begins[first + 1] - from);
        CompactContributionValues(region.a + from, region.index + from, count, *region.table,
                                  values);
        sum = SumInOrder(sum, values, count);
      }
      out[first] = canonical(sum);
      ++first;
      continue;
    }
    // The block: the emotions from `first` whose contributions all lie within CompactBlock of base.
    const std::uint32_t* end =
        std::upper_bound(begins + first + 1, begins + n + 1, base + CompactBlock);
    const std::size_t last = static_cast<std::size_t>(end - 1 - begins);
    CompactContributionValues(region.a + base, region.index + base, begins[last] - base,
                              *region.table, values);
    CompactSums(values, begins + first, base, last - first, out + first);
    first = last;
  }
}

VectorKernel ThisTargetKernel() {
  VectorKernel k;
  k.target = HWY_TARGET;
  k.name = hwy::TargetName(HWY_TARGET);
  k.float_lanes = hn::Lanes(hn::ScalableTag<float>());
  k.exp = &ExpOfBits;
  k.contribution_values = &ContributionValuesOfRecords;
  k.column_contribution_values = &ContributionValuesOfColumns;
  k.gather_emotions = &GatherEmotions;
  k.emotion_sums = &EmotionSums;
  k.compact_contribution_values = &CompactContributionValues;
  k.compact_emotion_values = &CompactEmotionValues;
  return k;
}

}  // namespace HWY_NAMESPACE
}  // namespace emo::golden
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace emo::golden {

HWY_EXPORT(ThisTargetKernel);

VectorKernel dispatched_vector_kernel() { return HWY_DYNAMIC_DISPATCH(ThisTargetKernel)(); }

std::vector<VectorKernel> runnable_vector_kernels() {
  std::vector<VectorKernel> kernels;
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    kernels.push_back(HWY_DYNAMIC_DISPATCH(ThisTargetKernel)());
  }
  hwy::SetSupportedTargetsForTest(0);  // back to the CPU's own choice
  return kernels;
}

}  // namespace emo::golden
#endif  // HWY_ONCE
