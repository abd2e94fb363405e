// SPDX-License-Identifier: Apache-2.0
// Waveform dumps of any Verilated model, on request: FST by default, VCD when the file name ends
// in .vcd (written as FST, then converted with gtkwave's fst2vcd), with a window in cycles or
// simulated time and a depth or scope filter. The file appears under its name only when
// complete (written beside it and renamed).
//
// Testbenches take the request from the environment (EMOCOSIM_WAVE=FILE, EMOCOSIM_WAVE_FROM,
// EMOCOSIM_WAVE_TO, EMOCOSIM_WAVE_DEPTH, EMOCOSIM_WAVE_SCOPE); emocosim from --wave options.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

// Kept out of this header so that SystemC code can include it: verilated.h must not follow
// systemc.h in a translation unit that is not Verilator's own SystemC mode.
class VerilatedFstC;

namespace emo::verilated {

// The time axis of a testbench's dump where no platform clock applies: one nominal nanosecond a
// cycle, so that a cycle number and a dump time are read off each other.
inline constexpr std::uint64_t NominalPeriodPs = 1000;

// A window bound: a cycle count ("5000") or a simulated time ("20us", "1.5ms", "800ns", "3ps").
struct WaveBound {
  bool set = false;
  bool is_time = false;
  std::uint64_t cycles = 0;
  std::uint64_t time_ps = 0;
  // Throws std::invalid_argument naming `what` and the text on a malformed bound.
  static WaveBound parse(const std::string& text, const std::string& what);
};

struct WaveOptions {
  std::string path;  // empty: no dump
  WaveBound from, to;
  int depth = 0;  // hierarchy levels below the top; 0: all
  std::string
      scope;  // only this hierarchy (e.g. "TOP.emo_processor_probe.u_processor"); empty: all

  bool enabled() const { return !path.empty(); }
  bool in_window(std::uint64_t cycle, std::uint64_t time_ps) const;
  // From EMOCOSIM_WAVE*; `tag` is inserted before the extension so that several models of one
  // test program get files of their own ("t.fst" -> "t.emo_operator.fst").
  static WaveOptions from_environment(const std::string& tag);
};

class WaveDump {
 public:
  WaveDump();
  WaveDump(const WaveDump&) = delete;
  WaveDump& operator=(const WaveDump&) = delete;
  ~WaveDump();

  // Attaches to a Verilated top (whose context had traceEverOn) and opens the file;
  // `attach(fst, levels)` is `model.trace(fst, levels)`.
  using Attach = std::function<void(VerilatedFstC*, int)>;
  // `top` is the model's instance name, the root of the dump's hierarchy.
  void open(const Attach& attach, const WaveOptions& options, const std::string& top);
  template <class Model>
  void open(Model& model, const WaveOptions& options) {
    open([&model](VerilatedFstC* fst, int levels) { model.trace(fst, levels); }, options,
         model.name());
  }

  bool is_open() const { return fst_ != nullptr; }
  // Records the model's signals at `time_ps` if (cycle, time) lies in the window.
  void sample(std::uint64_t cycle, std::uint64_t time_ps);
  // Flushes, converts to VCD if asked, and moves the file into place. Throws std::runtime_error
  // naming the file if that fails.
  void close();

 private:
  WaveOptions options_;
  std::unique_ptr<VerilatedFstC> fst_;
  std::string fst_path_;  // what Verilator writes
};

}  // namespace emo::verilated
