// SPDX-License-Identifier: Apache-2.0
#include "host/link_stream.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/byte_order.hpp"

namespace emo::host {

static_assert(sizeof(Contribution) == ContributionBytes, "a contribution is six packed u32");
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "contributions are copied as they lie in memory, which is the stream's order only on "
              "a little-endian host");

namespace {

constexpr std::uint32_t PrefetchAhead = 128;  // contributions, 48 cache lines: measured best

}  // namespace

StreamPacker::StreamPacker(const AttentionCycle& cycle, const Schedule& schedule,
                           std::uint32_t sequence, const std::vector<std::uint16_t>* table_indices)
    : cycle_(cycle),
      schedule_(schedule),
      sequence_(sequence),
      indices_(table_indices ? table_indices->data() : nullptr),
      record_bytes_(record_bytes(table_indices ? StreamForm::Compact : StreamForm::Paper)),
      full_block_bytes_(block_flag_bytes(BlockBeats, schedule.replicas()) +
                        record_bytes_ * BlockBeats * static_cast<std::size_t>(schedule.replicas())),
      cursors_(queue_cursors(cycle, schedule)) {
  if (schedule.contribution_count() != cycle.contribution_count())
    throw std::invalid_argument("the schedule was not made from this cycle");
  if (table_indices && table_indices->size() != cycle.contribution_count())
    throw std::invalid_argument("the table indices were not made from this cycle");
  if (beat_count() > 0xFFFFFFFFu) throw std::invalid_argument("more than 2^32 beats in one stream");
  // Beat b is full while every queue still has a contribution for it: below the first beat
  // past any queue's end.
  std::uint64_t full_beats = beat_count();
  for (int q = 0; q < schedule.queue_count(); ++q)
    full_beats = std::min(full_beats, queue_beat(q, schedule.queue_contributions(q)));
  full_blocks_ = full_beats / BlockBeats;
  stream_bytes_ = stream_prefix_bytes(replicas()) + record_bytes_ * cycle.contribution_count();
  if (block_count() > 0)
    stream_bytes_ += (block_count() - 1) * block_flag_bytes(BlockBeats, replicas()) +
                     block_flag_bytes(beats_in_block(block_count() - 1), replicas());
}

int StreamPacker::beats_in_block(std::uint64_t block) const {
  return static_cast<int>(std::min<std::uint64_t>(BlockBeats, beat_count() - block * BlockBeats));
}

std::size_t StreamPacker::block_bytes(std::uint64_t block) const {
  if (block < full_blocks_) return full_block_bytes_;
  const std::uint64_t first = block * BlockBeats;
  const int n = beats_in_block(block);
  std::size_t bytes = block_flag_bytes(n, replicas());
  for (int j = 0; j < n; ++j) {
    const std::uint64_t beat = first + static_cast<std::uint64_t>(j);
    for (int r = 0; r < replicas(); ++r) {
      const int q = queue_index(r, static_cast<int>(beat % Lanes));
      if (beat / Lanes < schedule_.queue_contributions(q)) bytes += record_bytes_;
    }
  }
  return bytes;
}

std::size_t StreamPacker::largest_piece_bytes() const {
  return std::max(stream_prefix_bytes(replicas()), full_block_bytes_);
}

void StreamPacker::write_prefix(std::uint8_t* out) const {
  le::store_u32(out, StreamMagic);
  le::store_u16(out + 4, stream_version(form()));
  le::store_u16(out + 6, static_cast<std::uint16_t>(replicas()));
  le::store_u32(out + 8, sequence_);
  le::store_u32(out + 12, static_cast<std::uint32_t>(beat_count()));
  std::uint8_t* entry = out + StreamHeaderBytes;
  for (int q = 0; q < schedule_.queue_count(); ++q, entry += QueueEntryBytes) {
    le::store_u32(entry, static_cast<std::uint32_t>(schedule_.queue_contributions(q)));
    le::store_u16(entry + 4, static_cast<std::uint16_t>(schedule_.queue_first_emotion(q)));
    le::store_u16(entry + 6, 0);
  }
}

void StreamPacker::write_record(std::uint8_t* out, std::uint32_t i) const {
  const Contribution* contributions = cycle_.contributions().data();
  if (!indices_) {
    std::memcpy(out, contributions + i, ContributionBytes);
    return;
  }
  le::store_u32(out, contributions[i].a);
  static_assert(TableIndexBytes == 1, "the compact record's index is one byte");
  out[4] = static_cast<std::uint8_t>(indices_[i]);
}

// Queue by queue rather than beat by beat, so that each queue's run of the cycle is read
// sequentially: beat-major order reads 14 R distant streams in turn, which defeats the hardware
// prefetcher at some replica counts. Every slot is valid here, so each one's place is known.
void StreamPacker::pack_full_blocks(std::uint8_t* out, std::uint64_t first, std::uint64_t end) {
  const std::size_t r_count = static_cast<std::size_t>(replicas());
  const std::size_t flag_bytes = block_flag_bytes(BlockBeats, replicas());
  const std::size_t block_size = full_block_bytes_;
  const Contribution* contributions = cycle_.contributions().data();
  const std::uint32_t last_contribution =
      static_cast<std::uint32_t>(cycle_.contribution_count() - 1);
  for (std::uint64_t k = first; k < end; ++k)
    std::memset(out + (k - first) * block_size, 0, flag_bytes);
  const std::uint64_t first_beat = first * BlockBeats, end_beat = end * BlockBeats;
  for (int r = 0; r < replicas(); ++r) {
    for (int lane = 0; lane < Lanes; ++lane) {
      QueueCursor c = cursors_[queue_index(r, lane)];
      for (std::uint64_t beat = next_beat_of_lane(first_beat, lane); beat < end_beat;
           beat += Lanes) {
        const std::uint64_t local = beat - first_beat;
        std::uint8_t* block = out + (local / BlockBeats) * block_size;
        const std::size_t slot = (local % BlockBeats) * r_count + static_cast<std::size_t>(r);
        const bool last = c.last();
        // Each queue's run is read in short bursts between the other queues', too short for the
        // hardware prefetcher to get ahead of: ask for the lines ahead of the burst.
        __builtin_prefetch(contributions + std::min(c.next + PrefetchAhead, last_contribution));
        write_record(block + flag_bytes + slot * record_bytes_, c.next);
        block[slot / 8] =
            static_cast<std::uint8_t>(block[slot / 8] | static_cast<unsigned>(last) << (slot % 8));
        c.advance(last);
      }
      cursors_[queue_index(r, lane)] = c;
    }
  }
}

void StreamPacker::pack_tail_block(std::uint8_t* out, std::uint64_t block) {
  const std::uint64_t first = block * BlockBeats;
  const int n = beats_in_block(block);
  const std::size_t flag_bytes = block_flag_bytes(n, replicas());
  std::memset(out, 0, flag_bytes);
  std::uint8_t* p = out + flag_bytes;
  for (int j = 0; j < n; ++j) {
    const int lane = static_cast<int>((first + static_cast<std::uint64_t>(j)) % Lanes);
    for (int r = 0; r < replicas(); ++r) {
      QueueCursor& c = cursors_[queue_index(r, lane)];
      if (c.done()) continue;
      const std::size_t slot = static_cast<std::size_t>(j * replicas() + r);
      const bool last = c.last();
      write_record(p, c.next);
      p += record_bytes_;
      if (last) out[slot / 8] = static_cast<std::uint8_t>(out[slot / 8] | 1u << (slot % 8));
      c.advance(last);
    }
  }
}

std::size_t StreamPacker::pack(std::uint8_t* out, std::size_t capacity) {
  std::size_t written = 0;
  if (!prefix_written_) {
    const std::size_t prefix = stream_prefix_bytes(replicas());
    if (capacity < prefix)
      throw std::invalid_argument("stream buffer of " + std::to_string(capacity) +
                                  " bytes cannot hold the " + std::to_string(prefix) +
                                  "-byte stream header");
    write_prefix(out);
    prefix_written_ = true;
    written = prefix;
  }
  if (next_block_ < full_blocks_) {
    const std::size_t full_size = full_block_bytes_;
    const std::uint64_t fit = (capacity - written) / full_size;
    const std::uint64_t end = std::min(full_blocks_, next_block_ + fit);
    pack_full_blocks(out + written, next_block_, end);
    written += static_cast<std::size_t>(end - next_block_) * full_size;
    next_block_ = end;
    if (next_block_ < full_blocks_) {
      if (written == 0)
        throw std::invalid_argument("stream buffer of " + std::to_string(capacity) +
                                    " bytes cannot hold a " + std::to_string(full_size) +
                                    "-byte block");
      return written;
    }
  }
  while (next_block_ < block_count()) {
    const std::size_t size = block_bytes(next_block_);
    if (size > capacity - written) {
      if (written == 0)
        throw std::invalid_argument("stream buffer of " + std::to_string(capacity) +
                                    " bytes cannot hold a " + std::to_string(size) + "-byte block");
      break;
    }
    pack_tail_block(out + written, next_block_);
    written += size;
    ++next_block_;
  }
  return written;
}

std::vector<std::uint8_t> pack_stream(const AttentionCycle& cycle, const Schedule& schedule,
                                      std::uint32_t sequence,
                                      const std::vector<std::uint16_t>* table_indices) {
  StreamPacker packer(cycle, schedule, sequence, table_indices);
  std::vector<std::uint8_t> stream(packer.stream_bytes());
  const std::size_t n = packer.pack(stream.data(), stream.size());
  if (n != stream.size() || !packer.done())
    throw std::logic_error("the stream's size was miscounted");
  return stream;
}

}  // namespace emo::host
