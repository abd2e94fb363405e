// The bytes the CC sends across the link for one attention cycle: the scheduler's beats in the
// link's encoding (the FPGA's stream engine, cosim/stream_format, turns them back into beats).
//
// Layout, all little-endian:
//   header       16 bytes: magic "EMOS" u32, version u16 (2), replicas R u16, sequence u32,
//                beats u32
//   queue table  14 R entries of 8 bytes, queue q = 14 r + l in order: contributions u32, the
//                tag of its first emotion u16, reserved u16
//   blocks       beats in blocks of 8 (the last may be short). A block of n beats: the last
//                flags, ceil(n R / 8) bytes, bit j R + r for slot r of the block's beat j; then
//                the contributions of the block's valid slots, beat by beat and slot r ascending,
//                each a, x0, dx, y0, dy, w as u32 (24 bytes, as in the paper, §4.2.2).
//
// Everything else a beat carries follows from the queue table, which is why the stream costs only
// one bit per slot over the paper's bare 24 bytes: queue (r, l) sends its contributions in beats
// l, l + 14, ... with no gap, so slot r of beat b is valid while that queue has contributions
// left; a valid slot is its emotion's first if it is the queue's first or follows a last; its tag
// is the queue's first tag plus the number of lasts the queue sent before it (mod 2^16), which is
// the emotion index mod 2^16 that ResultMapper resolves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "attention_cycle.hpp"
#include "beat.hpp"
#include "stream_scheduler.hpp"

namespace emo {

inline constexpr std::uint32_t StreamMagic = 0x534F4D45u;  // "EMOS" little-endian
inline constexpr std::uint16_t StreamVersion = 2;
inline constexpr std::size_t StreamHeaderBytes = 16;
inline constexpr std::size_t QueueEntryBytes = 8;
inline constexpr std::size_t ContributionBytes = 24;
inline constexpr int BlockBeats = 8;

struct StreamHeader {
  std::uint32_t sequence = 0;
  std::uint16_t replicas = 0;
  std::uint32_t beats = 0;
};

struct QueueEntry {
  std::uint32_t contributions = 0;
  std::uint16_t first_tag = 0;
};

// Bytes of the header and queue table.
inline std::size_t stream_prefix_bytes(int replicas) {
  return StreamHeaderBytes + QueueEntryBytes * Lanes * static_cast<std::size_t>(replicas);
}
// Bytes of the last flags of a block of `beats` beats.
inline std::size_t block_flag_bytes(int beats, int replicas) {
  return (static_cast<std::size_t>(beats) * static_cast<std::size_t>(replicas) + 7) / 8;
}
// The beats a queue table implies: the longest queue's last beat, plus one.
std::uint64_t beats_of_queue_table(const std::vector<QueueEntry>& queues);

// Packs a schedule's stream a piece at a time (the prefix, then whole blocks), so that the CC
// can fill a DMA buffer that stays in cache. The cycle and the schedule must outlive the packer.
class StreamPacker {
 public:
  StreamPacker(const AttentionCycle& cycle, const Schedule& schedule, std::uint32_t sequence);

  std::uint64_t stream_bytes() const { return stream_bytes_; }
  // The largest piece pack() writes at once: a buffer this big always makes progress.
  std::size_t largest_piece_bytes() const;
  // Writes the next pieces that fit in `capacity` bytes; returns the bytes written, 0 once the
  // stream is done. Throws std::invalid_argument if not even the next piece fits.
  std::size_t pack(std::uint8_t* out, std::size_t capacity);
  bool done() const { return prefix_written_ && next_block_ == block_count(); }

 private:
  int replicas() const { return schedule_.replicas(); }
  std::uint64_t beat_count() const { return schedule_.beat_count(); }
  std::uint64_t block_count() const { return (beat_count() + BlockBeats - 1) / BlockBeats; }
  int beats_in_block(std::uint64_t block) const;
  std::size_t block_bytes(std::uint64_t block) const;
  void pack_full_blocks(std::uint8_t* out, std::uint64_t first, std::uint64_t end);
  void pack_tail_block(std::uint8_t* out, std::uint64_t block);
  void write_prefix(std::uint8_t* out) const;

  const AttentionCycle& cycle_;
  const Schedule& schedule_;
  std::uint32_t sequence_;
  // Blocks [0, full_blocks_) have every slot valid and so full_block_bytes_ each.
  std::uint64_t full_blocks_;
  std::size_t full_block_bytes_;
  std::uint64_t stream_bytes_;
  std::vector<QueueCursor> cursors_;
  bool prefix_written_ = false;
  std::uint64_t next_block_ = 0;
};

// The whole stream at once.
std::vector<std::uint8_t> pack_stream(const AttentionCycle& cycle, const Schedule& schedule,
                                      std::uint32_t sequence);

}  // namespace emo
