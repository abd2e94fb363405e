#include "verilated/wave_dump.hpp"

#include <verilated.h>
#include <verilated_fst_c.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace emo::verilated {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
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
    throw std::invalid_argument(what + " '" + text + "' is not a cycle count or a time such as 20us");
  }
  b.set = true;
  if (unit.empty()) {
    if (value != static_cast<double>(static_cast<std::uint64_t>(value))) {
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
  b.is_time = true;
  b.time_ps = static_cast<std::uint64_t>(value * scale + 0.5);
  return b;
}

bool WaveOptions::in_window(std::uint64_t cycle, std::uint64_t time_ps) const {
  auto after = [&](const WaveBound& b) { return b.is_time ? time_ps >= b.time_ps : cycle >= b.cycles; };
  auto before = [&](const WaveBound& b) { return b.is_time ? time_ps <= b.time_ps : cycle <= b.cycles; };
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
    const std::string cmd = "fst2vcd -f '" + fst_path_ + "' -o '" + vcd_tmp + "' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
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
