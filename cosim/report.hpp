// The end-of-run report: in words for a terminal, and as JSON for scripts.
#pragma once

#include <ostream>
#include <string>

#include "cosim/platform_config.hpp"

namespace emo::cosim {

struct RunContext {
  std::string source;    // the trace file or the scenario name
  std::string scenario;  // the scenario, when known
  std::string platform;  // the preset's name, or device/link
  std::uint64_t seed = 0;
  bool seeded = false;
};

void print_report(std::ostream& out, const RunContext& context, const PlatformReport& report);
std::string report_json(const RunContext& context, const PlatformReport& report);

}  // namespace emo::cosim
