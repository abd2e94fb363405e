// SPDX-License-Identifier: Apache-2.0
// The one error type of the trace readers: its message is the single line a user sees, naming
// the file, the record and what is wrong, e.g.
//   "traces/a.bin: cycle 0, chunk 3, emotion 8195 (id 4711), byte 201733: 7 contributions
//   (1 to 6 allowed)".
#pragma once

#include <stdexcept>
#include <string>

namespace emo::workload {

class TraceError : public std::runtime_error {
 public:
  TraceError(const std::string& file, const std::string& record, const std::string& what)
      : std::runtime_error(file + ": " + record + ": " + what), file_(file), record_(record) {}

  const std::string& file() const { return file_; }
  const std::string& record() const { return record_; }

 private:
  std::string file_;
  std::string record_;
};

struct ReadOptions {
  // Non-finite appraisals or parameters (inf, NaN) are refused unless the caller asks for them,
  // e.g. a testbench that exercises the units' special cases on purpose.
  bool allow_non_finite = false;
};

}  // namespace emo::workload
