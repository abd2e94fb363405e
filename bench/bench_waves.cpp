// SPDX-License-Identifier: Apache-2.0
// The cost of dumping waves: the same stream through the Verilated processor (8 replicas) with no
// dump, with a full FST dump, and with a full VCD dump (FST converted by fst2vcd).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "tb/contribution_classes.hpp"
#include "tb/emotion_stream.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/processor_run.hpp"

using namespace emo;
using namespace emo::tb;

namespace {

double run_once(const EmotionStream& stream, std::size_t emotions, const std::string& wave,
                std::uint64_t& bytes) {
  auto dut = verilated::make_processor(8);
  if (!wave.empty()) {
    verilated::WaveOptions o;
    o.path = wave;
    dut->open_wave(o, 4339);  // 230.47 MHz, the Stratix IV figure for 8 replicas
  }
  verilated::ProcessorRunStats stats;
  const auto start = std::chrono::steady_clock::now();
  auto results = verilated::run_beats(
      *dut, stream.beats, emotions, [](std::uint64_t) { return true; },
      [](std::uint64_t) { return true; }, stats, 1ull << 30);
  if (!wave.empty()) dut->close_wave();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bytes = wave.empty() ? 0 : std::filesystem::file_size(wave);
  if (!wave.empty()) std::filesystem::remove(wave);
  return results.size() == emotions ? s : -1;
}

}  // namespace

int main() {
  const EmotionList emotions = random_emotions(10000, 4, 5);
  const std::size_t contributions = emotions.size() * 4;
  const auto stream = build_emotion_stream(emotions, 8, {}, 6);
  const std::string dir = std::filesystem::temp_directory_path().string();
  std::uint64_t bytes = 0;
  const double none = run_once(stream, emotions.size(), "", bytes);
  std::printf("waveform dump cost, %zu contributions through 8 replicas (%zu beats)\n",
              contributions, stream.beats.size());
  std::printf("  no dump     %7.2f s\n", none);
  const double fst = run_once(stream, emotions.size(), dir + "/bench_waves.fst", bytes);
  std::printf("  full FST    %7.2f s  (%.1fx)  %8.1f MB\n", fst, fst / none, bytes / 1e6);
  const double vcd = run_once(stream, emotions.size(), dir + "/bench_waves.vcd", bytes);
  std::printf("  full VCD    %7.2f s  (%.1fx)  %8.1f MB (written as FST, then fst2vcd)\n", vcd,
              vcd / none, bytes / 1e6);
  return 0;
}
