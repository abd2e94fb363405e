// SPDX-License-Identifier: Apache-2.0
// The CSV forms of a trace cycle and of its results (the interchange contract,
// workload/trace/FORMAT.md):
//   trace:   emotion,a,x0,dx,y0,dy,w     one row per contribution, an emotion's rows consecutive
//   results: emotion,es,es_hex           one row per emotion, in the trace's order
#pragma once

#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/attention_cycle.hpp"
#include "workload/trace/trace_error.hpp"

namespace emo::workload {

// Reads a CSV trace emotion by emotion, so that a large hand-converted file streams too.
class CsvTraceReader {
 public:
  explicit CsvTraceReader(const std::string& path, ReadOptions options = {});
  CsvTraceReader(std::unique_ptr<std::istream> input, std::string name, ReadOptions options = {});

  // The next emotion's id and contributions; false at the end of the file.
  bool next_emotion(std::uint64_t& id, std::vector<Contribution>& contributions);

 private:
  void read_header();
  bool read_row();  // into row_*, false at end of file
  [[noreturn]] void fail(std::uint64_t line, const std::string& what) const;

  std::unique_ptr<std::istream> input_;
  std::string name_;
  ReadOptions options_;
  std::uint64_t line_number_ = 0;
  std::string line_;
  bool have_row_ = false;  // a row read ahead that belongs to the next emotion
  bool saw_blank_ = false;
  std::uint64_t row_line_ = 0;
  std::uint64_t row_id_ = 0;
  Contribution row_;
  std::unordered_set<std::uint64_t> seen_ids_;
};

// Whether a trace path names the CSV form (by its .csv ending) rather than the binary one.
inline bool is_csv_path(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
}

AttentionCycle read_csv_trace(const std::string& path, ReadOptions options = {});
// Writes every number with nine significant digits, which reads back bit for bit.
void write_csv_trace(const std::string& path, const AttentionCycle& cycle);

struct EmotionResult {
  std::uint64_t emotion = 0;
  std::uint32_t es = 0;  // binary32 bits
};

// es with nine significant digits, es_hex as eight lowercase hex digits of the same bits.
void write_results_csv(const std::string& path, const std::vector<std::uint64_t>& emotion_ids,
                       const std::vector<std::uint32_t>& results);
// Accepts es_hex in either case; refuses rows whose es and es_hex disagree.
std::vector<EmotionResult> read_results_csv(const std::string& path);

}  // namespace emo::workload
