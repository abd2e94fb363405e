// SPDX-License-Identifier: Apache-2.0
// The CC's side of the link stream (core/link_stream_layout.hpp): packs a schedule's beats in the
// link's encoding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/link_stream_layout.hpp"
#include "host/stream_scheduler.hpp"

namespace emo::host {

// Packs a schedule's stream a piece at a time (the prefix, then whole blocks), so that the CC
// can fill a DMA buffer that stays in cache. The cycle and the schedule must outlive the packer.
// Given each contribution's parameter table index (core/parameter_table.hpp, in the cycle's
// contribution order), it packs the compact form; without, the paper's.
class StreamPacker {
 public:
  StreamPacker(const AttentionCycle& cycle, const Schedule& schedule, std::uint32_t sequence,
               const std::vector<std::uint16_t>* table_indices = nullptr);

  StreamForm form() const { return indices_ ? StreamForm::Compact : StreamForm::Paper; }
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
  // One valid slot's record: contribution `i` of the cycle, in the stream's form.
  void write_record(std::uint8_t* out, std::uint32_t i) const;

  const AttentionCycle& cycle_;
  const Schedule& schedule_;
  std::uint32_t sequence_;
  const std::uint16_t* indices_;  // nullptr: the paper's form
  std::size_t record_bytes_;
  // Blocks [0, full_blocks_) have every slot valid and so full_block_bytes_ each.
  std::uint64_t full_blocks_;
  std::size_t full_block_bytes_;
  std::uint64_t stream_bytes_;
  std::vector<QueueCursor> cursors_;
  bool prefix_written_ = false;
  std::uint64_t next_block_ = 0;
};

// The whole stream at once (the compact form when given the table indices).
std::vector<std::uint8_t> pack_stream(const AttentionCycle& cycle, const Schedule& schedule,
                                      std::uint32_t sequence,
                                      const std::vector<std::uint16_t>* table_indices = nullptr);

}  // namespace emo::host
