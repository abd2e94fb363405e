// SPDX-License-Identifier: Apache-2.0
// The link stream: the bytes the CC sends across the link for one attention cycle, the contract
// between the host's packer (host/link_stream) and the FPGA's stream engine (cosim/stream_format),
// docs/design.md §6.
//
// Layout, all little-endian:
//   header       16 bytes: magic "EMOS" u32, version u16 (2: the paper's form, 3: the compact
//                form), replicas R u16, sequence u32, beats u32
//   queue table  14 R entries of 8 bytes, queue q = 14 r + l in order: contributions u32, the
//                tag of its first emotion u16, reserved u16
//   blocks       beats in blocks of 8 (the last may be short). A block of n beats: the last
//                flags, ceil(n R / 8) bytes, bit j R + r for slot r of the block's beat j; then
//                the contributions of the block's valid slots, beat by beat and slot r ascending,
//                each a, x0, dx, y0, dy, w as u32 (24 bytes, as in the paper, §4.2.2); in the
//                compact form each a as u32 and its parameter table index
//                (core/parameter_table.hpp) as a TableIndexBytes unsigned (5 bytes at the table's
//                256 entries).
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
#include <optional>
#include <string>
#include <vector>

#include "core/beat.hpp"
#include "core/parameter_table.hpp"

namespace emo {

inline constexpr std::uint32_t StreamMagic = 0x534F4D45u;  // "EMOS" little-endian
inline constexpr std::uint16_t StreamVersion = 2;
inline constexpr std::uint16_t StreamVersionCompact = 3;

// The paper's form carries every operand; the compact one the appraisal and a table index.
enum class StreamForm { Paper, Compact };
inline const char* stream_form_name(StreamForm form) {
  return form == StreamForm::Paper ? "paper" : "compact";
}
// The form stream_form_name gives `name`; nullopt for any other text.
inline std::optional<StreamForm> stream_form_from_name(const std::string& name) {
  for (StreamForm form : {StreamForm::Paper, StreamForm::Compact}) {
    if (name == stream_form_name(form)) return form;
  }
  return std::nullopt;
}
inline std::uint16_t stream_version(StreamForm form) {
  return form == StreamForm::Paper ? StreamVersion : StreamVersionCompact;
}
inline constexpr std::size_t StreamHeaderBytes = 16;
inline constexpr std::size_t QueueEntryBytes = 8;
inline constexpr std::size_t ContributionBytes = 24;
inline constexpr std::size_t CompactContributionBytes = 4 + TableIndexBytes;
inline constexpr int BlockBeats = 8;

// What the compact stream costs a contribution on the link when every slot is used: its record
// and its slot's last flag (the paper's 24 B leave the flag out; at 5 B it is 2.5 % and counts).
inline constexpr double CompactStreamBytesPerContribution = 4.0 + TableIndexBytes + 1.0 / 8.0;
// A contribution's bytes on the link in either form, as the link ceilings count them.
inline constexpr double link_bytes_per_contribution(StreamForm form) {
  return form == StreamForm::Paper ? static_cast<double>(ContributionBytes)
                                   : CompactStreamBytesPerContribution;
}

// A valid slot's bytes in a block.
inline constexpr std::size_t record_bytes(StreamForm form) {
  return form == StreamForm::Paper ? ContributionBytes : CompactContributionBytes;
}

struct StreamHeader {
  std::uint32_t sequence = 0;
  std::uint16_t replicas = 0;
  std::uint32_t beats = 0;
  StreamForm form = StreamForm::Paper;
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

}  // namespace emo
