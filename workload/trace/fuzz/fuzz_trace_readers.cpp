// SPDX-License-Identifier: Apache-2.0
// libFuzzer target for the binary and CSV trace readers: any input must either read or throw
// TraceError; anything else (another exception, a crash, a sanitizer report, a huge
// allocation) is a bug. Built by `make fuzz` with clang (workload/trace/fuzz/CMakeLists.txt); the
// g++ suite links the same function and replays workload/trace/fuzz/corpus/ through it
// (test_trace_replay).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (const bool allow_non_finite : {false, true}) {
    const emo::workload::ReadOptions options{allow_non_finite};
    try {
      emo::workload::BinaryTraceReader reader(std::make_unique<std::istringstream>(bytes),
                                              "fuzz.bin", options);
      emo::AttentionCycle cycle;
      while (reader.read_cycle(cycle)) {}
    } catch (const emo::workload::TraceError&) {}
    try {
      emo::workload::CsvTraceReader reader(std::make_unique<std::istringstream>(bytes), "fuzz.csv",
                                           options);
      std::uint64_t id;
      std::vector<emo::Contribution> contributions;
      while (reader.next_emotion(id, contributions)) {}
    } catch (const emo::workload::TraceError&) {}
  }
  return 0;
}
