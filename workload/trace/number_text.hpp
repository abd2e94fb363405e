// SPDX-License-Identifier: Apache-2.0
// binary32 values as text, exactly: the CSV formats' numbers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace emo::workload {

// Parses a decimal or C99 hex-float number (also inf/nan) into binary32 bits. Decimal input is
// correctly rounded (glibc's strtof), hex floats with at most 24 significant bits are exact.
// Returns false with a reason when the text is not a number or overflows binary32.
bool parse_binary32(std::string_view text, std::uint32_t& bits, std::string& reason);

// Parses a non-negative decimal integer that fits 64 bits.
bool parse_emotion_id(std::string_view text, std::uint64_t& id, std::string& reason);

// The shortest text that reads back to the same bits: "%.9g" (nine significant digits always
// round-trip binary32). NaN prints as "nan" or "-nan": CSV cannot carry a NaN payload.
std::string format_binary32(std::uint32_t bits);

// Eight lowercase hex digits.
std::string format_hex32(std::uint32_t bits);

bool is_finite_bits(std::uint32_t bits);

}  // namespace emo::workload
