// SPDX-License-Identifier: Apache-2.0
// A file that appears under its name only when complete: writers write a temporary file beside
// the target and rename it over the target at commit, so a crash or an error never leaves a
// half-written trace that a later run would take for a real one.
#pragma once

#include <fstream>
#include <string>

namespace emo {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();  // removes the temporary file unless committed
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ofstream& stream() { return stream_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames into place; throws std::runtime_error naming the file on failure.
  void commit();

 private:
  std::string path_;
  std::string temporary_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

// The whole of `text` as the file at `path`, atomically.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace emo
