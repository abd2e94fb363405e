// SPDX-License-Identifier: Apache-2.0
// The link stream: what the CC packs (host/link_stream) parses back on the FPGA's side
// (cosim/stream_format) into exactly the beats the scheduler emits unpacked, in any split of its
// bytes; its size; chunked packing; and every framing error the stream engine must catch.
#include <gtest/gtest.h>

#include <cstring>
#include <numeric>

#include "cosim/stream_format.hpp"
#include "host/link_stream.hpp"
#include "host/stream_scheduler.hpp"
#include "tests/test_seed.hpp"
#include "workload/agent/random.hpp"

namespace emo {
namespace {

using cosim::ParsedBeat;
using cosim::StreamParser;

// Emotions of `min_n` to `max_n` contributions with random bit patterns (the stream carries bits,
// not numbers).
AttentionCycle random_cycle(std::size_t emotions, std::uint64_t seed, std::size_t min_n = 1,
                            std::size_t max_n = 6) {
  workload::SeededRandom random(seed);
  AttentionCycle cycle;
  std::vector<Contribution> cs;
  for (std::size_t e = 0; e < emotions; ++e) {
    cs.assign(min_n + random.below(max_n - min_n + 1), Contribution{});
    for (Contribution& c : cs) {
      c = {static_cast<std::uint32_t>(random.next()), static_cast<std::uint32_t>(random.next()),
           static_cast<std::uint32_t>(random.next()), static_cast<std::uint32_t>(random.next()),
           static_cast<std::uint32_t>(random.next()), static_cast<std::uint32_t>(random.next())};
    }
    cycle.add_emotion(e, cs);
  }
  return cycle;
}

// Feeds the stream in pieces of random size (1 byte to 3 KB).
std::vector<ParsedBeat> parse_in_pieces(const std::vector<std::uint8_t>& stream, std::uint64_t seed,
                                        StreamParser& parser) {
  workload::SeededRandom random(seed);
  std::vector<ParsedBeat> beats;
  for (std::size_t at = 0; at < stream.size();) {
    const std::size_t n = std::min<std::size_t>(stream.size() - at, 1 + random.below(3000));
    if (!parser.feed(stream.data() + at, n, beats)) break;
    at += n;
  }
  return beats;
}

void expect_same_beats(const std::vector<Beat>& expected, const std::vector<ParsedBeat>& parsed,
                       int replicas) {
  ASSERT_EQ(parsed.size(), expected.size());
  for (std::size_t b = 0; b < expected.size(); ++b) {
    for (int r = 0; r < MaxReplicas; ++r) {
      const Slot& e = expected[b].slots[r];
      const Slot& p = parsed[b].beat.slots[r];
      ASSERT_EQ(p.valid, e.valid && r < replicas) << "beat " << b << " slot " << r;
      if (!e.valid) continue;
      ASSERT_EQ(p.first, e.first) << "beat " << b << " slot " << r;
      ASSERT_EQ(p.last, e.last) << "beat " << b << " slot " << r;
      ASSERT_EQ(p.tag, e.tag) << "beat " << b << " slot " << r;
      ASSERT_EQ(0, std::memcmp(&p.c, &e.c, sizeof p.c)) << "beat " << b << " slot " << r;
    }
  }
}

TEST(LinkStream, ParsesBackToTheSchedulersBeatsInAnySplitForEveryReplicaCount) {
  const std::uint64_t seed = test::test_seed("link stream round trip");
  const AttentionCycle cycle = random_cycle(3000, seed);
  for (int r : {1, 2, 3, 4, 5, 7, 8, 13, 16}) {
    SCOPED_TRACE("R=" + std::to_string(r));
    const host::Schedule schedule = host::make_schedule(cycle, r);
    const std::vector<std::uint8_t> stream = host::pack_stream(cycle, schedule, 42);
    StreamParser parser(MaxReplicas);
    const std::vector<ParsedBeat> parsed = parse_in_pieces(stream, seed + r, parser);
    ASSERT_EQ(parser.error(), StreamParser::Error::None) << parser.error_text();
    ASSERT_TRUE(parser.header());
    EXPECT_EQ(parser.header()->sequence, 42u);
    EXPECT_EQ(parser.header()->replicas, r);
    EXPECT_EQ(parser.header()->beats, schedule.beat_count());
    EXPECT_EQ(parser.bytes_consumed(), stream.size());
    expect_same_beats(host::emit_all_beats(cycle, schedule), parsed, r);
    // Every byte after the prefix is some beat's.
    const std::size_t beat_bytes =
        std::accumulate(parsed.begin(), parsed.end(), std::size_t{0},
                        [](std::size_t s, const ParsedBeat& b) { return s + b.bytes; });
    EXPECT_EQ(stream_prefix_bytes(r) + beat_bytes, stream.size());
  }
}

TEST(LinkStream, TagsWrapAt65536AsTheEmotionIndex) {
  const AttentionCycle cycle =
      random_cycle(70000, test::test_seed("two-contribution emotions"), 1, 2);
  const host::Schedule schedule = host::make_schedule(cycle, 1);
  StreamParser parser(1);
  std::vector<ParsedBeat> parsed;
  const std::vector<std::uint8_t> stream = host::pack_stream(cycle, schedule, 1);
  ASSERT_TRUE(parser.feed(stream.data(), stream.size(), parsed)) << parser.error_text();
  expect_same_beats(host::emit_all_beats(cycle, schedule), parsed, 1);
  // Some emotion above 65535 was seen with its index mod 65536.
  const std::uint64_t b = schedule.last_beat_of(cycle, 69999);
  EXPECT_EQ(parsed.at(b).beat.slots[0].tag, 69999 % 65536);
}

TEST(LinkStream, CostsAtMostOneBitPerSlotOverTheBareContributions) {
  const AttentionCycle cycle = random_cycle(20000, test::test_seed("chunked packing cycle"));
  for (int r : {1, 2, 8, 16}) {
    const host::Schedule schedule = host::make_schedule(cycle, r);
    host::StreamPacker packer(cycle, schedule, 1);
    const std::uint64_t framing = packer.stream_bytes() - stream_prefix_bytes(r) -
                                  ContributionBytes * cycle.contribution_count();
    const std::uint64_t blocks = (schedule.beat_count() + BlockBeats - 1) / BlockBeats;
    EXPECT_LE(framing, schedule.beat_count() * static_cast<std::uint64_t>(r) / 8 + blocks)
        << "R=" << r;
    EXPECT_EQ(packer.stream_bytes(), host::pack_stream(cycle, schedule, 1).size()) << "R=" << r;
  }
}

TEST(LinkStream, ChunkedPackingEqualsPackingAtOnce) {
  const AttentionCycle cycle = random_cycle(2500, test::test_seed("stream cycle"));
  for (int r : {1, 6, 8}) {
    const host::Schedule schedule = host::make_schedule(cycle, r);
    const std::vector<std::uint8_t> whole = host::pack_stream(cycle, schedule, 3);
    host::StreamPacker packer(cycle, schedule, 3);
    std::vector<std::uint8_t> buffer(packer.largest_piece_bytes() + 1000), joined;
    while (std::size_t n = packer.pack(buffer.data(), buffer.size()))
      joined.insert(joined.end(), buffer.begin(), buffer.begin() + n);
    EXPECT_TRUE(packer.done());
    EXPECT_EQ(joined, whole) << "R=" << r;
    host::StreamPacker tiny(cycle, schedule, 3);
    EXPECT_THROW(tiny.pack(buffer.data(), StreamHeaderBytes), std::invalid_argument);
  }
}

// Where beat `beat`'s block starts and the flag bit of its slot r, from a clean parse.
struct FlagAt {
  std::size_t byte;
  int bit;
};

FlagAt flag_of(const std::vector<ParsedBeat>& parsed, int replicas, std::uint64_t beat, int r) {
  std::size_t block_start = stream_prefix_bytes(replicas);
  const std::uint64_t first = beat / BlockBeats * BlockBeats;
  for (std::uint64_t b = 0; b < first; ++b) block_start += parsed[b].bytes;
  const std::size_t slot = static_cast<std::size_t>((beat - first) * replicas + r);
  return {block_start + slot / 8, static_cast<int>(slot % 8)};
}

struct Damaged {
  StreamParser::Error error;
  std::string text;
};

Damaged parse(const std::vector<std::uint8_t>& stream, int max_replicas = MaxReplicas) {
  StreamParser parser(max_replicas);
  std::vector<ParsedBeat> beats;
  EXPECT_FALSE(parser.feed(stream.data(), stream.size(), beats));
  // Errors stick.
  EXPECT_FALSE(parser.feed(stream.data(), 1, beats));
  return {parser.error(), parser.error_text()};
}

// The stream parsed with slot 0's last flag at `beat` cleared (a clean parse found it set).
Damaged parse_without_last_flag(std::vector<std::uint8_t> s, const std::vector<ParsedBeat>& parsed,
                                int replicas, std::uint64_t beat) {
  const FlagAt f = flag_of(parsed, replicas, beat, 0);
  EXPECT_TRUE(s[f.byte] >> f.bit & 1u) << "beat " << beat << " has no last flag to clear";
  s[f.byte] = static_cast<std::uint8_t>(s[f.byte] & ~(1u << f.bit));
  return parse(s);
}

class LinkStreamErrors : public ::testing::Test {
 protected:
  // Every emotion has 6 contributions, so merging two is always too long.
  const AttentionCycle cycle =
      random_cycle(400, test::test_seed("six-contribution emotions"), 6, 6);
  const int replicas = 3;
  const host::Schedule schedule = host::make_schedule(cycle, replicas);
  const std::vector<std::uint8_t> stream = host::pack_stream(cycle, schedule, 7);
  std::vector<ParsedBeat> parsed = [this] {
    StreamParser parser(replicas);
    std::vector<ParsedBeat> beats;
    EXPECT_TRUE(parser.feed(stream.data(), stream.size(), beats)) << parser.error_text();
    return beats;
  }();
};

TEST_F(LinkStreamErrors, HeaderFields) {
  std::vector<std::uint8_t> s = stream;
  s[0] ^= 1;
  EXPECT_EQ(parse(s).error, StreamParser::Error::Magic);
  s = stream;
  s[4] = 1;  // version 1
  const Damaged v = parse(s);
  EXPECT_EQ(v.error, StreamParser::Error::Version);
  EXPECT_NE(v.text.find("version 1"), std::string::npos) << v.text;
  const Damaged r = parse(stream, 2);
  EXPECT_EQ(r.error, StreamParser::Error::Replicas);
  EXPECT_NE(r.text.find("3 slots, processor has 2"), std::string::npos) << r.text;
  s = stream;
  s[12] ^= 1;  // beats
  const Damaged b = parse(s);
  EXPECT_EQ(b.error, StreamParser::Error::Framing);
  EXPECT_NE(b.text.find("queue table"), std::string::npos) << b.text;
}

TEST_F(LinkStreamErrors, LastFlagOnAnEmptySlot) {
  // The final beat belongs to the longest queue alone here; some other slot of it is empty.
  const std::uint64_t beat = schedule.beat_count() - 1;
  int empty = -1;
  for (int r = 0; r < replicas; ++r)
    if (!parsed.at(beat).beat.slots[r].valid) empty = r;
  ASSERT_GE(empty, 0) << "the test cycle needs an empty slot in its last beat";
  std::vector<std::uint8_t> s = stream;
  const FlagAt f = flag_of(parsed, replicas, beat, empty);
  s[f.byte] = static_cast<std::uint8_t>(s[f.byte] | 1u << f.bit);
  const Damaged d = parse(s);
  EXPECT_EQ(d.error, StreamParser::Error::Framing);
  EXPECT_NE(d.text.find("last flag on empty slot " + std::to_string(empty) + " of beat " +
                        std::to_string(beat)),
            std::string::npos)
      << d.text;
}

TEST_F(LinkStreamErrors, AnEmotionOfMoreThanSixContributions) {
  const std::uint64_t beat = schedule.last_beat_of(cycle, 0);  // emotion 0: queue 0's first
  const Damaged d = parse_without_last_flag(stream, parsed, replicas, beat);
  EXPECT_EQ(d.error, StreamParser::Error::Framing);
  // The sixth contribution without a last flag is already one too few: the error names it.
  EXPECT_NE(d.text.find("more than 6 contributions at slot 0 of beat " + std::to_string(beat)),
            std::string::npos)
      << d.text;
}

TEST(LinkStreamQueueEnd, AQueueEndingInsideAnEmotion) {
  // Emotions of 2 contributions: queue 0's final one loses its last flag and the queue ends.
  const AttentionCycle cycle =
      random_cycle(300, test::test_seed("two-contribution emotions"), 2, 2);
  const int replicas = 2;
  const host::Schedule schedule = host::make_schedule(cycle, replicas);
  const std::vector<std::uint8_t> stream = host::pack_stream(cycle, schedule, 1);
  StreamParser clean(replicas);
  std::vector<ParsedBeat> parsed;
  ASSERT_TRUE(clean.feed(stream.data(), stream.size(), parsed)) << clean.error_text();
  const std::uint32_t final_emotion = schedule.queue_first_emotion(1) - 1;
  const std::uint64_t beat = schedule.last_beat_of(cycle, final_emotion);
  const Damaged d = parse_without_last_flag(stream, parsed, replicas, beat);
  EXPECT_EQ(d.error, StreamParser::Error::Framing);
  EXPECT_NE(d.text.find("queue 0 ends inside an emotion at slot 0 of beat " + std::to_string(beat)),
            std::string::npos)
      << d.text;
}

TEST_F(LinkStreamErrors, BytesBeyondTheLastBeat) {
  std::vector<std::uint8_t> s = stream;
  s.push_back(0);
  const Damaged d = parse(s);
  EXPECT_EQ(d.error, StreamParser::Error::Overrun);
}

}  // namespace
}  // namespace emo

// The parameter table of the compact stream: a tuple once, its index stable, no growth past the
// depth; a table indexed at its own size serves only the tuples it holds.
TEST(ParameterTable, HoldsEachTupleOnceAndGrowsOnlyToItsDepth) {
  emo::ParameterTable table;
  const emo::ParameterTuple a{1, 2, 3, 4, 5}, b{1, 2, 3, 4, 6}, c{0x7FC00000u, 0, 0, 0, 0};
  EXPECT_EQ(table.find_or_add(a, 2), 0);
  EXPECT_EQ(table.find_or_add(b, 2), 1);
  EXPECT_EQ(table.find_or_add(a, 2), 0);
  EXPECT_EQ(table.find_or_add(c, 2), std::nullopt);  // new, and the table is at its depth
  EXPECT_EQ(table.size(), 2u);
  EXPECT_EQ(table.index_of(b), 1);
  EXPECT_EQ(table.index_of(c), std::nullopt);

  emo::AttentionCycle cycle;
  const emo::Contribution ca{9, 1, 2, 3, 4, 5}, cb{8, 1, 2, 3, 4, 6},
      cc{7, 0x7FC00000u, 0, 0, 0, 0};
  const emo::Contribution first[] = {ca, cb, ca};
  cycle.add_emotion(0, first, 3);
  const auto served = emo::index_cycle(cycle, table, table.size());
  ASSERT_TRUE(served);
  EXPECT_EQ(*served, (std::vector<std::uint16_t>{0, 1, 0}));
  const emo::Contribution second[] = {cc};
  cycle.add_emotion(1, second, 1);
  emo::ParameterTable kept = table;
  EXPECT_EQ(emo::index_cycle(cycle, kept, kept.size()), std::nullopt);  // it may not grow
  emo::ParameterTable grown = table;
  EXPECT_EQ(emo::index_cycle(cycle, grown, 3), (std::vector<std::uint16_t>{0, 1, 0, 2}));
  EXPECT_EQ(grown.entries().back(), emo::parameters_of(cc));
}
