// The bytes the CC sends across the link for one attention cycle, and the result records the
// FPGA sends back (documented in cosim/README.md, "Link formats").
//
// Stream: a 16-byte header {magic "EMOS", sequence u32, replicas u16, reserved u16, beats u32},
// then one record per beat: three slot masks (valid, first, last; ceil(R/8) bytes each, slot r
// at bit r), then for each valid slot in ascending r: a u16 tag if it is the emotion's last
// contribution (the RTL's result carries the tag of the last), then a, x0, dx, y0, dy, w as u32.
// All little-endian. 24 bytes per contribution as in the paper (§4.2.2), plus about 3 bits per
// slot and 2 bytes per emotion of framing.
//
// Results: 8-byte records {tag u16, replica u8, reserved u8, es u32}, in FIFO-out order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "beat.hpp"

namespace emo::cosim {

inline constexpr std::uint32_t StreamMagic = 0x534F4D45u;  // "EMOS" little-endian
inline constexpr std::size_t StreamHeaderBytes = 16;
inline constexpr std::size_t ContributionBytes = 24;
inline constexpr std::size_t TagBytes = 2;
inline constexpr std::size_t ResultRecordBytes = 8;

struct StreamHeader {
  std::uint32_t sequence = 0;
  std::uint16_t replicas = 0;
  std::uint32_t beats = 0;
};

std::size_t mask_bytes(int replicas);

// The size of a beat's record in the stream.
std::size_t beat_record_bytes(const Beat& beat, int replicas);

// Appends the header / one beat record to `out`.
void pack_stream_header(const StreamHeader& header, std::vector<std::uint8_t>& out);
void pack_beat(const Beat& beat, int replicas, std::vector<std::uint8_t>& out);

// CRC-32 (IEEE 802.3, as zlib) of a byte range, continuing from `crc` (0 to start).
std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

// Parses a stream as its bytes arrive, in any split. Errors are sticky and say what is wrong.
class StreamParser {
 public:
  enum class Error { None, Magic, Replicas, Overrun };

  // `max_replicas`: the processor's replica count; a stream packed for more is refused.
  explicit StreamParser(int max_replicas);

  // Consumes bytes; complete beats are appended to `beats`. Returns false once an error is found.
  bool feed(const std::uint8_t* data, std::size_t size, std::vector<Beat>& beats);

  const std::optional<StreamHeader>& header() const { return header_; }
  std::uint64_t beats_parsed() const { return beats_parsed_; }
  std::uint64_t bytes_consumed() const { return bytes_; }
  Error error() const { return error_; }
  const std::string& error_text() const { return error_text_; }

 private:
  bool fail(Error e, std::string text);
  std::size_t pending_record_size() const;  // bytes the record in `partial_` needs, 0 if unknown

  int max_replicas_;
  std::optional<StreamHeader> header_;
  std::vector<std::uint8_t> partial_;
  std::uint64_t beats_parsed_ = 0;
  std::uint64_t bytes_ = 0;
  Error error_ = Error::None;
  std::string error_text_;
};

struct ResultRecord {
  std::uint16_t tag = 0;
  std::uint8_t replica = 0;
  std::uint32_t es = 0;
};

void pack_result(const ResultRecord& record, std::uint8_t* out);
ResultRecord unpack_result(const std::uint8_t* in);

}  // namespace emo::cosim
