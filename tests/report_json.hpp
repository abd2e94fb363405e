// SPDX-License-Identifier: Apache-2.0
// emocosim's JSON report (cosim/report.cpp) parsed for the tests that inspect it. Look keys up
// with at(), and values with get<T>(): both throw when the key is missing or the value has another
// type, which fails the test, so that a check cannot pass on a report that lacks what it checks.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace emo::test {

inline nlohmann::json read_json_report(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": no report written");
  return nlohmann::json::parse(in);
}

// The report's cycles, at least one of them.
inline nlohmann::json report_cycles(const nlohmann::json& report) {
  const nlohmann::json& cycles = report.at("cycles");
  if (!cycles.is_array() || cycles.empty())
    throw std::runtime_error("the report's \"cycles\" is not a list of at least one cycle");
  return cycles;
}

}  // namespace emo::test
