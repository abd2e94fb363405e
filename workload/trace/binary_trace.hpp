// SPDX-License-Identifier: Apache-2.0
// The recorded-trace binary format (workload/trace/FORMAT.md): versioned, little-endian,
// CRC-checked per header and per chunk of at most ChunkEmotions emotions, so a reader holds one
// chunk at a time and a 50 MB cycle never has to be in memory unless the caller wants it there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/attention_cycle.hpp"
#include "core/crc32.hpp"
#include "workload/trace/trace_error.hpp"
#include "workload/trace/trace_header.hpp"

namespace emo::workload {

inline constexpr std::uint32_t TraceFormatVersion = 1;
inline constexpr std::size_t ChunkEmotions = 4096;

class BinaryTraceWriter {
 public:
  // Creates a temporary file beside `path`; nothing appears under `path` until finish().
  BinaryTraceWriter(const std::string& path, const TraceHeader& header);
  // Throws std::invalid_argument for an emotion with 0 or more than 6 contributions.
  void write_cycle(const AttentionCycle& cycle);
  // Writes the final cycle count into the header and renames the file into place.
  void finish();

 private:
  void write_header();

  TraceHeader header_;
  AtomicOutputFile file_;
  std::vector<unsigned char> buffer_;
};

// What a cycle's own header says, checked against what follows it.
struct CycleInfo {
  std::uint32_t index = 0;
  std::uint64_t emotion_count = 0;
  std::uint64_t contribution_count = 0;
};

// Reads a trace in a stream: header(), then for each cycle next_cycle() and its chunks with
// next_chunk() (or the whole cycle with read_cycle()). Every violation throws TraceError.
class BinaryTraceReader {
 public:
  explicit BinaryTraceReader(const std::string& path, ReadOptions options = {});
  // For in-memory input (the fuzz target); `name` is what messages call the file.
  BinaryTraceReader(std::unique_ptr<std::istream> input, std::string name,
                    ReadOptions options = {});

  const TraceHeader& header() const { return header_; }

  // Starts the next cycle; false after the last one (having checked nothing follows it). The
  // chunks of the previous cycle must have been read.
  bool next_cycle(CycleInfo& info);
  // Replaces `chunk` with the next chunk of the current cycle; false when the cycle is complete
  // (having checked its totals against its header).
  bool next_chunk(AttentionCycle& chunk);
  // next_cycle() and all its chunks at once; false after the last cycle.
  bool read_cycle(AttentionCycle& cycle, CycleInfo* info = nullptr);

 private:
  void read_header();
  [[noreturn]] void fail(const std::string& record, const std::string& what) const;
  std::string cycle_record() const;
  // The next chunk's header and records into chunk_bytes_, its counts and CRC-32 checked;
  // `record` names the chunk in errors.
  void read_chunk_bytes(const std::string& record, std::uint32_t& emotions,
                        std::uint32_t& contributions);
  // chunk_bytes_'s records into `chunk`, each emotion's counts and (unless allowed) finiteness
  // checked.
  void decode_chunk(const std::string& record, std::uint32_t emotions, std::uint32_t contributions,
                    AttentionCycle& chunk);
  // Reads exactly `size` bytes or reports truncation of `what`.
  void read_exact(void* data, std::size_t size, const std::string& record, const char* what);
  void check_finite(const Contribution& c, const std::string& record) const;

  std::unique_ptr<std::istream> input_;
  std::string name_;
  ReadOptions options_;
  TraceHeader header_;
  std::uint64_t offset_ = 0;  // bytes consumed, for messages
  std::uint32_t cycles_started_ = 0;
  bool in_cycle_ = false;
  CycleInfo current_;
  std::uint64_t chunks_read_ = 0;
  std::uint64_t emotions_read_ = 0;
  std::uint64_t contributions_read_ = 0;
  std::vector<unsigned char> chunk_bytes_;
};

// Whole-trace conveniences for small traces and tests.
void write_binary_trace(const std::string& path, const TraceHeader& header,
                        const std::vector<AttentionCycle>& cycles);
std::vector<AttentionCycle> read_binary_trace(const std::string& path,
                                              TraceHeader* header = nullptr,
                                              ReadOptions options = {});

}  // namespace emo::workload
