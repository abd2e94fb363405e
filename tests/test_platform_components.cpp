// SPDX-License-Identifier: Apache-2.0
// The platform's components that the top only binds, each on its own: the fault injector between
// the link and the FPGA (what reaches the FPGA of a truncated or a flipped write, what the host
// keeps), and the cycle checker (the result records in host memory against the golden model).
#include <gtest/gtest.h>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "core/result_record.hpp"
#include "cosim/cycle_checker.hpp"
#include "cosim/fault_injector.hpp"
#include "golden/emotion_model.hpp"
#include "host/cycle_plan.hpp"
#include "tests/in_child.hpp"
#include "workload/workload_source.hpp"

namespace emo::cosim {
namespace {

constexpr std::uint64_t WindowBase = 0x10000000u, WindowSize = 0x1000000u;
constexpr std::uint64_t TableBase = 0x1000u, TableSize = 0x2000u;
constexpr std::uint64_t OutsideBase = 0x20000000u;

// Writes `bytes` into the window in packets of `packet` bytes (as the link cuts them), then the
// same bytes outside every window; keeps what the far side received, by address.
struct InjectorBench : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<InjectorBench> out{"out"};
  tlm_utils::simple_target_socket<InjectorBench> sink{"sink"};
  FaultInjector injector;
  std::vector<std::uint8_t> sent;
  std::map<std::uint64_t, std::uint8_t> received;
  std::uint64_t packet;

  SC_HAS_PROCESS(InjectorBench);
  InjectorBench(sc_core::sc_module_name name, const FaultInjection& faults, std::uint64_t bytes,
                std::uint64_t packet_bytes)
      : sc_module(name),
        injector("injector", faults, WindowBase, WindowSize, TableBase, TableSize),
        packet(packet_bytes) {
    for (std::uint64_t i = 0; i < bytes; ++i) sent.push_back(static_cast<std::uint8_t>(i * 7 + 3));
    out.bind(injector.from_link);
    injector.to_fpga.bind(sink);
    sink.register_b_transport(this, &InjectorBench::take);
    SC_THREAD(send);
  }

  void write(std::uint64_t base) {
    for (std::uint64_t offset = 0; offset < sent.size(); offset += packet) {
      tlm::tlm_generic_payload p;
      const auto n =
          static_cast<unsigned int>(std::min<std::uint64_t>(packet, sent.size() - offset));
      p.set_command(tlm::TLM_WRITE_COMMAND);
      p.set_address(base + offset);
      p.set_data_ptr(sent.data() + offset);
      p.set_data_length(n);
      p.set_streaming_width(n);
      sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
      out->b_transport(p, delay);
      if (p.get_response_status() != tlm::TLM_OK_RESPONSE) SC_REPORT_ERROR("bench", "not OK");
    }
  }
  void send() {
    write(WindowBase);
    write(OutsideBase);
  }
  void take(tlm::tlm_generic_payload& p, sc_core::sc_time&) {
    for (unsigned i = 0; i < p.get_data_length(); ++i)
      received[p.get_address() + i] = p.get_data_ptr()[i];
    p.set_response_status(tlm::TLM_OK_RESPONSE);
  }
};

// What the FPGA saw, as text: how many window bytes arrived, which differed from what was sent,
// whether the host's buffer is unchanged, and whether the bytes outside arrived intact.
std::string injector_run(const FaultInjection& faults, std::uint64_t bytes, std::uint64_t packet) {
  return test::in_child([&] {
    InjectorBench bench("bench", faults, bytes, packet);
    const std::vector<std::uint8_t> original = bench.sent;
    sc_core::sc_start();
    std::uint64_t in_window = 0, outside_intact = 0;
    std::ostringstream differ;
    for (const auto& [address, byte] : bench.received) {
      if (address >= OutsideBase) {
        outside_intact += byte == original[address - OutsideBase];
        continue;
      }
      ++in_window;
      if (byte != original[address - WindowBase])
        differ << (address - WindowBase) << ":" << int(byte ^ original[address - WindowBase])
               << " ";
    }
    std::ostringstream o;
    o << "window=" << in_window << "\ndiffer=" << differ.str()
      << "\nhost_kept=" << (bench.sent == original) << "\noutside=" << outside_intact << "\n";
    return o.str();
  });
}

using test::parse_summary;

constexpr std::uint64_t Bytes = 10000, Packet = 256;

TEST(FaultInjector, ForwardsEveryByteUntouchedWithoutAFault) {
  auto s = parse_summary(injector_run({}, Bytes, Packet));
  EXPECT_EQ(s["window"], std::to_string(Bytes));
  EXPECT_EQ(s["differ"], "");
  EXPECT_EQ(s["outside"], std::to_string(Bytes));
}

TEST(FaultInjector, TruncationDeliversExactlyTheFirstBytesOfTheWindowAcrossPackets) {
  // 1000 is inside the fourth packet: the packet is cut, the later ones are lost.
  for (std::uint64_t keep : {std::uint64_t{0}, std::uint64_t{1000}, Bytes - 1}) {
    FaultInjection f;
    f.keep_stream_bytes = keep;
    auto s = parse_summary(injector_run(f, Bytes, Packet));
    EXPECT_EQ(s["window"], std::to_string(keep)) << keep;
    EXPECT_EQ(s["differ"], "") << keep;
    EXPECT_EQ(s["host_kept"], "1") << keep;
    EXPECT_EQ(s["outside"], std::to_string(Bytes)) << "bytes outside the window are not touched";
  }
}

TEST(FaultInjector, FlipChangesBitZeroOfOneByteCountedAcrossPacketsAndNotTheHostsCopy) {
  for (std::uint64_t offset : {std::uint64_t{0}, Packet - 1, Packet, std::uint64_t{7777}}) {
    FaultInjection f;
    f.flip_stream_byte = offset;
    auto s = parse_summary(injector_run(f, Bytes, Packet));
    EXPECT_EQ(s["window"], std::to_string(Bytes));
    EXPECT_EQ(s["differ"], std::to_string(offset) + ":1 ") << offset;
    EXPECT_EQ(s["host_kept"], "1");
    EXPECT_EQ(s["outside"], std::to_string(Bytes));
  }
}

TEST(FaultInjector, TableFaultsApplyToTheTableRegionOnly) {
  FaultInjection f;
  f.flip_table_byte = 5;
  f.keep_table_bytes = 10;
  auto s = parse_summary(injector_run(f, Bytes, Packet));
  EXPECT_EQ(s["window"], std::to_string(Bytes)) << "the stream window is not the table's";
  EXPECT_EQ(s["differ"], "");
}

// Writes result records into host memory at time 0, then stops.
struct MemoryBench : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<MemoryBench> out{"out"};
  HostMemory memory{"memory", 0};
  std::vector<std::uint8_t> records;

  SC_HAS_PROCESS(MemoryBench);
  explicit MemoryBench(sc_core::sc_module_name name, std::vector<std::uint8_t> bytes)
      : sc_module(name), records(std::move(bytes)) {
    out.bind(memory.port);
    memory.expect(records.size());
    SC_THREAD(send);
  }
  void send() {
    tlm::tlm_generic_payload p;
    p.set_command(tlm::TLM_WRITE_COMMAND);
    p.set_address(0);
    p.set_data_ptr(records.data());
    p.set_data_length(static_cast<unsigned int>(records.size()));
    p.set_streaming_width(static_cast<unsigned int>(records.size()));
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    out->b_transport(p, delay);
  }
};

AttentionCycle committed_cycle() {
  return workload::load_workload(
             workload::WorkloadRequest::from_trace(
                 EMO_SOURCE_DIR "/workload/traces/agent_simple_stressed_0.1.bin", false))
      .cycles.front();
}

// The records a correct processor would send (in input order; the checker does not rely on the
// order), with `corrupt` emotions' es off by one ulp and `drop` records left out at the end.
std::vector<std::uint8_t> records_for(const AttentionCycle& cycle, const host::CyclePlan& plan,
                                      const std::vector<std::size_t>& corrupt, std::size_t drop) {
  const std::vector<std::uint32_t> golden = golden::golden_results(cycle);
  std::vector<std::uint8_t> bytes(ResultRecordBytes * (cycle.emotion_count() - drop));
  for (std::size_t e = 0; e + drop < cycle.emotion_count(); ++e) {
    ResultRecord r;
    r.tag = static_cast<std::uint16_t>(e);
    r.replica = static_cast<std::uint8_t>(plan.schedule.replica_of(e));
    r.es = golden[e];
    for (std::size_t c : corrupt) r.es ^= c == e ? 1u : 0u;
    pack_result(r, bytes.data() + e * ResultRecordBytes);
  }
  return bytes;
}

std::string checker_run(const std::vector<std::size_t>& corrupt, std::size_t drop) {
  return test::in_child([&] {
    const AttentionCycle cycle = committed_cycle();
    constexpr int Replicas = 2;
    CycleRecord record{0, host::plan_cycle(cycle, Replicas, 0), {}, {}, {}, 0, {}, {}, 0, {}};
    MemoryBench bench("bench", records_for(cycle, record.plan, corrupt, drop));
    sc_core::sc_start();
    CycleChecker checker(bench.memory, Replicas, 0, 0, sc_core::sc_time(1, sc_core::SC_NS), 3);
    ProcessorStats stats;
    stats.slots_used = cycle.contribution_count();
    checker.close_cycle(cycle, record, stats);
    const CycleReport& r = checker.reports().at(0);
    const std::vector<std::uint32_t> golden = golden::golden_results(cycle);
    std::size_t results_equal = 0;
    for (std::size_t e = 0; e < golden.size(); ++e) results_equal += r.results.at(e) == golden[e];
    std::ostringstream o;
    o << "emotions=" << cycle.emotion_count() << "\nmatched=" << r.matched
      << "\nmismatched=" << r.mismatched << "\nmissing=" << r.missing
      << "\nunexpected=" << r.unexpected << "\nresults_equal=" << results_equal
      << "\nslots=" << checker.slots_closed() << "\ncontributions=" << cycle.contribution_count()
      << "\n";
    return o.str();
  });
}

TEST(CycleChecker, MatchesEveryRecordOfACorrectProcessor) {
  auto s = parse_summary(checker_run({}, 0));
  ASSERT_TRUE(s.count("emotions")) << s["exception"];
  EXPECT_EQ(s["matched"], s["emotions"]);
  EXPECT_EQ(s["mismatched"], "0");
  EXPECT_EQ(s["missing"], "0");
  EXPECT_EQ(s["results_equal"], s["emotions"]);
  EXPECT_EQ(s["slots"], s["contributions"]);
}

TEST(CycleChecker, CountsAWrongBitAsAMismatchAndALostRecordAsMissing) {
  auto s = parse_summary(checker_run({3, 10}, 2));
  ASSERT_TRUE(s.count("emotions")) << s["exception"];
  const int emotions = std::stoi(s["emotions"]);
  EXPECT_EQ(s["mismatched"], "2");
  EXPECT_EQ(s["missing"], "2");
  EXPECT_EQ(std::stoi(s["matched"]), emotions - 4);
  EXPECT_EQ(std::stoi(s["results_equal"]), emotions - 4);
}

}  // namespace
}  // namespace emo::cosim

// libsystemc wants an sc_main; the tests run under GoogleTest's main instead.
int sc_main(int, char**) { return 0; }
