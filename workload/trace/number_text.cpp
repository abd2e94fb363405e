// SPDX-License-Identifier: Apache-2.0
#include "workload/trace/number_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "golden/fp_bits.hpp"

namespace emo::workload {

namespace {
bool is_infinity_literal(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  std::string lower;
  for (char c : text) lower.push_back(static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c));
  return lower == "inf" || lower == "infinity";
}
}  // namespace

bool parse_binary32(std::string_view text, std::uint32_t& bits, std::string& reason) {
  if (text.empty()) {
    reason = "empty number";
    return false;
  }
  // strtof skips leading blanks by itself; the CSV rules allow none, so refuse them here.
  if (text.front() == ' ' || text.front() == '\t') {
    reason = "blank before number";
    return false;
  }
  const std::string copy(text);  // strtof needs the terminating NUL
  char* end = nullptr;
  errno = 0;
  const float value = std::strtof(copy.c_str(), &end);
  if (end == copy.c_str() || *end != '\0') {
    reason = "'" + copy + "' is not a number";
    return false;
  }
  if (errno == ERANGE && std::isinf(value) && !is_infinity_literal(text)) {
    reason = "'" + copy + "' overflows binary32";
    return false;
  }
  bits = golden::bits_of(value);
  return true;
}

bool parse_emotion_id(std::string_view text, std::uint64_t& id, std::string& reason) {
  if (text.empty()) {
    reason = "empty emotion id";
    return false;
  }
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') {
      reason = "emotion id '" + std::string(text) + "' is not a non-negative integer";
      return false;
    }
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (value > (UINT64_MAX - digit) / 10) {
      reason = "emotion id '" + std::string(text) + "' does not fit 64 bits";
      return false;
    }
    value = value * 10 + digit;
  }
  id = value;
  return true;
}

std::string format_binary32(std::uint32_t bits) {
  const float value = golden::float_of(bits);
  if (std::isnan(value)) return (bits >> 31) ? "-nan" : "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));
  return text;
}

std::string format_hex32(std::uint32_t bits) {
  char text[16];
  std::snprintf(text, sizeof text, "%08x", bits);
  return text;
}

bool is_finite_bits(std::uint32_t bits) { return (bits & 0x7F800000u) != 0x7F800000u; }

}  // namespace emo::workload
