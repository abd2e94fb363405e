// SPDX-License-Identifier: Apache-2.0
// Helpers for the trace tests: scratch files, and a byte-level builder of binary traces that
// follows workload/trace/FORMAT.md on its own (so the reader is checked against the document, and
// bad files can be made on purpose).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "golden/emotion_model.hpp"
#include "workload/trace/binary_trace.hpp"

namespace emo::test {

// In the build's scratch folder (TEST_TMPDIR, tests/CMakeLists.txt), not /tmp.
inline std::string scratch_path(const std::string& name) {
  return ::testing::TempDir() + "emocosim_trace_test_" + std::to_string(::getpid()) + "_" + name;
}

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

class TraceBytes {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double d) {
    std::uint64_t b;
    std::memcpy(&b, &d, 8);
    u64(b);
  }
  void text(const std::string& s) { bytes_ += s; }
  std::size_t size() const { return bytes_.size(); }
  // CRC-32 of bytes [from, end) appended.
  void crc_from(std::size_t from, std::uint32_t tamper = 0) {
    u32(crc32(bytes_.data() + from, bytes_.size() - from) ^ tamper);
  }
  std::string& bytes() { return bytes_; }

  // A file header per FORMAT.md.
  void header(std::uint32_t cycles, std::uint32_t version = 1, const char* magic = "EMOTRACE") {
    const std::size_t start = size();
    text(std::string(magic, 8));
    u32(version);
    const std::size_t size_at = size();
    u32(0);  // patched
    u32(cycles);
    u32(0);
    u64(42);
    f64(0.1);
    f64(0.01);
    f64(0.0);
    f64(0.1);
    u64(2000000);
    const std::string scenario = "complex/relaxed/2.0";
    u16(static_cast<std::uint16_t>(scenario.size()));
    text(scenario);
    u16(1);
    u8(4);
    text("test");
    for (std::uint32_t v : {0x3f000000u, 0x40400000u, 0xbf800000u, 0x3f000000u, 0x3e99999au})
      u32(v);
    const std::uint32_t total = static_cast<std::uint32_t>(size() - start + 4);
    for (int i = 0; i < 4; ++i) bytes_[size_at + i] = static_cast<char>(total >> (8 * i));
    crc_from(start);
  }
  void cycle(std::uint32_t index, std::uint64_t emotions, std::uint64_t contributions) {
    const std::size_t start = size();
    text("CYCL");
    u32(index);
    u64(emotions);
    u64(contributions);
    crc_from(start);
  }
  // A chunk of emotions with the given contribution counts; `declared` overrides the chunk
  // header's contribution count when non-negative.
  void chunk(const std::vector<unsigned>& counts, long declared = -1, std::uint32_t crc_tamper = 0,
             std::uint32_t first_id = 0, std::uint32_t bad_bits = 0) {
    const std::size_t start = size();
    text("CHNK");
    u32(static_cast<std::uint32_t>(counts.size()));
    unsigned total = 0;
    for (unsigned c : counts) total += c;
    u32(declared >= 0 ? static_cast<std::uint32_t>(declared) : total);
    std::uint32_t id = first_id;
    for (unsigned c : counts) {
      u64(id++);
      u8(static_cast<std::uint8_t>(c));
      for (unsigned i = 0; i < c; ++i) {
        u32(bad_bits ? bad_bits : 0x3f000000u);  // a
        for (std::uint32_t v : {0x3f000000u, 0x40400000u, 0xbf800000u, 0x3f000000u, 0x3e99999au})
          u32(v);
      }
    }
    crc_from(start, crc_tamper);
  }

 private:
  std::string bytes_;
};

// A committed trace and the digest of its golden results, as workload/traces/DIGESTS lists them.
struct CommittedTrace {
  std::string file;
  std::size_t cycles = 0;
  std::string digest;
};

// Every trace <traces_dir>/DIGESTS lists, in its order.
inline std::vector<CommittedTrace> committed_traces(const std::string& traces_dir) {
  std::ifstream in(traces_dir + "/DIGESTS");
  std::vector<CommittedTrace> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    CommittedTrace t;
    fields >> t.file >> t.cycles >> t.digest;
    out.push_back(t);
  }
  return out;
}

}  // namespace emo::test
