// SPDX-License-Identifier: Apache-2.0
#include "cosim/stream_format.hpp"

#include <algorithm>

#include "core/byte_order.hpp"

namespace emo::cosim {

StreamParser::StreamParser(int max_replicas) : max_replicas_(max_replicas) {}

bool StreamParser::fail(Error e, std::string text) {
  error_ = e;
  error_text_ = std::move(text);
  return false;
}

int StreamParser::valid_slots(std::uint64_t beat) const {
  int n = 0;
  const int lane = static_cast<int>(beat % Lanes);
  for (int r = 0; r < replicas_; ++r)
    n += queues_[static_cast<std::size_t>(queue_index(r, lane))].remaining > 0;
  return n;
}

std::size_t StreamParser::part_bytes() const {
  switch (part_) {
    case Part::Header:
      return StreamHeaderBytes;
    case Part::Queues:
      return stream_prefix_bytes(replicas_) - StreamHeaderBytes;
    case Part::Flags:
      return block_flag_bytes(
          static_cast<int>(std::min<std::uint64_t>(BlockBeats, beats_ - beats_parsed_)), replicas_);
    case Part::Beat:
      return record_bytes(form_) * static_cast<std::size_t>(valid_slots(beats_parsed_));
    case Part::Done:
      return 0;
  }
  return 0;
}

bool StreamParser::read_header() {
  const std::uint8_t* p = partial_.data();
  if (le::get_u32(p) != StreamMagic) return fail(Error::Magic, "stream header has no EMOS magic");
  const std::uint16_t version = le::get_u16(p + 4);
  if (version != StreamVersion && version != StreamVersionCompact)
    return fail(Error::Version, "stream format version " + std::to_string(version) +
                                    ", this engine reads " + std::to_string(StreamVersion) +
                                    " and " + std::to_string(StreamVersionCompact));
  form_ = version == StreamVersion ? StreamForm::Paper : StreamForm::Compact;
  replicas_ = le::get_u16(p + 6);
  if (replicas_ < 1 || replicas_ > max_replicas_)
    return fail(Error::Replicas, "stream packed for " + std::to_string(replicas_) +
                                     " slots, processor has " + std::to_string(max_replicas_));
  sequence_ = le::get_u32(p + 8);
  beats_ = le::get_u32(p + 12);
  part_ = Part::Queues;
  return true;
}

bool StreamParser::read_queue_table() {
  std::vector<QueueEntry> table(static_cast<std::size_t>(replicas_) * Lanes);
  queues_.assign(table.size(), QueueState{});
  for (std::size_t q = 0; q < table.size(); ++q) {
    const std::uint8_t* p = partial_.data() + q * QueueEntryBytes;
    table[q] = {le::get_u32(p), le::get_u16(p + 4)};
    queues_[q].remaining = table[q].contributions;
    queues_[q].tag = table[q].first_tag;
  }
  const std::uint64_t implied = beats_of_queue_table(table);
  if (implied != beats_)
    return fail(Error::Framing, "stream header says " + std::to_string(beats_) +
                                    " beats, its queue table " + std::to_string(implied));
  header_ = StreamHeader{sequence_, static_cast<std::uint16_t>(replicas_), beats_, form_};
  part_ = beats_ == 0 ? Part::Done : Part::Flags;
  return true;
}

bool StreamParser::read_beat(std::vector<ParsedBeat>& beats) {
  const std::uint64_t b = beats_parsed_;
  const int lane = static_cast<int>(b % Lanes);
  ParsedBeat out;
  out.bytes = partial_.size() + flag_bytes_pending_;
  flag_bytes_pending_ = 0;
  const std::uint8_t* p = partial_.data();
  out.beat.compact = form_ == StreamForm::Compact;
  for (int r = 0; r < replicas_; ++r) {
    const int q = queue_index(r, lane);
    QueueState& queue = queues_[static_cast<std::size_t>(q)];
    const std::size_t bit =
        static_cast<std::size_t>(b % BlockBeats) * static_cast<std::size_t>(replicas_) +
        static_cast<std::size_t>(r);
    const bool last = flags_[bit / 8] >> (bit % 8) & 1u;
    auto where = [&] { return "slot " + std::to_string(r) + " of beat " + std::to_string(b); };
    if (queue.remaining == 0) {
      if (last) return fail(Error::Framing, "last flag on empty " + where());
      continue;
    }
    Slot& s = out.beat.slots[static_cast<std::size_t>(r)];
    s.valid = true;
    s.first = queue.run == 0;
    s.last = last;
    s.tag = queue.tag;
    if (form_ == StreamForm::Paper) {
      s.c = {le::get_u32(p),      le::get_u32(p + 4),  le::get_u32(p + 8),
             le::get_u32(p + 12), le::get_u32(p + 16), le::get_u32(p + 20)};
    } else {
      s.c.a = le::get_u32(p);
      static_assert(TableIndexBytes == 1, "a compact record's index is one byte");
      s.index = p[4];
      if (s.index >= table_entries_)
        return fail(Error::Index, where() + " names parameter table entry " +
                                      std::to_string(s.index) + ", the loaded table has " +
                                      std::to_string(table_entries_));
    }
    p += record_bytes(form_);
    --queue.remaining;
    if (last) {
      queue.run = 0;
      ++queue.tag;
    } else if (++queue.run == MaxContributionsPerEmotion) {
      return fail(Error::Framing, "an emotion of more than 6 contributions at " + where());
    } else if (queue.remaining == 0) {
      return fail(Error::Framing,
                  "queue " + std::to_string(q) + " ends inside an emotion at " + where());
    }
  }
  beats.push_back(out);
  ++beats_parsed_;
  part_ = beats_parsed_ == beats_           ? Part::Done
          : beats_parsed_ % BlockBeats == 0 ? Part::Flags
                                            : Part::Beat;
  return true;
}

bool StreamParser::finish_part(std::vector<ParsedBeat>& beats) {
  switch (part_) {
    case Part::Header:
      return read_header();
    case Part::Queues:
      return read_queue_table();
    case Part::Flags:
      flags_ = partial_;
      flag_bytes_pending_ = partial_.size();
      part_ = Part::Beat;
      return true;
    case Part::Beat:
      return read_beat(beats);
    case Part::Done:
      break;
  }
  return true;
}

bool StreamParser::feed(const std::uint8_t* data, std::size_t size,
                        std::vector<ParsedBeat>& beats) {
  std::size_t i = 0;
  while (error_ == Error::None) {
    if (part_ == Part::Done) {
      if (i == size) return true;
      return fail(Error::Overrun, "bytes beyond the header's " + std::to_string(beats_) + " beats");
    }
    // Take bytes until the part is complete; a beat of empty slots needs none.
    const std::size_t need = part_bytes();
    if (partial_.size() < need) {
      if (i == size) return true;
      const std::size_t take = std::min(size - i, need - partial_.size());
      partial_.insert(partial_.end(), data + i, data + i + take);
      i += take;
      bytes_ += take;
      if (partial_.size() < need) return true;
    }
    if (!finish_part(beats)) return false;
    partial_.clear();
  }
  return false;
}

}  // namespace emo::cosim
