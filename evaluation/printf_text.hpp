// SPDX-License-Identifier: Apache-2.0
// A number as printf would print it with `fmt` (one double conversion), for the report's tables,
// CSVs and gnuplot scripts.
#pragma once

#include <cstdio>
#include <string>

namespace emo::evaluation {

inline std::string printf_text(double v, const char* fmt) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace emo::evaluation
