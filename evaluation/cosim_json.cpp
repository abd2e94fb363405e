// SPDX-License-Identifier: Apache-2.0
#include "evaluation/cosim_json.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

namespace emo::evaluation {

namespace {

using nlohmann::json;

// Every problem with a report is one line naming its file.
[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": not an emocosim JSON report: " + what);
}

// A value of the type the report writes, or a line saying what it is instead: a count is a
// whole number of at least 0, a figure any number (reports written before nlohmann/json have 0
// or 200 for a whole-valued figure, which JSON reads as an integer, and --reuse takes them up).
template <class T>
T typed(const json& v, const std::string& path, const std::string& key) {
  bool fits = false;
  const char* wanted = "";
  if constexpr (std::is_same_v<T, std::string>) {
    fits = v.is_string();
    wanted = "a string";
  } else if constexpr (std::is_same_v<T, bool>) {
    fits = v.is_boolean();
    wanted = "true or false";
  } else if constexpr (std::is_floating_point_v<T>) {
    fits = v.is_number();
    wanted = "a number";
  } else if constexpr (std::is_unsigned_v<T>) {
    fits = v.is_number_unsigned();
    wanted = "a whole number of at least 0";
  } else {
    fits = v.is_number_integer() && v.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
           v.get<std::int64_t>() <= std::numeric_limits<T>::max();
    wanted = "a whole number";
  }
  if (!fits) {
    const std::string shown = v.is_primitive() ? v.dump() : std::string(v.type_name());
    refuse(path, "\"" + key + "\" is " + shown.substr(0, 60) + ", not " + wanted);
  }
  return v.get<T>();
}

// `key` of `object`, which must have it.
template <class T>
T required(const json& object, const char* key, const std::string& path,
           const std::string& where = "") {
  const auto at = object.find(key);
  if (at == object.end()) refuse(path, "no \"" + where + key + "\"");
  return typed<T>(*at, path, where + key);
}

// `key` of `object`, or `otherwise` in a report made before the key was added.
template <class T>
T optional(const json& object, const char* key, const T& otherwise, const std::string& path,
           const std::string& where = "") {
  const auto at = object.find(key);
  return at == object.end() ? otherwise : typed<T>(*at, path, where + key);
}

json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read: " + std::strerror(errno));
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    // The library's message after its "[json.exception.parse_error.N] " tag.
    const std::string what = e.what();
    const auto tag = what.find("] ");
    refuse(path, tag == std::string::npos ? what : what.substr(tag + 2));
  }
}

}  // namespace

CosimPoint read_cosim_json(const std::string& path) {
  const json root = parse_file(path);
  if (!root.is_object())
    refuse(path, "the document is " + std::string(root.type_name()) + ", not an object");
  CosimPoint p;
  p.scenario = optional<std::string>(root, "scenario", "", path);
  p.device = required<std::string>(root, "device", path);
  p.link = required<std::string>(root, "link", path);
  p.replicas = required<int>(root, "replicas", path);
  p.stream = optional<std::string>(root, "stream", "paper", path);
  // null for a run of a trace file, which has no seed of its own.
  const auto seed = root.find("seed");
  p.seeded = seed != root.end() && !seed->is_null();
  p.seed = p.seeded ? typed<std::uint64_t>(*seed, path, "seed") : 0;
  p.fmax_mhz = required<double>(root, "fmax_mhz", path);
  p.fmax_extrapolated = required<bool>(root, "fmax_extrapolated", path);
  p.link_ceiling_mops = required<double>(root, "link_ceiling_mops", path);
  p.compact_link_ceiling_mops = optional<double>(root, "compact_link_ceiling_mops", 0, path);
  p.ok = required<bool>(root, "ok", path);
  p.error = optional<std::string>(root, "error", "", path);
  p.wall_s = optional<double>(root, "wall_s", 0, path);
  const auto cycles = root.find("cycles");
  if (cycles == root.end()) refuse(path, "no \"cycles\"");
  if (!cycles->is_array()) refuse(path, "\"cycles\" is not an array");
  if (cycles->empty()) throw std::runtime_error(path + ": the report has no cycle");
  const json& c = cycles->front();
  const std::string in = "cycles[0].";
  if (!c.is_object()) refuse(path, "cycles[0] is not an object");
  p.emotions = required<std::uint64_t>(c, "emotions", path, in);
  p.contributions = required<std::uint64_t>(c, "contributions", path, in);
  p.beats = required<std::uint64_t>(c, "beats", path, in);
  p.stream_bytes = required<std::uint64_t>(c, "stream_bytes", path, in);
  p.form = optional<std::string>(c, "form", "paper", path, in);
  p.processor_cycles = required<std::uint64_t>(c, "processor_cycles", path, in);
  p.mismatched = required<std::uint64_t>(c, "mismatched", path, in);
  p.t_e_s = required<double>(c, "t_e_s", path, in);
  p.budget_s = required<double>(c, "budget_s", path, in);
  p.mops = required<double>(c, "mops", path, in);
  p.budget_met = required<bool>(c, "budget_met", path, in);
  p.slot_utilization = required<double>(c, "slot_utilization", path, in);
  p.scheduler_utilization = required<double>(c, "scheduler_utilization", path, in);
  p.link_utilization = required<double>(c, "link_utilization", path, in);
  const std::string cycle_error = optional<std::string>(c, "error", "", path, in);
  if (p.error.empty()) p.error = cycle_error;
  return p;
}

CosimPoint read_reused_cosim_json(const std::string& path, const CosimSettings& expected) {
  const CosimPoint p = read_cosim_json(path);
  auto refuse = [&](const std::string& what, const std::string& has, const std::string& wanted) {
    throw std::invalid_argument(path + ": reused report made with " + what + " " + has +
                                ", this run asks for " + wanted +
                                " (delete it, or run without --reuse)");
  };
  if (p.scenario != expected.scenario) refuse("scenario", p.scenario, expected.scenario);
  if (p.device != expected.device) refuse("device", p.device, expected.device);
  if (p.link != expected.link) refuse("link", p.link, expected.link);
  if (p.replicas != expected.replicas)
    refuse("replicas", std::to_string(p.replicas), std::to_string(expected.replicas));
  if (p.stream != expected.stream) refuse("stream", p.stream, expected.stream);
  if (!p.seeded) refuse("a trace file", "(no seed)", "seed " + std::to_string(expected.seed));
  if (p.seed != expected.seed)
    refuse("seed", std::to_string(p.seed), std::to_string(expected.seed));
  return p;
}

}  // namespace emo::evaluation
