// SPDX-License-Identifier: Apache-2.0
// The digest of a trace's golden results: 64-bit FNV-1a over the result bit patterns, each as
// four little-endian bytes, in emotion order, cycle after cycle. Chosen because it is a dozen
// lines anyone can re-implement to check a committed digest (offset basis 0xcbf29ce484222325,
// prime 0x100000001b3); it guards against accidental change, not against an adversary.
#pragma once

#include <cstdint>
#include <vector>

namespace emo {

class ResultsDigest {
 public:
  void add(std::uint32_t result_bits) {
    for (int byte = 0; byte < 4; ++byte) {
      state_ ^= (result_bits >> (8 * byte)) & 0xFFu;
      state_ *= Prime;
    }
  }
  void add(const std::vector<std::uint32_t>& results) {
    for (std::uint32_t r : results) add(r);
  }
  std::uint64_t value() const { return state_; }

 private:
  static constexpr std::uint64_t OffsetBasis = 0xcbf29ce484222325ull;
  static constexpr std::uint64_t Prime = 0x100000001b3ull;
  std::uint64_t state_ = OffsetBasis;
};

}  // namespace emo
