// SPDX-License-Identifier: Apache-2.0
// Coverage builds only (EMO_COVERAGE, `make coverage`): a model's coverage counters live in the
// model and are gone with it, so each owner writes its context's coverage just before the model
// goes, into EMO_COVERAGE_DIR (nothing when unset). Two files a model: the points summed over
// instances, as verilator_coverage reports them, and the cover properties alone per instance,
// because a processor's replicas share their cover statements' source and would otherwise count
// as one. File names carry the process and a sequence number: CTest runs many processes at once
// and a process may build many models. Without EMO_COVERAGE this does nothing.
#pragma once

#include <verilated.h>

#ifdef EMO_COVERAGE
#include <unistd.h>
#include <verilated_cov.h>

#include <atomic>
#include <cstdlib>
#include <string>
#endif

namespace emo::verilated {

inline void write_coverage([[maybe_unused]] VerilatedContext& context) {
#ifdef EMO_COVERAGE
  const char* dir = std::getenv("EMO_COVERAGE_DIR");
  if (dir == nullptr || *dir == '\0') return;
  static std::atomic<unsigned> sequence{0};
  const std::string stem =
      std::string(dir) + "/" + std::to_string(::getpid()) + "_" + std::to_string(sequence++);
  VerilatedCovContext* coverage = context.coveragep();
  coverage->write((stem + ".dat").c_str());
  coverage->clearNonMatch("v_user");
  coverage->forcePerInstance(true);
  coverage->write((stem + ".user.dat").c_str());
#endif
}

}  // namespace emo::verilated
