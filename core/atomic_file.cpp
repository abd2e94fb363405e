// SPDX-License-Identifier: Apache-2.0
#include "core/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace emo {

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)),
      // The pid keeps two concurrent writers of the same target from sharing a temporary file.
      temporary_path_(path_ + "." + std::to_string(::getpid()) + ".tmp") {
  stream_.open(temporary_path_, std::ios::binary | std::ios::trunc);
  if (!stream_)
    throw std::runtime_error(path_ + ": cannot create " + temporary_path_ + ": " +
                             std::strerror(errno));
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    stream_.close();
    std::remove(temporary_path_.c_str());
  }
}

void AtomicOutputFile::commit() {
  stream_.flush();
  const bool written = static_cast<bool>(stream_);
  stream_.close();
  if (!written || stream_.fail()) throw std::runtime_error(path_ + ": write failed (disk full?)");
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(path_ + ": cannot rename " + temporary_path_ +
                             " into place: " + std::strerror(errno));
  committed_ = true;
}

void write_text_file(const std::string& path, const std::string& text) {
  AtomicOutputFile out(path);
  out.stream() << text;
  out.commit();
}

}  // namespace emo
