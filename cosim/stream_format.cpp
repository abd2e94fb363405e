#include "stream_format.hpp"

#include <zlib.h>

namespace emo::cosim {

namespace {

void put16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

std::uint32_t get32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::uint32_t get_mask(const std::uint8_t* p, std::size_t bytes) {
  std::uint32_t m = 0;
  for (std::size_t i = 0; i < bytes; ++i) m |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return m;
}

void put_mask(std::vector<std::uint8_t>& out, std::uint32_t mask, std::size_t bytes) {
  for (std::size_t i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(mask >> (8 * i)));
}

int popcount(std::uint32_t v) { return __builtin_popcount(v); }

// Mask bits at or above the stream's slot count mean nothing and are ignored.
std::uint32_t slot_mask(int replicas) { return (1u << replicas) - 1u; }

}  // namespace

std::size_t mask_bytes(int replicas) { return static_cast<std::size_t>((replicas + 7) / 8); }

std::size_t beat_record_bytes(const Beat& beat, int replicas) {
  std::size_t bytes = 3 * mask_bytes(replicas);
  for (int r = 0; r < replicas; ++r) {
    if (beat.slots[r].valid) bytes += ContributionBytes + (beat.slots[r].last ? TagBytes : 0);
  }
  return bytes;
}

void pack_stream_header(const StreamHeader& header, std::vector<std::uint8_t>& out) {
  put32(out, StreamMagic);
  put32(out, header.sequence);
  put16(out, header.replicas);
  put16(out, 0);
  put32(out, header.beats);
}

void pack_beat(const Beat& beat, int replicas, std::vector<std::uint8_t>& out) {
  std::uint32_t valid = 0, first = 0, last = 0;
  for (int r = 0; r < replicas; ++r) {
    const Slot& s = beat.slots[r];
    if (!s.valid) continue;
    valid |= 1u << r;
    if (s.first) first |= 1u << r;
    if (s.last) last |= 1u << r;
  }
  const std::size_t mb = mask_bytes(replicas);
  put_mask(out, valid, mb);
  put_mask(out, first, mb);
  put_mask(out, last, mb);
  for (int r = 0; r < replicas; ++r) {
    const Slot& s = beat.slots[r];
    if (!s.valid) continue;
    if (s.last) put16(out, s.tag);
    for (std::uint32_t v : {s.c.a, s.c.x0, s.c.dx, s.c.y0, s.c.dy, s.c.w}) put32(out, v);
  }
}

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  // zlib's crc32 resumes from a finished CRC, which is what a stream in packets needs.
  return static_cast<std::uint32_t>(::crc32(crc, data, static_cast<uInt>(size)));
}

StreamParser::StreamParser(int max_replicas) : max_replicas_(max_replicas) {}

bool StreamParser::fail(Error e, std::string text) {
  error_ = e;
  error_text_ = std::move(text);
  return false;
}

std::size_t StreamParser::pending_record_size() const {
  const int r = header_->replicas;
  const std::size_t mb = mask_bytes(r);
  if (partial_.size() < 3 * mb) return 0;
  const std::uint32_t valid = get_mask(partial_.data(), mb) & slot_mask(r);
  const std::uint32_t last = get_mask(partial_.data() + 2 * mb, mb) & valid;
  return 3 * mb + ContributionBytes * static_cast<std::size_t>(popcount(valid)) +
         TagBytes * static_cast<std::size_t>(popcount(last));
}

bool StreamParser::feed(const std::uint8_t* data, std::size_t size, std::vector<Beat>& beats) {
  if (error_ != Error::None) return false;
  std::size_t i = 0;
  while (i < size) {
    if (!header_) {
      const std::size_t take = std::min(size - i, StreamHeaderBytes - partial_.size());
      partial_.insert(partial_.end(), data + i, data + i + take);
      i += take;
      bytes_ += take;
      if (partial_.size() < StreamHeaderBytes) continue;
      if (get32(partial_.data()) != StreamMagic) return fail(Error::Magic, "stream header has no EMOS magic");
      StreamHeader h{get32(partial_.data() + 4), get16(partial_.data() + 8), get32(partial_.data() + 12)};
      if (h.replicas < 1 || h.replicas > max_replicas_) {
        return fail(Error::Replicas, "stream packed for " + std::to_string(h.replicas) +
                                         " slots, processor has " + std::to_string(max_replicas_));
      }
      header_ = h;
      partial_.clear();
      continue;
    }
    if (beats_parsed_ >= header_->beats) {
      return fail(Error::Overrun, "bytes beyond the header's " + std::to_string(header_->beats) + " beats");
    }
    // Take bytes until the record's size is known and then until it is complete.
    std::size_t need = pending_record_size();
    if (need == 0) need = 3 * mask_bytes(header_->replicas);
    const std::size_t take = std::min(size - i, need - partial_.size());
    partial_.insert(partial_.end(), data + i, data + i + take);
    i += take;
    bytes_ += take;
    const std::size_t full = pending_record_size();
    if (full == 0 || partial_.size() < full) continue;

    const int r_count = header_->replicas;
    const std::size_t mb = mask_bytes(r_count);
    const std::uint32_t valid = get_mask(partial_.data(), mb) & slot_mask(r_count);
    const std::uint32_t first = get_mask(partial_.data() + mb, mb);
    const std::uint32_t last = get_mask(partial_.data() + 2 * mb, mb);
    Beat beat;
    const std::uint8_t* p = partial_.data() + 3 * mb;
    for (int r = 0; r < r_count; ++r) {
      if (!(valid >> r & 1u)) continue;
      Slot& s = beat.slots[r];
      s.valid = true;
      s.first = first >> r & 1u;
      s.last = last >> r & 1u;
      if (s.last) {
        s.tag = get16(p);
        p += TagBytes;
      }
      s.c = {get32(p), get32(p + 4), get32(p + 8), get32(p + 12), get32(p + 16), get32(p + 20)};
      p += ContributionBytes;
    }
    beats.push_back(beat);
    ++beats_parsed_;
    partial_.clear();
  }
  return true;
}

void pack_result(const ResultRecord& record, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(record.tag);
  out[1] = static_cast<std::uint8_t>(record.tag >> 8);
  out[2] = record.replica;
  out[3] = 0;
  for (int i = 0; i < 4; ++i) out[4 + i] = static_cast<std::uint8_t>(record.es >> (8 * i));
}

ResultRecord unpack_result(const std::uint8_t* in) {
  return {get16(in), in[2], get32(in + 4)};
}

}  // namespace emo::cosim
