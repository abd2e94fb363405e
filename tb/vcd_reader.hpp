// SPDX-License-Identifier: Apache-2.0
// A small VCD reader for tests that read a waveform dump back: the signal names (scopes joined
// with '.'), and each signal's value changes in time order.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace emo::tb {

struct VcdChange {
  std::uint64_t time;
  std::string value;  // binary digits (vectors) or one of 0 1 x z
};

class VcdDump {
 public:
  // Throws std::runtime_error naming the file and line on a malformed dump.
  static VcdDump read(const std::string& path);

  bool has(const std::string& name) const { return ids_.count(name) != 0; }
  const std::vector<std::string>& names() const { return names_; }
  // Value changes of `name`; throws std::out_of_range naming it when absent.
  const std::vector<VcdChange>& changes(const std::string& name) const;
  // The value at `time` (the last change at or before it), as an unsigned number.
  std::uint64_t value_at(const std::string& name, std::uint64_t time) const;

 private:
  std::map<std::string, std::string> ids_;  // name -> VCD identifier
  std::map<std::string, std::vector<VcdChange>> by_id_;
  std::vector<std::string> names_;
};

// The signal names a GTKWave save file (.gtkw) shows, without their bit ranges.
std::vector<std::string> gtkw_signals(const std::string& path);

}  // namespace emo::tb
