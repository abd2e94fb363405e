// SPDX-License-Identifier: Apache-2.0
// The trace formats: binary and CSV round trips bit for bit, streaming in chunks, the results CSV
// and its digest, atomic writes, and one test per kind of bad input, each checking that the
// message names the file and the record.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/digest.hpp"
#include "golden/fp_bits.hpp"
#include "tests/trace_test_files.hpp"
#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"
#include "workload/trace/number_text.hpp"

namespace emo {
namespace {

using test::file_exists;
using test::read_file;
using test::scratch_path;
using test::TraceBytes;
using test::write_file;

// A cycle with every emotion size and values that stress exact text round trips.
AttentionCycle sample_cycle(std::size_t emotions) {
  AttentionCycle cycle;
  std::uint32_t bits = 0x3f123456u;
  for (std::size_t e = 0; e < emotions; ++e) {
    std::vector<Contribution> cs;
    for (std::size_t i = 0; i <= e % 6; ++i) {
      bits = bits * 1664525u + 1013904223u;
      Contribution c;
      c.a = (bits & 0x807FFFFFu) | 0x3E000000u;       // normal values around 0.1-0.5
      c.x0 = e % 7 == 0 ? 0x00000001u : 0x3f000000u;  // smallest subnormal
      c.dx = 0x40400000u;
      c.y0 = e % 5 == 0 ? 0x80000000u : 0xbf800000u;  // -0.0
      c.dy = 0x3f000000u;
      c.w = 0x3e99999au;
      cs.push_back(c);
    }
    cycle.add_emotion(1000 + 3 * e, cs);
  }
  return cycle;
}

workload::TraceHeader sample_header() {
  workload::TraceHeader h;
  h.scenario = "normal/normal/1.0";
  h.seed = 12345;
  h.attention_cycle_s = 0.235;
  h.budget_s = 1.0 / 17.0;
  h.epsilon_low = 0.1;
  h.epsilon_high = 0.25;
  h.target_contributions = 1000000;
  h.character = {workload::CharacterEntry{"importance", 1, 2, 3, 4, 5},
                 workload::CharacterEntry{"urgency", 6, 7, 8, 9, 10}};
  return h;
}

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const workload::TraceError& e) {
    return e.what();
  }
  return "(no TraceError)";
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(TraceBinary, RoundTripIsBitExactWithHeader) {
  const std::string path = scratch_path("roundtrip.bin");
  const std::vector<AttentionCycle> cycles = {sample_cycle(10000), sample_cycle(1),
                                              AttentionCycle{}};
  workload::write_binary_trace(path, sample_header(), cycles);
  workload::TraceHeader header;
  const std::vector<AttentionCycle> back = workload::read_binary_trace(path, &header);
  workload::TraceHeader expected = sample_header();
  expected.cycle_count = 3;
  EXPECT_EQ(header, expected);
  ASSERT_EQ(back.size(), cycles.size());
  for (std::size_t k = 0; k < cycles.size(); ++k)
    EXPECT_TRUE(back[k] == cycles[k]) << "cycle " << k;
  std::remove(path.c_str());
}

TEST(TraceBinary, StreamsInChunksOfAtMost4096Emotions) {
  const std::string path = scratch_path("chunks.bin");
  const AttentionCycle cycle = sample_cycle(10000);
  workload::write_binary_trace(path, sample_header(), {cycle});
  workload::BinaryTraceReader reader(path);
  workload::CycleInfo info;
  ASSERT_TRUE(reader.next_cycle(info));
  EXPECT_EQ(info.emotion_count, 10000u);
  EXPECT_EQ(info.contribution_count, cycle.contribution_count());
  AttentionCycle chunk, gathered;
  std::vector<std::size_t> sizes;
  while (reader.next_chunk(chunk)) {
    sizes.push_back(chunk.emotion_count());
    gathered.append(chunk);
  }
  EXPECT_EQ(sizes, (std::vector<std::size_t>{4096, 4096, 1808}));
  EXPECT_TRUE(gathered == cycle);
  EXPECT_FALSE(reader.next_cycle(info));
  std::remove(path.c_str());
}

TEST(TraceBinary, SameInputSameBytes) {
  const std::string a = scratch_path("same_a.bin"), b = scratch_path("same_b.bin");
  workload::write_binary_trace(a, sample_header(), {sample_cycle(300)});
  workload::write_binary_trace(b, sample_header(), {sample_cycle(300)});
  EXPECT_EQ(read_file(a), read_file(b));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(TraceCsv, RoundTripIsBitExact) {
  const std::string path = scratch_path("roundtrip.csv");
  const AttentionCycle cycle = sample_cycle(600);
  workload::write_csv_trace(path, cycle);
  EXPECT_EQ(read_file(path).substr(0, 24), "emotion,a,x0,dx,y0,dy,w\n");
  EXPECT_TRUE(workload::read_csv_trace(path) == cycle);
  std::remove(path.c_str());
}

TEST(TraceCsv, ParsesDecimalAndHexFloatsExactly) {
  const std::string path = scratch_path("numbers.csv");
  write_file(path,
             "emotion,a,x0,dx,y0,dy,w\r\n"
             "7,0x1.8p-1,0.1,-0,1e-45,0x1.fffffep+127,3.4028235e38\r\n"
             "7,0x1p-149,0.30000001192092896,+2,-1.5,1E2,0.5\n"
             "0,1,2,3,4,5,6\n\n");
  const AttentionCycle c = workload::read_csv_trace(path);
  ASSERT_EQ(c.emotion_count(), 2u);
  EXPECT_EQ(c.emotion_id(0), 7u);
  ASSERT_EQ(c.contribution_count(0), 2u);
  const Contribution& r0 = c.contributions_of(0)[0];
  EXPECT_EQ(r0.a, 0x3f400000u);   // 0.75
  EXPECT_EQ(r0.x0, 0x3dcccccdu);  // 0.1 correctly rounded
  EXPECT_EQ(r0.dx, 0x80000000u);  // -0
  EXPECT_EQ(r0.y0, 0x00000001u);  // 1e-45 rounds to the smallest subnormal
  EXPECT_EQ(r0.dy, 0x7f7fffffu);
  EXPECT_EQ(r0.w, 0x7f7fffffu);
  const Contribution& r1 = c.contributions_of(0)[1];
  EXPECT_EQ(r1.a, 0x00000001u);
  EXPECT_EQ(r1.x0, 0x3e99999au);
  EXPECT_EQ(r1.dx, 0x40000000u);
  EXPECT_EQ(r1.dy, 0x42c80000u);
  std::remove(path.c_str());
}

TEST(TraceResults, CsvRoundTripAndLowercaseHex) {
  const std::string path = scratch_path("results.csv");
  const std::vector<std::uint64_t> ids = {5, 6, 9};
  const std::vector<std::uint32_t> es = {0x3f000000u, 0xBEEF0001u, 0x00000001u};
  workload::write_results_csv(path, ids, es);
  const std::string text = read_file(path);
  EXPECT_EQ(text.substr(0, 18), "emotion,es,es_hex\n");
  EXPECT_NE(text.find(",beef0001\n"), std::string::npos) << text;
  const std::vector<workload::EmotionResult> back = workload::read_results_csv(path);
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].emotion, ids[i]);
    EXPECT_EQ(back[i].es, es[i]);
  }
  write_file(path, "emotion,es,es_hex\n1,0.5,3f000001\n");
  const std::string message = error_of([&] { workload::read_results_csv(path); });
  EXPECT_NE(message.find(path + ": line 2:"), std::string::npos) << message;
  EXPECT_NE(message.find("disagree"), std::string::npos) << message;
  std::remove(path.c_str());
}

TEST(TraceResults, DigestIsFnv1a64OfLittleEndianResults) {
  // Independent reference: FNV-1a 64 over the bytes 00 00 00 3f  01 00 80 bf.
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char byte : {0x00, 0x00, 0x00, 0x3f, 0x01, 0x00, 0x80, 0xbf}) {
    h ^= byte;
    h *= 0x100000001b3ull;
  }
  ResultsDigest d;
  d.add(std::vector<std::uint32_t>{0x3f000000u, 0xbf800001u});
  EXPECT_EQ(d.value(), h);
  EXPECT_EQ(ResultsDigest{}.value(), 0xcbf29ce484222325ull);
}

TEST(TraceWriter, NothingAppearsUntilFinishedAndNoTemporaryIsLeft) {
  const std::string path = scratch_path("atomic.bin");
  std::remove(path.c_str());
  {
    workload::BinaryTraceWriter writer(path, sample_header());
    writer.write_cycle(sample_cycle(10));
    EXPECT_FALSE(file_exists(path));
  }  // destroyed without finish(): as if the program had failed
  EXPECT_FALSE(file_exists(path));
  EXPECT_FALSE(file_exists(path + "." + std::to_string(::getpid()) + ".tmp"));
  // An existing trace stays whole until the new one is complete.
  workload::write_binary_trace(path, sample_header(), {sample_cycle(3)});
  const std::string before = read_file(path);
  {
    workload::BinaryTraceWriter writer(path, sample_header());
    writer.write_cycle(sample_cycle(50));
    EXPECT_EQ(read_file(path), before);
    writer.finish();
  }
  EXPECT_NE(read_file(path), before);
  EXPECT_EQ(workload::read_binary_trace(path).at(0).emotion_count(), 50u);
  std::remove(path.c_str());
}

TEST(TraceWriter, RefusesEmotionsWithoutOneToSixContributions) {
  const std::string path = scratch_path("refuse.bin");
  workload::BinaryTraceWriter writer(path, sample_header());
  AttentionCycle seven;
  seven.add_emotion(1, std::vector<Contribution>(7));
  EXPECT_THROW(writer.write_cycle(seven), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Bad binary traces: one per failure kind; each message names the file and the record.

class BadBinaryTrace : public ::testing::Test {
 protected:
  void SetUp() override { path_ = scratch_path("bad.bin"); }
  void TearDown() override { std::remove(path_.c_str()); }
  // Reads the whole trace and returns the TraceError message.
  std::string read_error(const TraceBytes& bytes, workload::ReadOptions options = {}) {
    write_file(path_, const_cast<TraceBytes&>(bytes).bytes());
    return error_of([&] { workload::read_binary_trace(path_, nullptr, options); });
  }
  void expect(const std::string& message, const std::string& record, const std::string& what) {
    EXPECT_EQ(message.rfind(path_ + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(": " + record), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
  std::string path_;
};

TEST_F(BadBinaryTrace, ValidBuilderFileReads) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 3, 6);
  b.chunk({1, 2, 3});
  write_file(path_, b.bytes());
  workload::TraceHeader h;
  const auto cycles = workload::read_binary_trace(path_, &h);
  ASSERT_EQ(cycles.size(), 1u);
  EXPECT_EQ(cycles[0].contribution_count(), 6u);
  EXPECT_EQ(h.scenario, "complex/relaxed/2.0");
  EXPECT_EQ(h.seed, 42u);
}

TEST_F(BadBinaryTrace, WrongMagic) {
  TraceBytes b;
  b.header(0, 1, "EMOTRACX");
  expect(read_error(b), "header", "magic is 'EMOTRACX'");
}

TEST_F(BadBinaryTrace, WrongVersion) {
  TraceBytes b;
  b.header(0, 2);
  expect(read_error(b), "header", "unsupported format version 2");
}

TEST_F(BadBinaryTrace, HeaderChecksumMismatch) {
  TraceBytes b;
  b.header(0);
  b.bytes()[30] ^= 0x01;  // a bit of the seed
  expect(read_error(b), "header", "checksum mismatch");
}

TEST_F(BadBinaryTrace, TruncatedHeader) {
  TraceBytes b;
  b.header(0);
  b.bytes().resize(40);
  expect(read_error(b), "header", "truncated");
}

TEST_F(BadBinaryTrace, TruncatedInsideAChunk) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 3, 6);
  b.chunk({1, 2, 3});
  b.bytes().resize(b.size() - 30);
  expect(read_error(b), "cycle 0, chunk 0", "truncated");
}

TEST_F(BadBinaryTrace, MissingCycle) {
  TraceBytes b;
  b.header(2);
  b.cycle(0, 1, 1);
  b.chunk({1});
  expect(read_error(b), "cycle 1", "the header says 2 cycles, the file ends after 1");
}

TEST_F(BadBinaryTrace, DataAfterTheLastCycle) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 1, 1);
  b.chunk({1});
  b.text("junk");
  expect(read_error(b), "end of file", "data after the last cycle");
}

TEST_F(BadBinaryTrace, ChunkChecksumMismatch) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 2, 3);
  b.chunk({1, 2}, -1, 0x10);
  expect(read_error(b), "cycle 0, chunk 0", "checksum mismatch");
}

TEST_F(BadBinaryTrace, CorruptedContributionIsCaughtByTheChunkChecksum) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 2, 3);
  b.chunk({1, 2});
  b.bytes()[b.size() - 10] ^= 0x40;
  expect(read_error(b), "cycle 0, chunk 0", "checksum mismatch");
}

TEST_F(BadBinaryTrace, CycleHeaderChecksumMismatch) {
  TraceBytes b;
  b.header(1);
  const std::size_t at = b.size();
  b.cycle(0, 1, 1);
  b.bytes()[at + 8] ^= 0x02;
  expect(read_error(b), "cycle 0", "checksum mismatch");
}

TEST_F(BadBinaryTrace, EmotionWithZeroContributions) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 3, 6);
  b.chunk({3, 0, 3}, -1, 0, 500);
  expect(read_error(b), "cycle 0, chunk 0, emotion 1 (id 501)", "0 contributions (1 to 6 allowed)");
}

TEST_F(BadBinaryTrace, EmotionWithSevenContributions) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 2, 8);
  b.chunk({1, 7});
  expect(read_error(b), "cycle 0, chunk 0, emotion 1 (id 1)", "7 contributions (1 to 6 allowed)");
}

TEST_F(BadBinaryTrace, CycleCountsDisagreeWithChunks) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 2, 5);  // says 5 contributions, the chunk holds 3
  b.chunk({1, 2});
  expect(read_error(b), "cycle 0",
         "counts disagree: the cycle header says 5 contributions, its chunks hold 3");
}

TEST_F(BadBinaryTrace, CycleEmotionCountTooSmallForItsChunks) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 1, 3);
  b.chunk({1, 2});
  expect(read_error(b), "cycle 0, chunk 0", "counts disagree");
}

TEST_F(BadBinaryTrace, ChunkCountsDisagreeWithRecords) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 2, 4);
  b.chunk({1, 2}, 2);  // the chunk header claims 2 contributions, the records hold 3
  expect(read_error(b), "cycle 0, chunk 0",
         "counts disagree: the chunk header says 2 contributions, its records hold more");
  TraceBytes c;
  c.header(1);
  c.cycle(0, 2, 4);
  c.chunk({1, 2}, 4);  // claims 4, holds 3, and another chunk's bytes follow
  c.cycle(1, 1, 1);
  expect(read_error(c), "cycle 0, chunk 0",
         "counts disagree: the chunk header says 4 contributions, its records hold 3");
}

TEST_F(BadBinaryTrace, NonFiniteRefusedUnlessAllowed) {
  TraceBytes b;
  b.header(1);
  b.cycle(0, 1, 2);
  b.chunk({2}, -1, 0, 9, 0x7f800000u);  // a = +inf
  expect(read_error(b), "cycle 0, chunk 0, emotion 0 (id 9), contribution 0", "non-finite a = inf");
  write_file(path_, b.bytes());
  const auto cycles = workload::read_binary_trace(path_, nullptr, workload::ReadOptions{true});
  EXPECT_EQ(cycles.at(0).contributions_of(0)[0].a, 0x7f800000u);
}

TEST_F(BadBinaryTrace, EmptyFileAndMissingFile) {
  TraceBytes empty;
  expect(read_error(empty), "header", "truncated");
  const std::string missing = scratch_path("does_not_exist.bin");
  const std::string message = error_of([&] { workload::BinaryTraceReader r(missing); });
  EXPECT_EQ(message, missing + ": file: cannot open for reading");
}

// ---------------------------------------------------------------------------------------------
// Bad CSV traces

class BadCsvTrace : public ::testing::Test {
 protected:
  void SetUp() override { path_ = scratch_path("bad.csv"); }
  void TearDown() override { std::remove(path_.c_str()); }
  std::string read_error(const std::string& text, workload::ReadOptions options = {}) {
    write_file(path_, text);
    return error_of([&] { workload::read_csv_trace(path_, options); });
  }
  void expect(const std::string& message, int line, const std::string& what) {
    EXPECT_EQ(message.rfind(path_ + ": line " + std::to_string(line) + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  std::string path_;
  const std::string header_ = "emotion,a,x0,dx,y0,dy,w\n";
  const std::string row_ = ",0.5,0.5,3,-1,0.5,0.3\n";
};

TEST_F(BadCsvTrace, EmptyFile) { expect(read_error(""), 1, "empty file"); }

TEST_F(BadCsvTrace, WrongHeader) {
  expect(read_error("emotion,a,x0,dx,y0,dy\n1,2,3,4,5,6\n"), 1, "header must be");
}

TEST_F(BadCsvTrace, WrongFieldCount) {
  expect(read_error(header_ + "1" + row_ + "2,0.5,0.5,3,-1,0.5\n"), 3, "6 fields, expected 7");
}

TEST_F(BadCsvTrace, UnparsableNumber) {
  expect(read_error(header_ + "1,0.5,0.5,3,-1,zero,0.3\n"), 2, "field dy: 'zero' is not a number");
}

TEST_F(BadCsvTrace, TrailingGarbageInANumber) {
  expect(read_error(header_ + "1,0.5,0.5,3,-1,0.5,0.3x\n"), 2, "field w: '0.3x' is not a number");
}

TEST_F(BadCsvTrace, OverflowingNumber) {
  expect(read_error(header_ + "1,1e39,0.5,3,-1,0.5,0.3\n"), 2,
         "field a: '1e39' overflows binary32");
}

TEST_F(BadCsvTrace, NegativeOrNonIntegerEmotionId) {
  expect(read_error(header_ + "-1" + row_), 2, "emotion id '-1' is not a non-negative integer");
  expect(read_error(header_ + "1.5" + row_), 2, "not a non-negative integer");
}

TEST_F(BadCsvTrace, SevenContributions) {
  std::string text = header_;
  for (int i = 0; i < 7; ++i) text += "4" + row_;
  expect(read_error(text), 8, "emotion 4 has more than 6 contributions");
}

TEST_F(BadCsvTrace, RowsOfAnEmotionNotConsecutive) {
  expect(read_error(header_ + "1" + row_ + "2" + row_ + "1" + row_), 4,
         "emotion 1 reappears after other emotions");
}

TEST_F(BadCsvTrace, NonFiniteRefusedUnlessAllowed) {
  const std::string text = header_ + "1,0.5,inf,3,-1,0.5,0.3\n2,nan,0.5,3,-1,0.5,0.3\n";
  expect(read_error(text), 2, "field x0: non-finite value 'inf'");
  write_file(path_, text);
  const AttentionCycle c = workload::read_csv_trace(path_, workload::ReadOptions{true});
  EXPECT_EQ(c.contributions_of(0)[0].x0, 0x7f800000u);
  EXPECT_TRUE(golden::is_nan_bits(c.contributions_of(1)[0].a));
}

TEST_F(BadCsvTrace, BlankLineBetweenRows) {
  expect(read_error(header_ + "1" + row_ + "\n" + "2" + row_), 4, "row after a blank line");
}

TEST_F(BadCsvTrace, StreamedReaderReportsTheSameLine) {
  write_file(path_, header_ + "1" + row_ + "1" + row_ + "2,0.5,0.5,3,-1,0.5,oops\n");
  workload::CsvTraceReader reader(path_);
  std::uint64_t id;
  std::vector<Contribution> cs;
  // The bad row is read ahead while finishing emotion 1.
  const std::string message = error_of([&] {
    while (reader.next_emotion(id, cs)) {}
  });
  expect(message, 4, "field w");
}

// In-memory input (what the fuzz target uses) names the stream as given.
TEST(TraceReaders, InMemoryInputUsesTheGivenName) {
  auto input = std::make_unique<std::istringstream>("emotion,a,x0,dx,y0,dy,w\n1,a,2,3,4,5,6\n");
  const std::string message = error_of([&] {
    workload::CsvTraceReader reader(std::move(input), "memory.csv");
    std::uint64_t id;
    std::vector<Contribution> cs;
    reader.next_emotion(id, cs);
  });
  EXPECT_EQ(message.rfind("memory.csv: line 2: field a:", 0), 0u) << message;
}

}  // namespace
}  // namespace emo
