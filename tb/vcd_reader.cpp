// SPDX-License-Identifier: Apache-2.0
#include "tb/vcd_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace emo::tb {

namespace {

std::string strip_range(std::string name) {
  // "a.b.sig [31:0]" or "a.b.sig[31:0]" -> "a.b.sig"; an element index "(3)" stays.
  while (!name.empty() && name.back() == ' ') name.pop_back();
  if (!name.empty() && name.back() == ']') {
    const auto open = name.rfind('[');
    if (open != std::string::npos && name.find(':', open) != std::string::npos) name.erase(open);
  }
  while (!name.empty() && name.back() == ' ') name.pop_back();
  return name;
}

std::uint64_t to_number(const std::string& v) {
  std::uint64_t n = 0;
  for (char c : v) n = (n << 1) | (c == '1' ? 1u : 0u);
  return n;
}

}  // namespace

VcdDump VcdDump::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  VcdDump dump;
  std::vector<std::string> scope;
  std::uint64_t time = 0;
  std::uint64_t line = 0;
  std::string text;
  bool definitions = true;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream words(text);
    if (definitions) {
      std::string w;
      while (words >> w) {
        if (w == "$scope") {
          std::string kind, name;
          words >> kind >> name;
          scope.push_back(name);
        } else if (w == "$upscope") {
          if (scope.empty())
            throw std::runtime_error(path + ": line " + std::to_string(line) +
                                     ": $upscope without scope");
          scope.pop_back();
        } else if (w == "$var") {
          std::string kind, width, id, name;
          words >> kind >> width >> id >> name;
          std::string full;
          for (const auto& s : scope) full += s + ".";
          full += name;
          dump.ids_[full] = id;
          dump.names_.push_back(full);
        } else if (w == "$enddefinitions") {
          definitions = false;
        }
      }
      continue;
    }
    if (text.empty()) continue;
    const char c = text[0];
    if (c == '#') {
      time = std::stoull(text.substr(1));
    } else if (c == 'b' || c == 'B' || c == 'r' || c == 'R') {
      const auto space = text.find(' ');
      if (space == std::string::npos)
        throw std::runtime_error(path + ": line " + std::to_string(line) + ": bad vector change");
      dump.by_id_[text.substr(space + 1)].push_back({time, text.substr(1, space - 1)});
    } else if (c == '0' || c == '1' || c == 'x' || c == 'z' || c == 'X' || c == 'Z') {
      dump.by_id_[text.substr(1)].push_back({time, std::string(1, c)});
    }  // $dumpvars, $end, comments: nothing to keep
  }
  return dump;
}

const std::vector<VcdChange>& VcdDump::changes(const std::string& name) const {
  const auto it = ids_.find(name);
  if (it == ids_.end()) throw std::out_of_range("no signal " + name + " in the dump");
  static const std::vector<VcdChange> none;
  const auto c = by_id_.find(it->second);
  return c == by_id_.end() ? none : c->second;
}

std::uint64_t VcdDump::value_at(const std::string& name, std::uint64_t time) const {
  const auto& ch = changes(name);
  auto it = std::upper_bound(ch.begin(), ch.end(), time,
                             [](std::uint64_t t, const VcdChange& c) { return t < c.time; });
  if (it == ch.begin()) return 0;
  return to_number(std::prev(it)->value);
}

std::vector<std::string> gtkw_signals(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const char c = line[0];
    if (c == '[' || c == '*' || c == '@' || c == '-' || c == '#' || c == '/') continue;
    if (c == '+') {  // "+{alias} name": a trace shown under another name
      const auto close = line.find("} ");
      if (close == std::string::npos) continue;
      line = line.substr(close + 2);
    }
    out.push_back(strip_range(line));
  }
  return out;
}

}  // namespace emo::tb
