// SPDX-License-Identifier: Apache-2.0
// The FPGA's side of the link stream: the stream engine's parser of the CC's stream (its layout is
// core/link_stream_layout.hpp; the CC packs it in host/link_stream).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/beat.hpp"
#include "core/link_stream_layout.hpp"
#include "core/result_record.hpp"

namespace emo::cosim {

// A beat as the parser hands it on, with the stream bytes that carried it (a block's flags count
// towards its first beat), which is what leaves the receive buffer when FIFO-in takes it.
struct ParsedBeat {
  Beat beat;
  std::size_t bytes = 0;
};

// Parses a stream as its bytes arrive, in any split, rebuilding each slot's valid and first
// flags and its tag from the queue table. Either form (the header's version says which); a
// compact slot's index must be below the loaded table's entries. Errors are sticky and say what
// is wrong.
class StreamParser {
 public:
  enum class Error { None, Magic, Version, Replicas, Framing, Overrun, Index };

  // `max_replicas`: the processor's replica count; a stream packed for more is refused.
  explicit StreamParser(int max_replicas);

  // Consumes bytes; complete beats are appended to `beats`. Returns false once an error is found.
  bool feed(const std::uint8_t* data, std::size_t size, std::vector<ParsedBeat>& beats);
  // The entries of the parameter table a compact stream may name (0 until a table is loaded).
  void set_table_entries(std::uint32_t entries) { table_entries_ = entries; }

  // Set once the header and the queue table have been read.
  const std::optional<StreamHeader>& header() const { return header_; }
  std::uint64_t beats_parsed() const { return beats_parsed_; }
  std::uint64_t bytes_consumed() const { return bytes_; }
  Error error() const { return error_; }
  const std::string& error_text() const { return error_text_; }

 private:
  enum class Part { Header, Queues, Flags, Beat, Done };
  struct QueueState {
    std::uint32_t remaining = 0;
    std::uint16_t tag = 0;
    std::uint8_t run = 0;  // contributions of the open emotion so far; 0 between emotions
  };
  bool fail(Error e, std::string text);
  std::size_t part_bytes() const;  // the size of the part being read
  bool finish_part(std::vector<ParsedBeat>& beats);
  bool read_header();
  bool read_queue_table();
  bool read_beat(std::vector<ParsedBeat>& beats);
  int valid_slots(std::uint64_t beat) const;

  int max_replicas_;
  int replicas_ = 0;
  std::uint32_t beats_ = 0, sequence_ = 0;
  StreamForm form_ = StreamForm::Paper;
  std::uint32_t table_entries_ = 0;
  std::optional<StreamHeader> header_;
  std::vector<QueueState> queues_;
  Part part_ = Part::Header;
  std::vector<std::uint8_t> partial_;
  std::vector<std::uint8_t> flags_;     // the current block's last flags
  std::size_t flag_bytes_pending_ = 0;  // counted towards the block's first beat
  std::uint64_t beats_parsed_ = 0;
  std::uint64_t bytes_ = 0;
  Error error_ = Error::None;
  std::string error_text_;
};

}  // namespace emo::cosim
