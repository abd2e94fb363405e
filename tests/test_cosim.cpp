// SPDX-License-Identifier: Apache-2.0
// The SystemC platform end to end: committed traces on the paper's presets with zero
// mismatches, the link's timing against the arithmetic, faults reported rather than hidden, the
// full-size link-bound figures, and emocosim's command line on bad input.
//
// SystemC elaborates one design per process, so every platform run happens in a forked child
// that sends back a summary of its report.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "cosim/link.hpp"
#include "cosim/platform.hpp"
#include "paper/platform_presets.hpp"
#include "paper/scenario.hpp"
#include "tests/in_child.hpp"
#include "tests/report_json.hpp"
#include "tests/shell_command.hpp"
#include "verilated/processor_driver.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/csv_trace.hpp"
#include "workload/workload_source.hpp"

namespace emo::cosim {
namespace {

const std::string Traces = EMO_SOURCE_DIR "/workload/traces/";

using test::parse_summary;
using test::Summary;

std::string summarize(const PlatformReport& r) {
  std::ostringstream o;
  o.precision(12);
  o << "ok=" << r.ok() << "\nerror=" << r.firmware_error << "\ncycles=" << r.cycles.size() << "\n"
    << "compact_link_mops=" << r.compact_link_contribution_rate / 1e6 << "\n";
  bool latencies = !r.latencies.empty();
  for (const auto& l : r.latencies) latencies = latencies && l.ok();
  o << "latencies_ok=" << latencies << "\n";
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const auto& c = r.cycles[i];
    const std::string p = "c" + std::to_string(i) + ".";
    o << p << "emotions=" << c.emotions << "\n"
      << p << "matched=" << c.matched << "\n"
      << p << "mismatched=" << c.mismatched << "\n"
      << p << "missing=" << c.missing << "\n"
      << p << "unexpected=" << c.unexpected << "\n"
      << p << "t_e=" << c.t_e_s << "\n"
      << p << "mops=" << c.mops << "\n"
      << p << "stream_bytes=" << c.stream_bytes << "\n"
      << p << "form=" << stream_form_name(c.form) << "\n"
      << p << "table_load_bytes=" << c.table_load_bytes << "\n"
      << p << "error=" << c.error << "\n";
  }
  return o.str();
}

std::vector<AttentionCycle> load(const std::string& name) {
  // The hand-made CSV trace holds NaN and infinite parameters on purpose.
  return workload::load_workload(
             workload::WorkloadRequest::from_trace(Traces + name, workload::is_csv_path(name)))
      .cycles;
}

Summary run_in_child(const PlatformConfig& config, const std::vector<AttentionCycle>& cycles) {
  return parse_summary(test::in_child([&] { return summarize(run_platform(config, cycles)); }));
}

PlatformConfig config_for(const std::string& platform, int replicas) {
  const paper::PlatformPreset& p = paper::find_platform(platform);
  PlatformConfig c;
  c.device = p.device;
  c.link = p.link;
  c.replicas = replicas;
  return c;
}

void expect_all_matched(const Summary& s, std::size_t expected_cycles, const std::string& what) {
  EXPECT_EQ(s.at("ok"), "1") << what << ": " << s.at("error");
  EXPECT_EQ(s.at("latencies_ok"), "1") << what;
  ASSERT_EQ(s.at("cycles"), std::to_string(expected_cycles)) << what;
  for (std::size_t i = 0; i < expected_cycles; ++i) {
    const std::string p = "c" + std::to_string(i) + ".";
    EXPECT_EQ(s.at(p + "matched"), s.at(p + "emotions"))
        << what << " cycle " << i << ": " << s.at(p + "error");
    EXPECT_EQ(s.at(p + "mismatched"), "0") << what << " cycle " << i;
    EXPECT_EQ(s.at(p + "missing"), "0") << what << " cycle " << i;
    EXPECT_EQ(s.at(p + "unexpected"), "0") << what << " cycle " << i;
  }
}

struct EndToEndCase {
  std::string trace, platform;
  int replicas;
};

void PrintTo(const EndToEndCase& c, std::ostream* os) {
  *os << c.trace << " on " << c.platform << " with " << c.replicas << " replicas";
}

class CosimEndToEnd : public ::testing::TestWithParam<EndToEndCase> {};

TEST_P(CosimEndToEnd, EveryEmotionOnceAndBitExact) {
  const auto& p = GetParam();
  const auto cycles = load(p.trace);
  expect_all_matched(run_in_child(config_for(p.platform, p.replicas), cycles), cycles.size(),
                     p.trace + " on " + p.platform + " R=" + std::to_string(p.replicas));
}

std::vector<EndToEndCase> end_to_end_cases() {
  std::vector<EndToEndCase> out;
  for (const char* t : {"agent_simple_stressed_0.1.bin", "agent_normal_normal_1.0.bin",
                        "agent_complex_relaxed_2.0.bin", "handmade_edge_cases.csv"}) {
    for (const char* p : {"stratix4-pcie", "stratix3-ethernet"}) {
      for (int r : {1, 8}) out.push_back({t, p, r});
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(CommittedTraces, CosimEndToEnd, ::testing::ValuesIn(end_to_end_cases()),
                         [](const auto& info) {
                           std::string n = info.param.trace + "_" + info.param.platform + "_R" +
                                           std::to_string(info.param.replicas);
                           for (char& ch : n) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return n;
                         });

// A bare testbench for the link: one initiator writing, one sink remembering the last arrival.
struct LinkBench : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<LinkBench> out{"out"};
  tlm_utils::simple_target_socket<LinkBench> sink{"sink"};
  tlm_utils::simple_initiator_socket<LinkBench> unused_up{"unused_up"};   // the upstream direction,
  tlm_utils::simple_target_socket<LinkBench> unused_host{"unused_host"};  // bound but idle
  Link link;
  std::uint64_t bytes;
  std::size_t write_size;
  sc_core::sc_time last_arrival;
  std::uint64_t received = 0;

  LinkBench(sc_core::sc_module_name name, const paper::LinkPreset& preset, std::uint64_t total,
            std::size_t chunk)
      : sc_module(name), link("link", preset), bytes(total), write_size(chunk) {
    out.bind(link.from_host);
    link.to_fpga.bind(sink);
    unused_up.bind(link.from_fpga);
    link.to_host.bind(unused_host);
    sink.register_b_transport(this, &LinkBench::arrive);
    SC_HAS_PROCESS(LinkBench);
    SC_THREAD(send);
  }
  void arrive(tlm::tlm_generic_payload& t, sc_core::sc_time& delay) {
    received += t.get_data_length();
    last_arrival = sc_core::sc_time_stamp() + delay;
    t.set_response_status(tlm::TLM_OK_RESPONSE);
  }
  void send() {
    std::vector<std::uint8_t> data(write_size);
    for (std::uint64_t sent = 0; sent < bytes; sent += write_size) {
      tlm::tlm_generic_payload t;
      t.set_command(tlm::TLM_WRITE_COMMAND);
      t.set_address(0);
      t.set_data_ptr(data.data());
      const auto n = static_cast<unsigned int>(std::min<std::uint64_t>(write_size, bytes - sent));
      t.set_data_length(n);
      t.set_streaming_width(n);
      sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
      out->b_transport(t, delay);
      sc_core::wait(delay);
    }
  }
};

// The test's own arithmetic: every write is cut into packets of the preset's payload, each pays
// its overhead, the wire runs at the bit rate, and the last packet lands one latency later.
double expected_seconds(const paper::LinkPreset& link, std::uint64_t bytes, std::size_t chunk) {
  std::uint64_t packets = 0;
  for (std::uint64_t sent = 0; sent < bytes; sent += chunk) {
    const std::uint64_t n = std::min<std::uint64_t>(chunk, bytes - sent);
    packets += (n + link.max_payload_bytes - 1) / link.max_payload_bytes;
  }
  const double wire_bits =
      8.0 * static_cast<double>(bytes + packets * static_cast<std::uint64_t>(link.overhead_bytes));
  return wire_bits / link.bit_rate_bps + link.latency_ns * 1e-9;
}

TEST(CosimLinkTiming, TwoMillionContributionsMatchTheArithmetic) {
  constexpr std::uint64_t Contributions = 2'000'000;
  constexpr std::uint64_t Bytes = Contributions * 24;
  constexpr std::size_t Chunk = 64 * 1024;
  for (const char* name : {"pcie-paper", "ethernet-10g", "pcie-gen3-x8"}) {
    const paper::LinkPreset& preset = paper::find_link(name);
    const Summary s = parse_summary(test::in_child([&] {
      LinkBench bench("bench", preset, Bytes, Chunk);
      sc_core::sc_start();
      std::ostringstream o;
      o.precision(15);
      o << "seconds=" << bench.last_arrival.to_seconds() << "\nreceived=" << bench.received << "\n";
      return o.str();
    }));
    ASSERT_TRUE(s.count("seconds"))
        << name << ": " << (s.count("exception") ? s.at("exception") : "no answer");
    const double expected = expected_seconds(preset, Bytes, Chunk);
    const double measured = std::stod(s.at("seconds"));
    EXPECT_EQ(s.at("received"), std::to_string(Bytes)) << name;
    // The model keeps time in picoseconds per packet: it may round by at most 1 ps a packet.
    const double packets =
        std::ceil(static_cast<double>(Bytes) / preset.max_payload_bytes) + Bytes / Chunk;
    EXPECT_NEAR(measured, expected, packets * 1e-12) << name;
    if (std::string(name) == "pcie-paper") {
      // 2 M x 24 B / (40 Gb/s) = 9.6 ms, plus the one-way latency.
      EXPECT_NEAR(measured, 9.6e-3 + 1e-6, 1e-9);
    }
  }
}

std::vector<AttentionCycle> small_trace() { return load("agent_simple_stressed_0.1.bin"); }

// Runs the small trace's first cycle with `config`'s fault: the run fails, and the cycle's error
// holds each of `expected`; returns the summary for further checks.
Summary expect_fault(const PlatformConfig& config, std::initializer_list<const char*> expected) {
  const Summary s = run_in_child(config, {small_trace().front()});
  EXPECT_EQ(s.at("ok"), "0");
  for (const char* text : expected)
    EXPECT_NE(s.at("c0.error").find(text), std::string::npos) << s.at("c0.error");
  return s;
}

TEST(CosimFaults, ShortTransferEndsInAStreamTimeout) {
  auto c = config_for("stratix4-pcie", 1);
  c.faults.keep_stream_bytes = 20000;
  expect_fault(c, {"timeout in stage WAIT_STREAM", "bytes received"});
}

TEST(CosimFaults, CorruptedTransferFailsTheChecksum) {
  auto c = config_for("stratix4-pcie", 1);
  c.faults.flip_stream_byte = 1000;
  expect_fault(c, {"CRC-32 mismatch"});
}

// The compact stream's table: a load that arrives corrupted or short fails its CRC-32 at the
// firmware and is reported as the cycle's fault; a CC whose table is out of step with the
// processor's sends indices the stream engine refuses.
PlatformConfig compact_config() {
  auto c = config_for("stratix4-pcie", 1);
  c.stream = StreamForm::Compact;
  return c;
}

TEST(CosimFaults, AFlippedTableBitIsAReportedTableFault) {
  auto c = compact_config();
  c.faults.flip_table_byte = 7;
  const Summary s = expect_fault(c, {"parameter table load failed: CRC-32 mismatch"});
  EXPECT_EQ(s.at("c0.matched"), "0");  // nothing ran on the bad table
}

TEST(CosimFaults, AShortTableLoadIsAReportedTableFault) {
  auto c = compact_config();
  c.faults.keep_table_bytes = 50;  // two and a half of the entries
  expect_fault(c, {"parameter table load failed"});
}

TEST(CosimFaults, AnIndexBeyondTheLoadedTableIsRefusedByTheStreamEngine) {
  auto c = compact_config();
  c.faults.skip_table_load = true;
  expect_fault(c, {"a compact slot names an entry beyond the loaded parameter table"});
}

TEST(CosimFaults, HungFirmwareEndsInAHostTimeout) {
  auto c = config_for("stratix4-pcie", 1);
  c.faults.nios_hang_after_commands = 2;  // answers PING, then stops at RUN1
  // It stopped right after taking the command, so its state register still says so.
  expect_fault(c, {"no answer from the Nios II firmware", "firmware state IDLE"});
}

TEST(CosimFaults, HungProcessorEndsInAFirmwareTimeoutNamingTheStage) {
  auto c = config_for("stratix4-pcie", 1);
  c.faults.processor_hang_after_cycles = 300;
  expect_fault(c, {"timeout in stage WAIT_STREAM"});
}

TEST(CosimFaults, UnknownCommandGetsAnErrorStatus) {
  auto c = config_for("stratix4-pcie", 1);
  c.faults.send_unknown_command = true;
  const Summary s = run_in_child(c, {small_trace().front()});
  EXPECT_EQ(s.at("ok"), "0");
  EXPECT_NE(s.at("error").find("unknown command 0xDEADBEEF"), std::string::npos) << s.at("error");
  // The firmware went on serving: the cycle after it still ran clean.
  EXPECT_EQ(s.at("c0.matched"), s.at("c0.emotions"));
}

// complex/relaxed/2.0's cycle at its full size (2 M contributions), or about `contributions`.
std::vector<AttentionCycle> full_complex_cycle(std::uint64_t contributions = 0) {
  workload::AgentSimulator agent(paper::parse_scenario("complex/relaxed/2.0"),
                                 workload::default_character(), 1, contributions);
  return {agent.cycle()};
}

void expect_link_bound(const std::string& platform, int replicas, double paper_mops,
                       std::uint64_t contributions = 0) {
  const auto cycles = full_complex_cycle(contributions);
  const double size = contributions == 0 ? 2e6 : static_cast<double>(contributions);
  ASSERT_NEAR(static_cast<double>(cycles.front().contribution_count()), size, 0.02 * size);
  const PlatformConfig config = config_for(platform, replicas);
  const Summary s = run_in_child(config, cycles);
  expect_all_matched(s, 1, platform);
  const double mops = std::stod(s.at("c0.mops"));
  EXPECT_NEAR(mops, paper_mops, 0.02 * paper_mops) << platform;
  // t_e is the stream's wire time plus little more: the link is the bottleneck.
  const paper::LinkPreset& link = paper::find_link(config.link);
  const double wire =
      expected_seconds(link, std::stoull(s.at("c0.stream_bytes")), config.host_chunk_bytes);
  EXPECT_NEAR(std::stod(s.at("c0.t_e")), wire, 0.01 * wire) << platform;
}

TEST(CosimFullSize, ComplexRelaxedOnStratix4PcieIsLinkBoundAt208) {
  expect_link_bound("stratix4-pcie", 8, 208.0);
}

// The compact stream lifts Stratix IV / PCIe's link ceiling about five times: at least 4.5 x the
// paper's 208 MOPS, within 2 % of the compact stream's own link ceiling (below the compute one).
TEST(CosimFullSize, ComplexRelaxedOnStratix4PcieCompactReachesFourAndAHalfTimesThePapers) {
  const auto cycles = full_complex_cycle();
  PlatformConfig config = config_for("stratix4-pcie", 8);
  config.stream = StreamForm::Compact;
  const Summary s = run_in_child(config, cycles);
  expect_all_matched(s, 1, "stratix4-pcie compact");
  EXPECT_EQ(s.at("c0.form"), "compact");
  const double mops = std::stod(s.at("c0.mops"));
  const double ceiling = std::min(std::stod(s.at("compact_link_mops")), 8 * 230.47);
  EXPECT_GE(mops, 4.5 * 208.0);
  EXPECT_NEAR(mops, ceiling, 0.02 * ceiling);
}

// make regress's (a full-size cycle over the slower link is the suite's longest simulation);
// make test holds the same ceiling on a quarter of the cycle, below.
TEST(CosimFullSize, ComplexRelaxedOnStratix3EthernetIsLinkBoundAt40) {
  expect_link_bound("stratix3-ethernet", 7, 40.0);
}

// The link's ceiling does not depend on the cycle's size: a quarter of the cycle is link-bound at
// the paper's 40 MOPS too, its t_e its stream's wire time.
TEST(CosimQuarterSize, ComplexRelaxedOnStratix3EthernetIsLinkBoundAt40) {
  expect_link_bound("stratix3-ethernet", 7, 40.0, 500000);
}

// emocosim on bad input: one line naming what is wrong, and exit status 2.
struct CliResult {
  int status;
  std::string err;
};

CliResult emocosim(const std::string& args) {
  const test::ShellResult r =
      test::run_shell(std::string(EMOCOSIM_BINARY) + " " + args + " 2>&1 >/dev/null");
  return {r.status, r.output};
}

void expect_one_line_error(const std::string& args, const std::string& must_say) {
  const CliResult r = emocosim(args);
  EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(must_say), std::string::npos) << args << ": " << r.err;
}

TEST(EmocosimCli, BadInputGetsOneLineAndExitTwo) {
  expect_one_line_error("run --trace /nonexistent/t.bin --no-progress", "/nonexistent/t.bin");
  expect_one_line_error("run --trace " + Traces + "agent_simple_stressed_0.1.bin --replicas 17",
                        "--replicas");
  // A count beyond the largest model this build has (EMO_PROCESSOR_REPLICAS): named, with the built
  // ones.
  const int largest = verilated::built_replica_counts().back();
  if (largest < MaxReplicas) {
    expect_one_line_error("run --trace " + Traces + "agent_simple_stressed_0.1.bin --replicas " +
                              std::to_string(largest + 1),
                          std::to_string(largest + 1) + " replicas");
  }
  expect_one_line_error("run --trace " + Traces + "agent_simple_stressed_0.1.bin --platform nope",
                        "unknown platform 'nope'");
  expect_one_line_error("run --scenario complex/angry/2.0", "complex/angry/2.0");
  expect_one_line_error("run", "exactly one of --trace");
  expect_one_line_error("frobnicate", "unknown command 'frobnicate'");
  expect_one_line_error("run --scenario simple/normal/1.0 --replicas many", "replicas");

  // A trace with one flipped byte: the reader names the file and the failing record.
  const std::string corrupt = ::testing::TempDir() + "corrupt.bin";
  {
    std::ifstream in(Traces + "agent_simple_stressed_0.1.bin", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);
    std::ofstream(corrupt, std::ios::binary) << bytes;
  }
  expect_one_line_error("run --trace " + corrupt + " --no-progress", "corrupt.bin");
  // NaN parameters are refused unless asked for.
  const std::string with_nan = ::testing::TempDir() + "with_nan.csv";
  std::ofstream(with_nan)
      << "emotion,a,x0,dx,y0,dy,w\n0,0.5,0.5,3,-1,0.5,0.3\n1,nan,0.5,3,-1,0.5,0.3\n";
  expect_one_line_error("run --trace " + with_nan + " --no-progress", "with_nan.csv");
}

// A number field of the first cycle in emocosim's JSON report.
double json_cycle_field(const std::string& path, const std::string& field) {
  return test::report_cycles(test::read_json_report(path))[0].at(field).get<double>();
}

// What t_e covers: by default the stream's first byte to the last result, the host's preparation
// reported beside it but not counted; --host-prep-ms counts it in, moving t_e's start back by
// exactly that much simulated time. A reduced cycle is held against the scenario's required MOPS,
// not against the full cycle's budget.
TEST(EmocosimCli, TheHostsPreparationIsReportedAndCountedOnlyWhenAsked) {
  const std::string plain = ::testing::TempDir() + "prep_plain.json";
  const std::string counted = ::testing::TempDir() + "prep_counted.json";
  const std::string base =
      "run --scenario complex/relaxed/2.0 --contributions 20000 --no-progress --json ";
  const CliResult a = emocosim(base + plain);
  ASSERT_EQ(a.status, 0) << a.err;
  const CliResult b = emocosim(base + counted + " --host-prep-ms 2.5");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(json_cycle_field(plain, "host_prep_counted_s"), 0.0);
  EXPECT_GT(json_cycle_field(plain, "host_prep_wall_s"), 0.0);
  EXPECT_NEAR(json_cycle_field(counted, "host_prep_counted_s"), 0.0025, 1e-12);
  // Later by the preparation, give or take where the delayed start falls in the processor's and
  // the Nios's clock periods (4.3 and 10 ns): the same cycle otherwise.
  EXPECT_NEAR(json_cycle_field(counted, "t_e_s") - json_cycle_field(plain, "t_e_s"), 0.0025, 20e-9);
  // The same for the processor's cycles: 2.5 ms is no whole number of its periods, so the bytes
  // can arrive one edge earlier or later relative to its clock.
  EXPECT_NEAR(json_cycle_field(counted, "processor_cycles"),
              json_cycle_field(plain, "processor_cycles"), 1.0);

  // 20 000 contributions of a 2 M scenario: no t_e budget, the required 200 MOPS instead.
  EXPECT_EQ(json_cycle_field(plain, "budget_s"), 0.0);
  EXPECT_EQ(json_cycle_field(plain, "required_mops"), 200.0);
  const double mops = json_cycle_field(plain, "mops");
  EXPECT_EQ(test::report_cycles(test::read_json_report(plain))[0].at("budget_met").get<bool>(),
            mops >= 200.0);
  // With 2.5 ms of preparation counted in, 20 000 contributions cannot reach 200 MOPS (8 M/s at
  // most).
  EXPECT_FALSE(
      test::report_cycles(test::read_json_report(counted))[0].at("budget_met").get<bool>());

  expect_one_line_error(base + plain + " --host-prep-ms -1", "--host-prep-ms");
}

TEST(EmocosimCli, ResultsCsvEqualsTheGoldenResults) {
  const std::string out = ::testing::TempDir() + "emocosim_results.csv";
  const std::string golden = ::testing::TempDir() + "golden_results.csv";
  const std::string trace = Traces + "agent_normal_normal_1.0.bin";
  const CliResult run =
      emocosim("run --trace " + trace + " --replicas 8 --no-progress --results " + out);
  ASSERT_EQ(run.status, 0) << run.err;
  const int g = std::system((std::string(EMOTRACE_BINARY) + " golden --trace " + trace +
                             " --results " + golden + " > /dev/null")
                                .c_str());
  ASSERT_EQ(g, 0);
  std::ifstream a(out), b(golden);
  const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_GT(sa.size(), 100u);
  EXPECT_EQ(sa, sb) << "the hardware's results CSV differs from the golden model's";
}

// The committed results of the hand-made edge cases are the co-simulated RTL's too, on one replica
// and on several (test_committed_results holds the golden model and emotrace to the same file).
TEST(EmocosimCli, HandmadeResultsCsvIsTheCommittedFile) {
  std::ifstream committed_in(Traces + "handmade_edge_cases.results.csv");
  const std::string committed((std::istreambuf_iterator<char>(committed_in)),
                              std::istreambuf_iterator<char>());
  ASSERT_GT(committed.size(), 100u);
  for (int replicas : {1, 8}) {
    const std::string out =
        ::testing::TempDir() + "emocosim_handmade_R" + std::to_string(replicas) + ".csv";
    const CliResult run = emocosim("run --trace " + Traces + "handmade_edge_cases.csv --replicas " +
                                   std::to_string(replicas) + " --no-progress --results " + out);
    ASSERT_EQ(run.status, 0) << run.err;
    std::ifstream in(out);
    const std::string written((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    EXPECT_EQ(written, committed) << "R=" << replicas;
    std::remove(out.c_str());
  }
}

// The simulation's shortcuts (the idle-round skip, the units' valid-gated stages) each have a
// switch that turns them off; a mixed workload must give the same results, the same processor
// cycles and the same t_e either way: link-bound with idle rounds between cycles, and
// compute-bound.
std::string exact_summary(const PlatformReport& r) {
  std::ostringstream o;
  o << "ok=" << r.ok() << "\ncycles=" << r.cycles.size() << "\n";
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const auto& c = r.cycles[i];
    std::uint64_t digest = 0xcbf29ce484222325ull;
    for (std::uint32_t es : c.results) digest = (digest ^ es) * 0x100000001b3ull;
    char t_e[64];
    std::snprintf(t_e, sizeof t_e, "%a", c.t_e_s);
    const std::string p = "c" + std::to_string(i) + ".";
    o << p << "matched=" << c.matched << "\n"
      << p << "emotions=" << c.emotions << "\n"
      << p << "results=" << digest << "\n"
      << p << "t_e=" << t_e << "\n"
      << p << "processor_cycles=" << c.processor_cycles << "\n"
      << p << "evaluated=" << c.evaluated_cycles << "\n"
      << p << "stalls=" << c.stall_cycles << "\n"
      << p << "error=" << c.error << "\n";
  }
  return o.str();
}

struct ShortcutCase {
  std::string platform, link;
  int replicas;
  std::optional<std::uint64_t> keep_stream_bytes;  // the link loses the rest: an idle processor
};

TEST(CosimShortcuts, OffGiveTheSameResultsCyclesAndTe) {
  const auto cycles = load("agent_simple_stressed_0.1.bin");
  ASSERT_GE(cycles.size(), 2u);
  const int ungated = verilated::ungated_replica_count();
  const std::vector<ShortcutCase> cases = {
      {"stratix3-ethernet", "", 1, {}},
      {"stratix4-pcie", "", ungated, {}},
      {"stratix4-pcie", "pcie-gen4-x16", ungated, {}},  // compute-bound
      {"stratix4-pcie", "", 8, {}},
      {"stratix4-pcie", "", ungated, 20'000}};  // idle until the firmware's timeout
  std::uint64_t skipped = 0;
  for (const auto& k : cases) {
    PlatformConfig config = config_for(k.platform, k.replicas);
    if (!k.link.empty()) config.link = k.link;
    config.faults.keep_stream_bytes = k.keep_stream_bytes;
    const std::string what = k.platform + (k.link.empty() ? "" : "/" + k.link) +
                             " R=" + std::to_string(k.replicas) +
                             (k.keep_stream_bytes ? " (stream cut)" : "");
    const Summary fast =
        parse_summary(test::in_child([&] { return exact_summary(run_platform(config, cycles)); }));
    PlatformConfig no_skip = config;
    no_skip.skip_idle_rounds = false;
    const Summary every =
        parse_summary(test::in_child([&] { return exact_summary(run_platform(no_skip, cycles)); }));
    ASSERT_EQ(fast.at("ok"), k.keep_stream_bytes ? "0" : "1") << what;
    ASSERT_EQ(every.at("ok"), fast.at("ok")) << what << " without the idle-round skip";
    ASSERT_EQ(every.at("cycles"), fast.at("cycles")) << what;
    const std::size_t ran = std::stoul(fast.at("cycles"));
    ASSERT_GE(ran, 1u) << what;
    for (std::size_t i = 0; i < ran; ++i) {
      const std::string p = "c" + std::to_string(i) + ".";
      for (const char* key : {"matched", "results", "t_e", "processor_cycles", "stalls", "error"})
        EXPECT_EQ(fast.at(p + key), every.at(p + key)) << what << " cycle " << i << ": " << key;
      EXPECT_EQ(every.at(p + "evaluated"), every.at(p + "processor_cycles"))
          << what << ": every cycle evaluated";
      skipped +=
          std::stoull(fast.at(p + "processor_cycles")) - std::stoull(fast.at(p + "evaluated"));
    }
    if (k.replicas == ungated) {
      PlatformConfig reference_config = config;
      reference_config.stage_gating = verilated::StageGating::Ungated;
      const Summary reference = parse_summary(
          test::in_child([&] { return exact_summary(run_platform(reference_config, cycles)); }));
      ASSERT_EQ(reference.at("cycles"), fast.at("cycles")) << what << " ungated";
      for (std::size_t i = 0; i < ran; ++i) {
        const std::string p = "c" + std::to_string(i) + ".";
        for (const char* key :
             {"matched", "results", "t_e", "processor_cycles", "evaluated", "stalls", "error"})
          EXPECT_EQ(fast.at(p + key), reference.at(p + key))
              << what << " ungated, cycle " << i << ": " << key;
      }
    }
  }
  EXPECT_GT(skipped, 0u)
      << "the skip did skip idle rounds somewhere (it would otherwise be untested)";
}

// Timing the run's parts (bench_platform's split) changes no result, cycle count or t_e, and
// times each part it names: the processor's evaluation within the run's wall time, the checker's
// cycle ends; untimed, the parts stay zero.
TEST(CosimShortcuts, TimingThePartsChangesNothing) {
  const auto cycles = load("agent_simple_stressed_0.1.bin");
  const auto run = [&](bool time_parts) {
    PlatformConfig config = config_for("stratix4-pcie", 2);
    config.time_parts = time_parts;
    return parse_summary(test::in_child([&] {
      const PlatformReport report = run_platform(config, cycles);
      std::ostringstream o;
      o << exact_summary(report) << "rtl_s=" << report.parts.rtl_s << "\n"
        << "check_s=" << report.parts.check_s << "\n"
        << "wall_s=" << report.wall_s << "\n";
      return o.str();
    }));
  };
  Summary timed = run(true), untimed = run(false);
  ASSERT_EQ(timed.at("ok"), "1");
  EXPECT_GT(std::stod(timed.at("rtl_s")), 0.0);
  EXPECT_LT(std::stod(timed.at("rtl_s")), std::stod(timed.at("wall_s")));
  EXPECT_GT(std::stod(timed.at("check_s")), 0.0);
  EXPECT_EQ(std::stod(untimed.at("rtl_s")), 0.0);
  EXPECT_EQ(std::stod(untimed.at("check_s")), 0.0);
  for (const char* key : {"rtl_s", "check_s", "wall_s"}) {
    timed.erase(key);
    untimed.erase(key);
  }
  EXPECT_EQ(timed, untimed);
}

}  // namespace
}  // namespace emo::cosim

// libsystemc wants an sc_main; the tests run under GoogleTest's main instead.
int sc_main(int, char**) { return 0; }
