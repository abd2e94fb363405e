// SPDX-License-Identifier: Apache-2.0
#include "workload/trace/binary_trace.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/byte_order.hpp"
#include "workload/trace/number_text.hpp"

namespace emo::workload {

namespace {

constexpr char FileMagic[8] = {'E', 'M', 'O', 'T', 'R', 'A', 'C', 'E'};
constexpr std::uint32_t CycleMagic = 0x4C435943u;  // "CYCL" as little-endian bytes
constexpr std::uint32_t ChunkMagic = 0x4B4E4843u;  // "CHNK"
constexpr std::size_t FixedHeaderBytes = 74;       // up to the scenario's length field
constexpr std::size_t MaxHeaderBytes = 1u << 20;   // a sane bound before allocating
constexpr std::size_t CycleHeaderBytes = 28;
constexpr std::size_t ChunkHeaderBytes = 12;
constexpr std::size_t RecordHeaderBytes = 9;  // id, count
constexpr std::size_t ContributionBytes = 24;

std::string quoted_magic(const unsigned char* p, std::size_t n) {
  std::string text;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = p[i];
    if (c >= 0x20 && c < 0x7F) {
      text.push_back(static_cast<char>(c));
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      text += hex;
    }
  }
  return "'" + text + "'";
}

void put_contribution(std::vector<unsigned char>& out, const Contribution& c) {
  for (std::uint32_t Contribution::*word : ContributionWords) le::put_u32(out, c.*word);
}

Contribution get_contribution(const unsigned char* p) {
  Contribution c;
  for (std::uint32_t Contribution::*word : ContributionWords) {
    c.*word = le::get_u32(p);
    p += sizeof(std::uint32_t);
  }
  return c;
}

std::vector<unsigned char> encode_header(const TraceHeader& h) {
  std::vector<unsigned char> out;
  le::put_bytes(out, FileMagic, sizeof FileMagic);
  le::put_u32(out, TraceFormatVersion);
  le::put_u32(out, 0);  // header size, patched below
  le::put_u32(out, h.cycle_count);
  le::put_u32(out, 0);  // flags: none defined in version 1
  le::put_u64(out, h.seed);
  le::put_f64(out, h.attention_cycle_s);
  le::put_f64(out, h.budget_s);
  le::put_f64(out, h.epsilon_low);
  le::put_f64(out, h.epsilon_high);
  le::put_u64(out, h.target_contributions);
  if (h.scenario.size() > 0xFFFF) throw std::invalid_argument("scenario name too long");
  le::put_u16(out, static_cast<std::uint16_t>(h.scenario.size()));
  le::put_bytes(out, h.scenario.data(), h.scenario.size());
  if (h.character.size() > 0xFFFF) throw std::invalid_argument("character too large");
  le::put_u16(out, static_cast<std::uint16_t>(h.character.size()));
  for (const CharacterEntry& e : h.character) {
    if (e.name.empty() || e.name.size() > 0xFF)
      throw std::invalid_argument("character entry name must be 1 to 255 bytes");
    le::put_u8(out, static_cast<std::uint8_t>(e.name.size()));
    le::put_bytes(out, e.name.data(), e.name.size());
    for (std::uint32_t v : {e.x0, e.dx, e.y0, e.dy, e.w}) le::put_u32(out, v);
  }
  const std::uint32_t size = static_cast<std::uint32_t>(out.size() + 4);
  le::store_u32(out.data() + 12, size);
  le::put_u32(out, crc32(out.data(), out.size()));
  return out;
}

class MemoryBoundsCursor {
 public:
  MemoryBoundsCursor(const unsigned char* p, std::size_t size) : p_(p), end_(p + size) {}
  bool has(std::size_t n) const { return static_cast<std::size_t>(end_ - p_) >= n; }
  const unsigned char* take(std::size_t n) {
    const unsigned char* at = p_;
    p_ += n;
    return at;
  }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
};

// Walks the records of a chunk body by their own counts; returns why they disagree with the
// chunk header's counts, or "" when they agree (or cannot be told apart from corruption).
std::string count_disagreement(const unsigned char* body, std::size_t size, std::uint32_t emotions,
                               std::uint32_t contributions) {
  std::size_t at = 0;
  std::uint64_t held = 0;
  for (std::uint32_t e = 0; e < emotions; ++e) {
    if (at + RecordHeaderBytes > size) break;
    const unsigned count = body[at + 8];
    if (count == 0 || count > MaxContributionsPerEmotion) return "";
    at += RecordHeaderBytes + count * ContributionBytes;
    held += count;
    if (at > size)
      return "counts disagree: the chunk header says " + std::to_string(contributions) +
             " contributions, its records hold more";
  }
  if (held != contributions && at <= size)
    return "counts disagree: the chunk header says " + std::to_string(contributions) +
           " contributions, its records hold " + std::to_string(held);
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Writer

BinaryTraceWriter::BinaryTraceWriter(const std::string& path, const TraceHeader& header)
    : header_(header), file_(path) {
  header_.cycle_count = 0;
  write_header();
}

void BinaryTraceWriter::write_header() {
  const std::vector<unsigned char> bytes = encode_header(header_);
  file_.stream().write(reinterpret_cast<const char*>(bytes.data()),
                       static_cast<std::streamsize>(bytes.size()));
}

void BinaryTraceWriter::write_cycle(const AttentionCycle& cycle) {
  if (const auto e = first_misshapen_emotion(cycle))
    throw std::invalid_argument("emotion " + std::to_string(cycle.emotion_id(*e)) + " has " +
                                std::to_string(cycle.contribution_count(*e)) +
                                " contributions (1 to 6 allowed)");
  std::vector<unsigned char>& out = buffer_;
  out.clear();
  le::put_u32(out, CycleMagic);
  le::put_u32(out, header_.cycle_count);
  le::put_u64(out, cycle.emotion_count());
  le::put_u64(out, cycle.contribution_count());
  le::put_u32(out, crc32(out.data(), out.size()));
  std::ofstream& stream = file_.stream();
  stream.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));

  for (std::size_t begin = 0; begin < cycle.emotion_count(); begin += ChunkEmotions) {
    const std::size_t end = std::min(cycle.emotion_count(), begin + ChunkEmotions);
    const std::size_t contributions = cycle.first_contribution(end - 1) +
                                      cycle.contribution_count(end - 1) -
                                      cycle.first_contribution(begin);
    out.clear();
    le::put_u32(out, ChunkMagic);
    le::put_u32(out, static_cast<std::uint32_t>(end - begin));
    le::put_u32(out, static_cast<std::uint32_t>(contributions));
    for (std::size_t e = begin; e < end; ++e) {
      le::put_u64(out, cycle.emotion_id(e));
      le::put_u8(out, static_cast<std::uint8_t>(cycle.contribution_count(e)));
      const Contribution* c = cycle.contributions_of(e);
      for (std::size_t i = 0; i < cycle.contribution_count(e); ++i) put_contribution(out, c[i]);
    }
    le::put_u32(out, crc32(out.data(), out.size()));
    stream.write(reinterpret_cast<const char*>(out.data()),
                 static_cast<std::streamsize>(out.size()));
  }
  ++header_.cycle_count;
}

void BinaryTraceWriter::finish() {
  file_.stream().seekp(0);
  write_header();
  file_.commit();
}

void write_binary_trace(const std::string& path, const TraceHeader& header,
                        const std::vector<AttentionCycle>& cycles) {
  BinaryTraceWriter writer(path, header);
  for (const AttentionCycle& cycle : cycles) writer.write_cycle(cycle);
  writer.finish();
}

// ---------------------------------------------------------------------------------------------
// Reader

BinaryTraceReader::BinaryTraceReader(const std::string& path, ReadOptions options)
    : name_(path), options_(options) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw TraceError(path, "file", "cannot open for reading");
  input_ = std::move(file);
  read_header();
}

BinaryTraceReader::BinaryTraceReader(std::unique_ptr<std::istream> input, std::string name,
                                     ReadOptions options)
    : input_(std::move(input)), name_(std::move(name)), options_(options) {
  read_header();
}

void BinaryTraceReader::fail(const std::string& record, const std::string& what) const {
  throw TraceError(name_, record, what);
}

void BinaryTraceReader::read_exact(void* data, std::size_t size, const std::string& record,
                                   const char* what) {
  input_->read(static_cast<char*>(data), static_cast<std::streamsize>(size));
  const auto got = static_cast<std::size_t>(input_->gcount());
  if (got != size)
    fail(record, std::string("truncated: ") + what + " needs " + std::to_string(size) +
                     " bytes at byte " + std::to_string(offset_) + ", the file has " +
                     std::to_string(got));
  offset_ += size;
}

void BinaryTraceReader::read_header() {
  unsigned char fixed[16];
  read_exact(fixed, sizeof fixed, "header", "the file header");
  if (std::memcmp(fixed, FileMagic, sizeof FileMagic) != 0)
    fail("header",
         "not an emotion trace: magic is " + quoted_magic(fixed, 8) + ", expected 'EMOTRACE'");
  const std::uint32_t version = le::get_u32(fixed + 8);
  if (version != TraceFormatVersion)
    fail("header", "unsupported format version " + std::to_string(version) +
                       " (this reader knows version " + std::to_string(TraceFormatVersion) + ")");
  const std::uint32_t size = le::get_u32(fixed + 12);
  if (size < FixedHeaderBytes + 2 + 4 || size > MaxHeaderBytes)
    fail("header", "header size " + std::to_string(size) + " is impossible");
  std::vector<unsigned char> bytes(size);
  std::memcpy(bytes.data(), fixed, sizeof fixed);
  read_exact(bytes.data() + sizeof fixed, size - sizeof fixed, "header", "the file header");
  const std::uint32_t stored_crc = le::get_u32(bytes.data() + size - 4);
  const std::uint32_t crc = crc32(bytes.data(), size - 4);
  if (crc != stored_crc)
    fail("header", "checksum mismatch (stored " + format_hex32(stored_crc) + ", computed " +
                       format_hex32(crc) + ")");

  MemoryBoundsCursor in(bytes.data() + 16, size - 16 - 4);
  auto need = [&](std::size_t n, const char* field) -> const unsigned char* {
    if (!in.has(n)) fail("header", std::string("field '") + field + "' runs past the header's end");
    return in.take(n);
  };
  header_.cycle_count = le::get_u32(need(4, "cycle count"));
  const std::uint32_t flags = le::get_u32(need(4, "flags"));
  if (flags != 0) fail("header", "unknown flags " + format_hex32(flags));
  header_.seed = le::get_u64(need(8, "seed"));
  header_.attention_cycle_s = le::get_f64(need(8, "Ta"));
  header_.budget_s = le::get_f64(need(8, "budget"));
  header_.epsilon_low = le::get_f64(need(8, "epsilon low"));
  header_.epsilon_high = le::get_f64(need(8, "epsilon high"));
  header_.target_contributions = le::get_u64(need(8, "target contributions"));
  for (double v :
       {header_.attention_cycle_s, header_.budget_s, header_.epsilon_low, header_.epsilon_high})
    if (!std::isfinite(v)) fail("header", "Ta, budget and epsilon band must be finite");
  const std::uint16_t scenario_size = le::get_u16(need(2, "scenario length"));
  const unsigned char* scenario = need(scenario_size, "scenario");
  header_.scenario.assign(reinterpret_cast<const char*>(scenario), scenario_size);
  const std::uint16_t entries = le::get_u16(need(2, "character entry count"));
  header_.character.clear();
  for (std::uint16_t i = 0; i < entries; ++i) {
    CharacterEntry entry;
    const std::uint8_t name_size = *need(1, "character entry name length");
    if (name_size == 0) fail("header", "character entry " + std::to_string(i) + " has no name");
    const unsigned char* name = need(name_size, "character entry name");
    entry.name.assign(reinterpret_cast<const char*>(name), name_size);
    const unsigned char* p = need(20, "character entry parameters");
    entry.x0 = le::get_u32(p);
    entry.dx = le::get_u32(p + 4);
    entry.y0 = le::get_u32(p + 8);
    entry.dy = le::get_u32(p + 12);
    entry.w = le::get_u32(p + 16);
    if (!options_.allow_non_finite)
      for (std::uint32_t v : {entry.x0, entry.dx, entry.y0, entry.dy, entry.w})
        if (!is_finite_bits(v))
          fail("header", "character entry '" + entry.name + "' has a non-finite parameter (" +
                             format_binary32(v) + "); allow_non_finite accepts it");
    header_.character.push_back(std::move(entry));
  }
  if (in.left() != 0)
    fail("header", std::to_string(in.left()) + " unexplained bytes at the header's end");
}

std::string BinaryTraceReader::cycle_record() const {
  return "cycle " + std::to_string(current_.index);
}

bool BinaryTraceReader::next_cycle(CycleInfo& info) {
  if (in_cycle_) {
    AttentionCycle skipped;
    while (next_chunk(skipped)) {}
  }
  if (cycles_started_ == header_.cycle_count) {
    if (input_->peek() != std::char_traits<char>::eof())
      fail("end of file", "data after the last cycle (the header says " +
                              std::to_string(header_.cycle_count) + " cycles) at byte " +
                              std::to_string(offset_));
    return false;
  }
  const std::string record = "cycle " + std::to_string(cycles_started_);
  unsigned char bytes[CycleHeaderBytes];
  if (input_->peek() == std::char_traits<char>::eof())
    fail(record, "truncated: the header says " + std::to_string(header_.cycle_count) +
                     " cycles, the file ends after " + std::to_string(cycles_started_));
  read_exact(bytes, sizeof bytes, record, "the cycle header");
  if (le::get_u32(bytes) != CycleMagic)
    fail(record, "bad cycle magic " + quoted_magic(bytes, 4) + " at byte " +
                     std::to_string(offset_ - CycleHeaderBytes) + ", expected 'CYCL'");
  const std::uint32_t stored_crc = le::get_u32(bytes + 24);
  const std::uint32_t crc = crc32(bytes, 24);
  if (crc != stored_crc)
    fail(record, "cycle header checksum mismatch (stored " + format_hex32(stored_crc) +
                     ", computed " + format_hex32(crc) + ")");
  current_.index = le::get_u32(bytes + 4);
  current_.emotion_count = le::get_u64(bytes + 8);
  current_.contribution_count = le::get_u64(bytes + 16);
  if (current_.index != cycles_started_)
    fail(record, "cycle header says index " + std::to_string(current_.index));
  if (current_.contribution_count < current_.emotion_count ||
      current_.contribution_count > current_.emotion_count * MaxContributionsPerEmotion)
    fail(record, "header counts disagree: " + std::to_string(current_.emotion_count) +
                     " emotions cannot hold " + std::to_string(current_.contribution_count) +
                     " contributions (1 to 6 each)");
  ++cycles_started_;
  in_cycle_ = true;
  chunks_read_ = emotions_read_ = contributions_read_ = 0;
  info = current_;
  return true;
}

void BinaryTraceReader::check_finite(const Contribution& c, const std::string& record) const {
  static const char* const names[] = {"a", "x0", "dx", "y0", "dy", "w"};
  const std::uint32_t values[] = {c.a, c.x0, c.dx, c.y0, c.dy, c.w};
  for (int i = 0; i < 6; ++i)
    if (!is_finite_bits(values[i]))
      fail(record, std::string("non-finite ") + names[i] + " = " + format_binary32(values[i]) +
                       " (refused unless allow_non_finite)");
}

void BinaryTraceReader::read_chunk_bytes(const std::string& record, std::uint32_t& emotions,
                                         std::uint32_t& contributions) {
  const std::uint64_t chunk_offset = offset_;
  unsigned char head[ChunkHeaderBytes];
  read_exact(head, sizeof head, record, "the chunk header");
  if (le::get_u32(head) != ChunkMagic)
    fail(record, "bad chunk magic " + quoted_magic(head, 4) + " at byte " +
                     std::to_string(chunk_offset) + ", expected 'CHNK'");
  emotions = le::get_u32(head + 4);
  contributions = le::get_u32(head + 8);
  if (emotions == 0 || emotions > ChunkEmotions)
    fail(record, "chunk holds " + std::to_string(emotions) + " emotions (1 to " +
                     std::to_string(ChunkEmotions) + " allowed)");
  if (emotions > current_.emotion_count - emotions_read_)
    fail(record, "counts disagree: the cycle header says " +
                     std::to_string(current_.emotion_count) + " emotions, its chunks hold more");
  if (contributions < emotions || contributions > emotions * MaxContributionsPerEmotion)
    fail(record, "chunk header counts disagree: " + std::to_string(emotions) +
                     " emotions cannot hold " + std::to_string(contributions) + " contributions");
  const std::size_t body = emotions * RecordHeaderBytes + contributions * ContributionBytes;
  chunk_bytes_.resize(ChunkHeaderBytes + body + 4);
  std::memcpy(chunk_bytes_.data(), head, sizeof head);
  read_exact(chunk_bytes_.data() + ChunkHeaderBytes, body + 4, record, "the chunk");
  const std::uint32_t stored_crc = le::get_u32(chunk_bytes_.data() + ChunkHeaderBytes + body);
  const std::uint32_t crc = crc32(chunk_bytes_.data(), ChunkHeaderBytes + body);
  if (crc != stored_crc) {
    // A chunk whose header counts disagree with its records puts its checksum somewhere else;
    // say so rather than just "checksum mismatch" when the records show it.
    const std::string disagreement =
        count_disagreement(chunk_bytes_.data() + ChunkHeaderBytes, body, emotions, contributions);
    if (!disagreement.empty()) fail(record, disagreement);
    fail(record, "checksum mismatch at byte " + std::to_string(chunk_offset) + " (stored " +
                     format_hex32(stored_crc) + ", computed " + format_hex32(crc) + ")");
  }
}

void BinaryTraceReader::decode_chunk(const std::string& record, std::uint32_t emotions,
                                     std::uint32_t contributions, AttentionCycle& chunk) {
  const std::size_t body = emotions * RecordHeaderBytes + contributions * ContributionBytes;
  chunk.reserve(emotions, contributions);
  MemoryBoundsCursor in(chunk_bytes_.data() + ChunkHeaderBytes, body);
  Contribution buffer[MaxContributionsPerEmotion];
  std::uint64_t held = 0;
  for (std::uint32_t e = 0; e < emotions; ++e) {
    const std::uint64_t emotion_index = emotions_read_ + e;
    auto emotion_record = [&](std::uint64_t id) {
      return cycle_record() + ", chunk " + std::to_string(chunks_read_) + ", emotion " +
             std::to_string(emotion_index) + " (id " + std::to_string(id) + ")";
    };
    if (!in.has(RecordHeaderBytes))
      fail(record, "counts disagree: the chunk header says " + std::to_string(emotions) +
                       " emotions and " + std::to_string(contributions) +
                       " contributions, its records need more bytes");
    const unsigned char* p = in.take(RecordHeaderBytes);
    const std::uint64_t id = le::get_u64(p);
    const unsigned count = p[8];
    if (count == 0 || count > MaxContributionsPerEmotion)
      fail(emotion_record(id), std::to_string(count) + " contributions (1 to 6 allowed)");
    if (!in.has(count * ContributionBytes))
      fail(emotion_record(id), "counts disagree: the chunk header says " +
                                   std::to_string(contributions) +
                                   " contributions, its records hold more");
    const unsigned char* q = in.take(count * ContributionBytes);
    for (unsigned i = 0; i < count; ++i) {
      buffer[i] = get_contribution(q + i * ContributionBytes);
      if (!options_.allow_non_finite) {
        const Contribution& c = buffer[i];
        if (!is_finite_bits(c.a) || !is_finite_bits(c.x0) || !is_finite_bits(c.dx) ||
            !is_finite_bits(c.y0) || !is_finite_bits(c.dy) || !is_finite_bits(c.w))
          check_finite(c, emotion_record(id) + ", contribution " + std::to_string(i));
      }
    }
    held += count;
    chunk.add_emotion(id, buffer, count);
  }
  if (in.left() != 0 || held != contributions)
    fail(record, "counts disagree: the chunk header says " + std::to_string(contributions) +
                     " contributions, its records hold " + std::to_string(held));
}

bool BinaryTraceReader::next_chunk(AttentionCycle& chunk) {
  chunk.clear();
  if (!in_cycle_) return false;
  if (emotions_read_ == current_.emotion_count) {
    if (contributions_read_ != current_.contribution_count)
      fail(cycle_record(),
           "counts disagree: the cycle header says " + std::to_string(current_.contribution_count) +
               " contributions, its chunks hold " + std::to_string(contributions_read_));
    in_cycle_ = false;
    return false;
  }
  const std::string record = cycle_record() + ", chunk " + std::to_string(chunks_read_);
  std::uint32_t emotions = 0, contributions = 0;
  read_chunk_bytes(record, emotions, contributions);
  decode_chunk(record, emotions, contributions, chunk);
  emotions_read_ += emotions;
  contributions_read_ += contributions;
  if (contributions_read_ > current_.contribution_count)
    fail(record, "counts disagree: the cycle header says " +
                     std::to_string(current_.contribution_count) +
                     " contributions, its chunks hold more");
  ++chunks_read_;
  return true;
}

bool BinaryTraceReader::read_cycle(AttentionCycle& cycle, CycleInfo* info) {
  CycleInfo local;
  if (!next_cycle(local)) return false;
  if (info) *info = local;
  cycle.clear();
  // Reserve from the header's counts, bounded so that a corrupt header cannot ask for terabytes.
  cycle.reserve(std::min<std::uint64_t>(local.emotion_count, 1u << 20),
                std::min<std::uint64_t>(local.contribution_count, 1u << 22));
  AttentionCycle chunk;
  while (next_chunk(chunk)) cycle.append(chunk);
  return true;
}

std::vector<AttentionCycle> read_binary_trace(const std::string& path, TraceHeader* header,
                                              ReadOptions options) {
  BinaryTraceReader reader(path, options);
  if (header) *header = reader.header();
  std::vector<AttentionCycle> cycles;
  AttentionCycle cycle;
  while (reader.read_cycle(cycle)) cycles.push_back(cycle);
  return cycles;
}

}  // namespace emo::workload
