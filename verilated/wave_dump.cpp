// SPDX-License-Identifier: Apache-2.0
#include "verilated/wave_dump.hpp"

#include <verilated.h>
#include <verilated_fst_c.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace emo::verilated {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// Runs `argv` (found on PATH) with its output discarded; true when it exits 0. No shell: a file
// name is one argument whatever quotes or blanks it holds.
bool run_quietly(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

WaveBound WaveBound::parse(const std::string& text, const std::string& what) {
  WaveBound b;
  if (text.empty()) return b;
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string unit = text.substr(used);
  if (used == 0 || value < 0 || !std::isfinite(value)) {
    throw std::invalid_argument(what + " '" + text +
                                "' is not a cycle count or a time such as 20us");
  }
  // 2^64, exact as a double: a value at or past it has no uint64 to be cast to.
  constexpr double Beyond = 18446744073709551616.0;
  const auto too_large = [&](const std::string& limit) {
    return std::invalid_argument(what + " '" + text + "' is beyond " + limit);
  };
  b.set = true;
  if (unit.empty()) {
    const std::string largest = "the largest cycle count, " + std::to_string(~std::uint64_t{0});
    // Plain digits are read as an integer, not through the double: 2^64 - 1 has no exact double.
    if (text.find_first_not_of("0123456789") == std::string::npos) {
      if (std::from_chars(text.data(), text.data() + text.size(), b.cycles).ec != std::errc())
        throw too_large(largest);
      return b;
    }
    if (!(value < Beyond)) throw too_large(largest);
    if (value != std::floor(value)) {
      throw std::invalid_argument(what + " '" + text + "': a cycle count is a whole number");
    }
    b.cycles = static_cast<std::uint64_t>(value);
    return b;
  }
  double scale = 0;
  if (unit == "ps") scale = 1;
  else if (unit == "ns") scale = 1e3;
  else if (unit == "us") scale = 1e6;
  else if (unit == "ms") scale = 1e9;
  else if (unit == "s") scale = 1e12;
  else throw std::invalid_argument(what + " '" + text + "': unit must be ps, ns, us, ms or s");
  const double ps = value * scale + 0.5;
  if (!(ps < Beyond)) throw too_large("the longest time, just under 2^64 ps (213 days)");
  b.is_time = true;
  b.time_ps = static_cast<std::uint64_t>(ps);
  return b;
}

bool WaveOptions::in_window(std::uint64_t cycle, std::uint64_t time_ps) const {
  auto after = [&](const WaveBound& b) {
    return b.is_time ? time_ps >= b.time_ps : cycle >= b.cycles;
  };
  auto before = [&](const WaveBound& b) {
    return b.is_time ? time_ps <= b.time_ps : cycle <= b.cycles;
  };
  return (!from.set || after(from)) && (!to.set || before(to));
}

WaveOptions WaveOptions::from_environment(const std::string& tag) {
  WaveOptions o;
  std::string path = env("EMOCOSIM_WAVE");
  if (path.empty()) return o;
  const std::string ext = ends_with(path, ".vcd") ? ".vcd" : ".fst";
  if (ends_with(path, ext)) path = path.substr(0, path.size() - ext.size());
  o.path = path + "." + tag + ext;
  o.from = WaveBound::parse(env("EMOCOSIM_WAVE_FROM"), "EMOCOSIM_WAVE_FROM");
  o.to = WaveBound::parse(env("EMOCOSIM_WAVE_TO"), "EMOCOSIM_WAVE_TO");
  if (!env("EMOCOSIM_WAVE_DEPTH").empty()) o.depth = std::stoi(env("EMOCOSIM_WAVE_DEPTH"));
  o.scope = env("EMOCOSIM_WAVE_SCOPE");
  return o;
}

void WaveDump::open(const Attach& attach, const WaveOptions& options, const std::string& top) {
  options_ = options;
  fst_ = std::make_unique<VerilatedFstC>();
  const int levels = options.depth > 0 ? options.depth : 99;
  // dumpvars() narrows the dump to a scope and the levels below it (Verilator 5.006 needs a
  // scope name there: the model's own when none is asked for).
  if (!options.scope.empty() || options.depth > 0) {
    fst_->dumpvars(levels, options.scope.empty() ? top : options.scope);
  }
  attach(fst_.get(), levels);
  fst_path_ = options.path + ".partial.fst";
  fst_->set_time_unit("1ps");
  fst_->set_time_resolution("1ps");
  fst_->open(fst_path_.c_str());
  if (!fst_->isOpen()) {
    fst_.reset();
    throw std::runtime_error("cannot open waveform file " + fst_path_);
  }
}

void WaveDump::sample(std::uint64_t cycle, std::uint64_t time_ps) {
  if (fst_ && options_.in_window(cycle, time_ps)) fst_->dump(time_ps);
}

void WaveDump::close() {
  if (!fst_) return;
  fst_->close();
  fst_.reset();
  namespace fs = std::filesystem;
  if (ends_with(options_.path, ".vcd")) {
    const std::string vcd_tmp = options_.path + ".partial";
    if (!run_quietly({"fst2vcd", "-f", fst_path_, "-o", vcd_tmp})) {
      std::error_code ignored;
      fs::remove(vcd_tmp, ignored);
      throw std::runtime_error("fst2vcd could not convert " + fst_path_ + " to " + options_.path);
    }
    fs::remove(fst_path_);
    fs::rename(vcd_tmp, options_.path);
  } else {
    fs::rename(fst_path_, options_.path);
  }
}

WaveDump::WaveDump() = default;

WaveDump::~WaveDump() {
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "emocosim: %s\n", e.what());
  }
}

}  // namespace emo::verilated
