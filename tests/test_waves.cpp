// SPDX-License-Identifier: Apache-2.0
// Waveforms: a dump read back holds every signal the shipped GTKWave views name, shows
// a contribution's result leaving its replica 131 cycles after it entered, honours the window and
// the depth filter; testbenches dump on request too.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "Vfp_mul.h"
#include "core/beat.hpp"
#include "cosim/platform_probe.hpp"
#include "paper/latencies.hpp"
#include "tb/vcd_reader.hpp"
#include "verilated/clocked_model.hpp"
#include "verilated/processor_driver.hpp"

namespace emo::tb {
namespace {

const std::string Source = EMO_SOURCE_DIR;

int run(const std::string& args) {
  const std::string cmd = std::string(EMOCOSIM_BINARY) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// One small co-simulation dumped as VCD, shared by the tests below.
const VcdDump& platform_dump() {
  static const VcdDump dump = [] {
    // CTest runs each test of this file as a process of its own, several at a time: a dump per
    // process, or one test would read a file another is still writing.
    const std::string path =
        ::testing::TempDir() + "emocosim_waves." + std::to_string(getpid()) + ".vcd";
    const int status =
        run("run --trace " + Source +
            "/workload/traces/agent_complex_relaxed_2.0.bin --platform stratix4-pcie "
            "--replicas 2 --no-progress --wave " +
            path + " --wave-to 40us");
    if (status != 0)
      throw std::runtime_error("emocosim --wave failed with status " + std::to_string(status));
    // Read whole into memory: the 70 MB file is not needed after, and each process makes one.
    VcdDump read = VcdDump::read(path);
    std::filesystem::remove(path);
    return read;
  }();
  return dump;
}

std::string find_suffix(const VcdDump& d, const std::string& suffix) {
  for (const auto& n : d.names()) {
    if (n.size() >= suffix.size() &&
        n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      return n;
  }
  return "";
}

std::vector<std::string> missing_signals(const VcdDump& dump, const std::string& gtkw) {
  std::vector<std::string> missing;
  for (const auto& s : gtkw_signals(gtkw)) {
    if (!dump.has(s)) missing.push_back(s);
  }
  return missing;
}

TEST(Waves, ShippedViewsNameOnlySignalsTheDumpHas) {
  const VcdDump& dump = platform_dump();
  for (const char* view : {"processor.gtkw", "platform.gtkw"}) {
    const std::string path = Source + "/waves/" + view;
    const auto signals = gtkw_signals(path);
    EXPECT_GT(signals.size(), 20u) << view;
    for (const auto& m : missing_signals(dump, path))
      ADD_FAILURE() << view << " names " << m << ", not in the dump";
  }
}

TEST(Waves, AViewNamingAMissingSignalIsCaught) {
  const std::string bogus = ::testing::TempDir() + "bogus.gtkw";
  std::ofstream(bogus) << "[dumpfile] \"x.fst\"\n@28\nTOP.no_such_module.no_such_signal\n";
  const auto missing = missing_signals(platform_dump(), bogus);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0], "TOP.no_such_module.no_such_signal");
}

// The operator's registers start from their reset values, not from a zeroed model: its lane
// counter for the dump, reset to the lane whose sum leaves the adder first ((Lanes - 131 mod
// Lanes) mod Lanes), keeps that distance from the processor's phase, which counts the same
// enabled cycles from 0. (A hierarchy block takes its reset only from a second pulse:
// docs/design.md §4, "The operator verilated once".)
TEST(Waves, TheOperatorsRegistersStartFromTheirResetValues) {
  const VcdDump& d = platform_dump();
  const std::string lane = verilated::operator_units_scope(0) + ".lane_q";
  const std::string phase = find_suffix(d, "emo_processor_probe.phase_o");
  ASSERT_TRUE(d.has(lane)) << lane;
  ASSERT_FALSE(phase.empty());
  const std::uint64_t lanes = Lanes;
  const std::uint64_t at_reset = (lanes - paper::PaperOperatorLatency % lanes) % lanes;
  std::size_t checked = 0;
  for (const VcdChange& c : d.changes(lane)) {
    if (c.value.find_first_of("xz") != std::string::npos) continue;
    ASSERT_EQ(d.value_at(lane, c.time), (d.value_at(phase, c.time) + at_reset) % lanes)
        << "at " << c.time << " ps";
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

TEST(Waves, AContributionsResultLeavesItsReplica131CyclesLater) {
  const VcdDump& d = platform_dump();
  const std::string op = find_suffix(d, "gen_replica[0].u_operator.valid_i");
  ASSERT_FALSE(op.empty()) << "no replica 0 operator in the dump";
  const std::string base = op.substr(0, op.size() - std::string("valid_i").size());
  const std::string clk = base + "clk_i";
  // The clock's period from two rising edges.
  std::vector<std::uint64_t> rises;
  for (const auto& c : d.changes(clk)) {
    if (c.value == "1") rises.push_back(c.time);
  }
  ASSERT_GT(rises.size(), 400u);
  // The clock's period: the shortest distance between rising edges (idle rounds the platform
  // skips leave longer gaps).
  std::uint64_t period = rises[1] - rises[0];
  for (std::size_t i = 1; i < rises.size(); ++i) period = std::min(period, rises[i] - rises[i - 1]);
  int checked = 0;
  for (std::uint64_t t : rises) {
    // A value in the dump during a cycle is what the rising edge ending that cycle samples; a
    // registered output changes right after its edge. So a contribution the replica takes in
    // cycle k (valid_i and last_i high) has its emotion's result on valid_o in cycle k + 131.
    if (d.value_at(base + "valid_i", t) == 1 && d.value_at(base + "last_i", t) == 1) {
      const std::uint64_t tag = d.value_at(base + "tag_i", t);
      const std::uint64_t out = t + 131 * period;
      EXPECT_EQ(d.value_at(base + "valid_o", out), 1u) << "at " << out;
      EXPECT_EQ(d.value_at(base + "tag_o", out), tag) << "at " << out;
      const bool a_cycle_early = d.value_at(base + "valid_o", out - period) == 1 &&
                                 d.value_at(base + "tag_o", out - period) == tag;
      EXPECT_FALSE(a_cycle_early) << "not a cycle earlier, at " << out - period;
      if (++checked == 25) break;
    }
  }
  EXPECT_EQ(checked, 25);
}

// The dump's signal for one of the platform's probe words (verilated/sv/emo_processor_probe.sv's
// probe_i).
std::string probe_word(const VcdDump& d, cosim::PlatformProbe word) {
  return find_suffix(
      d, "emo_processor_probe.probe_i[" + std::to_string(cosim::probe_index(word)) + "]");
}

TEST(Waves, PlatformActivityIsInTheDump) {
  const VcdDump& d = platform_dump();
  const std::string fw = probe_word(d, cosim::PlatformProbe::FwState);
  ASSERT_FALSE(fw.empty());
  bool waited_for_stream = false;
  for (const auto& c : d.changes(fw)) {
    const auto one = c.value.find_first_not_of('0');
    waited_for_stream |= one != std::string::npos && c.value.substr(one) == "100";
  }
  EXPECT_TRUE(waited_for_stream) << "the firmware's WAIT_STREAM state shows";
  const std::string busy = probe_word(d, cosim::PlatformProbe::LinkBusy);
  ASSERT_FALSE(busy.empty());
  EXPECT_GT(d.changes(busy).size(), 2u) << "the link's activity shows";
}

// Every probe word the platform fills is in the dump and shown, once, by the platform view.
TEST(Waves, ThePlatformViewShowsEveryProbeWord) {
  const VcdDump& d = platform_dump();
  const auto signals = gtkw_signals(Source + "/waves/platform.gtkw");
  for (std::size_t i = 0; i < cosim::probe_index(cosim::PlatformProbe::Count); ++i) {
    const std::string word = probe_word(d, static_cast<cosim::PlatformProbe>(i));
    ASSERT_FALSE(word.empty()) << "probe word " << i << " is not in the dump";
    EXPECT_EQ(std::count(signals.begin(), signals.end(), word), 1) << word;
  }
}

TEST(Waves, WindowAndDepthLimitTheDump) {
  const std::string path = ::testing::TempDir() + "window.vcd";
  ASSERT_EQ(
      run("run --trace " + Source +
          "/workload/traces/agent_complex_relaxed_2.0.bin --platform stratix4-pcie --replicas 2 "
          "--no-progress --wave " +
          path + " --wave-from 10us --wave-to 12us --wave-depth 2"),
      0);
  const VcdDump d = VcdDump::read(path);
  // The depth keeps exactly the full dump's signals of the upper levels: none below them, none
  // of them lost.
  const auto levels = [](const std::string& name) {
    return static_cast<std::size_t>(std::count(name.begin(), name.end(), '.'));
  };
  std::size_t kept_levels = 0, full_levels = 0;
  for (const auto& n : d.names()) kept_levels = std::max(kept_levels, levels(n));
  const VcdDump& full = platform_dump();
  std::set<std::string> upper;
  for (const auto& n : full.names()) {
    full_levels = std::max(full_levels, levels(n));
    if (levels(n) <= kept_levels) upper.insert(n);
  }
  EXPECT_LT(kept_levels, full_levels) << "--wave-depth 2 cut nothing";
  const std::set<std::string> kept(d.names().begin(), d.names().end());
  EXPECT_EQ(kept, upper);
  for (const auto& n : d.names())
    EXPECT_EQ(n.find("u_operator"), std::string::npos) << n << " is below depth 2";
  const std::string clk = find_suffix(d, "clk_i");
  ASSERT_FALSE(clk.empty());
  const auto& ch = d.changes(clk);
  ASSERT_GT(ch.size(), 10u);
  EXPECT_GE(ch.front().time, 10'000'000u);
  EXPECT_LE(ch.back().time, 12'000'000u);
}

TEST(Waves, FstByDefaultAndBadWindowsRefused) {
  const std::string fst = ::testing::TempDir() + "default.fst";
  ASSERT_EQ(
      run("run --trace " + Source +
          "/workload/traces/agent_simple_stressed_0.1.bin --replicas 1 --no-progress --wave " +
          fst + " --wave-to 2000"),
      0);
  std::ifstream in(fst, std::ios::binary);
  ASSERT_TRUE(in.good());
  EXPECT_EQ(in.get(), 0) << "an FST file starts with its header block (type 0)";
  EXPECT_FALSE(std::filesystem::exists(fst + ".partial.fst"));
  EXPECT_EQ(run("run --trace " + Source +
                "/workload/traces/agent_simple_stressed_0.1.bin --replicas 1 --wave " + fst +
                " --wave-from 5furlongs"),
            2);
  EXPECT_EQ(run("run --trace " + Source +
                "/workload/traces/agent_simple_stressed_0.1.bin --replicas 1 --wave-to 10us"),
            2);
}

TEST(Waves, TestbenchesDumpOnRequest) {
  const std::string base = ::testing::TempDir() + "tb.vcd";
  setenv("EMOCOSIM_WAVE", base.c_str(), 1);
  {
    verilated::ClockedModel<Vfp_mul> h("fp_mul");
    h.model().a_i = 0x40000000u;
    h.model().b_i = 0x40400000u;
    h.model().valid_i = 1;
    for (int i = 0; i < 20; ++i) h.tick();
  }
  unsetenv("EMOCOSIM_WAVE");
  const VcdDump d = VcdDump::read(::testing::TempDir() + "tb.fp_mul.vcd");
  const std::string res = find_suffix(d, "res_o");
  ASSERT_FALSE(res.empty());
  EXPECT_EQ(d.value_at(res, 19'000), 0x40C00000u) << "2 x 3 = 6 on res_o";
}

}  // namespace
}  // namespace emo::tb
