// SPDX-License-Identifier: Apache-2.0
#include "workload/trace/csv_trace.hpp"

#include <array>
#include <cmath>
#include <string_view>

#include "core/atomic_file.hpp"
#include "golden/fp_bits.hpp"
#include "workload/trace/number_text.hpp"

namespace emo::workload {

namespace {

constexpr std::string_view TraceCsvHeader = "emotion,a,x0,dx,y0,dy,w";
constexpr std::string_view ResultsCsvHeader = "emotion,es,es_hex";
constexpr const char* FieldNames[] = {"emotion", "a", "x0", "dx", "y0", "dy", "w"};

// Splits on commas; no quoting: the contract's fields are plain numbers.
template <std::size_t N>
std::size_t split_fields(std::string_view line, std::array<std::string_view, N>& fields) {
  std::size_t count = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view field = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (count < N) fields[count] = field;
    ++count;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return count;
}

void strip_line_end(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

std::string line_record(std::uint64_t line) { return "line " + std::to_string(line); }

}  // namespace

CsvTraceReader::CsvTraceReader(const std::string& path, ReadOptions options)
    : name_(path), options_(options) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw TraceError(path, "file", "cannot open for reading");
  input_ = std::move(file);
  read_header();
}

CsvTraceReader::CsvTraceReader(std::unique_ptr<std::istream> input, std::string name,
                               ReadOptions options)
    : input_(std::move(input)), name_(std::move(name)), options_(options) {
  read_header();
}

void CsvTraceReader::fail(std::uint64_t line, const std::string& what) const {
  throw TraceError(name_, line_record(line), what);
}

void CsvTraceReader::read_header() {
  if (!std::getline(*input_, line_))
    fail(1, "empty file: expected the header '" + std::string(TraceCsvHeader) + "'");
  line_number_ = 1;
  strip_line_end(line_);
  if (line_.size() >= 3 && line_.compare(0, 3, "\xEF\xBB\xBF") == 0) line_.erase(0, 3);  // BOM
  if (line_ != TraceCsvHeader)
    fail(1, "header must be '" + std::string(TraceCsvHeader) + "', found '" + line_.substr(0, 80) +
                "'");
}

bool CsvTraceReader::read_row() {
  while (std::getline(*input_, line_)) {
    ++line_number_;
    strip_line_end(line_);
    if (line_.empty()) {
      // Only trailing blank lines are tolerated: a blank line between rows is a damaged file.
      saw_blank_ = true;
      continue;
    }
    if (saw_blank_) fail(line_number_, "row after a blank line");
    std::array<std::string_view, 7> fields;
    const std::size_t count = split_fields(line_, fields);
    if (count != 7)
      fail(line_number_,
           std::to_string(count) + " fields, expected 7 (" + std::string(TraceCsvHeader) + ")");
    std::string reason;
    if (!parse_emotion_id(fields[0], row_id_, reason)) fail(line_number_, reason);
    std::uint32_t values[6];
    for (int i = 0; i < 6; ++i) {
      if (!parse_binary32(fields[i + 1], values[i], reason))
        fail(line_number_, std::string("field ") + FieldNames[i + 1] + ": " + reason);
      if (!options_.allow_non_finite && !is_finite_bits(values[i]))
        fail(line_number_, std::string("field ") + FieldNames[i + 1] + ": non-finite value '" +
                               std::string(fields[i + 1]) + "' (refused unless allow_non_finite)");
    }
    row_ = Contribution{values[0], values[1], values[2], values[3], values[4], values[5]};
    row_line_ = line_number_;
    return true;
  }
  return false;
}

bool CsvTraceReader::next_emotion(std::uint64_t& id, std::vector<Contribution>& contributions) {
  contributions.clear();
  if (!have_row_ && !read_row()) return false;
  have_row_ = false;
  id = row_id_;
  if (!seen_ids_.insert(id).second)
    fail(row_line_, "emotion " + std::to_string(id) +
                        " reappears after other emotions (an emotion's rows must be consecutive)");
  contributions.push_back(row_);
  while (read_row()) {
    if (row_id_ != id) {
      have_row_ = true;
      break;
    }
    if (contributions.size() == MaxContributionsPerEmotion)
      fail(row_line_, "emotion " + std::to_string(id) + " has more than 6 contributions");
    contributions.push_back(row_);
  }
  return true;
}

AttentionCycle read_csv_trace(const std::string& path, ReadOptions options) {
  CsvTraceReader reader(path, options);
  AttentionCycle cycle;
  std::uint64_t id;
  std::vector<Contribution> contributions;
  while (reader.next_emotion(id, contributions)) cycle.add_emotion(id, contributions);
  return cycle;
}

void write_csv_trace(const std::string& path, const AttentionCycle& cycle) {
  AtomicOutputFile file(path);
  std::ofstream& out = file.stream();
  out << TraceCsvHeader << '\n';
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
    const Contribution* c = cycle.contributions_of(e);
    for (std::size_t i = 0; i < cycle.contribution_count(e); ++i) {
      out << cycle.emotion_id(e);
      for (std::uint32_t v : {c[i].a, c[i].x0, c[i].dx, c[i].y0, c[i].dy, c[i].w})
        out << ',' << format_binary32(v);
      out << '\n';
    }
  }
  file.commit();
}

void write_results_csv(const std::string& path, const std::vector<std::uint64_t>& emotion_ids,
                       const std::vector<std::uint32_t>& results) {
  if (emotion_ids.size() != results.size())
    throw std::invalid_argument("write_results_csv: ids and results differ in length");
  AtomicOutputFile file(path);
  std::ofstream& out = file.stream();
  out << ResultsCsvHeader << '\n';
  for (std::size_t i = 0; i < results.size(); ++i)
    out << emotion_ids[i] << ',' << format_binary32(results[i]) << ',' << format_hex32(results[i])
        << '\n';
  file.commit();
}

std::vector<EmotionResult> read_results_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TraceError(path, "file", "cannot open for reading");
  std::string line;
  if (!std::getline(in, line)) throw TraceError(path, line_record(1), "empty file");
  strip_line_end(line);
  if (line != ResultsCsvHeader)
    throw TraceError(path, line_record(1),
                     "header must be '" + std::string(ResultsCsvHeader) + "', found '" +
                         line.substr(0, 80) + "'");
  std::vector<EmotionResult> results;
  std::uint64_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    strip_line_end(line);
    if (line.empty()) continue;
    std::array<std::string_view, 3> fields;
    const std::size_t count = split_fields(line, fields);
    if (count != 3)
      throw TraceError(path, line_record(number),
                       std::to_string(count) + " fields, expected 3 (emotion,es,es_hex)");
    EmotionResult r;
    std::string reason;
    if (!parse_emotion_id(fields[0], r.emotion, reason))
      throw TraceError(path, line_record(number), reason);
    std::uint32_t es = 0;
    if (!parse_binary32(fields[1], es, reason))
      throw TraceError(path, line_record(number), "field es: " + reason);
    const std::string_view hex = fields[2];
    bool hex_ok = hex.size() == 8;
    std::uint32_t bits = 0;
    for (char c : hex) {
      int digit = -1;
      if (c >= '0' && c <= '9') digit = c - '0';
      else if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
      if (digit < 0) hex_ok = false;
      bits = bits << 4 | static_cast<std::uint32_t>(digit < 0 ? 0 : digit);
    }
    if (!hex_ok)
      throw TraceError(path, line_record(number),
                       "field es_hex: '" + std::string(hex) + "' is not eight hex digits");
    const bool both_nan = golden::is_nan_bits(es) && golden::is_nan_bits(bits);
    if (es != bits && !both_nan)
      throw TraceError(
          path, line_record(number),
          "es " + std::string(fields[1]) + " and es_hex " + std::string(hex) + " disagree");
    r.es = bits;
    results.push_back(r);
  }
  return results;
}

}  // namespace emo::workload
