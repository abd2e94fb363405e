// SPDX-License-Identifier: Apache-2.0
#include "workload/agent/character.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "golden/fp_bits.hpp"
#include "workload/trace/number_text.hpp"

namespace emo::workload {

namespace {

constexpr const char* AppraisalNames[AppraisalCount] = {
    "importance",
    "confidence_observation",
    "confidence_method",
    "confidence_processor",
    "urgency",
    "opportunity",
    "request_priority",
    "distance_to_goal",
    "battery_level",
    "load_security",
    "localization_quality",
    "device_fault",
    "map_confidence",
    "dirt_level",
    "obstacle_proximity",
    "intruder_evidence",
    "path_clearance",
    "refinement_gain",
    "collision_risk",
    "motor_load",
};
constexpr const char* KeyNames[5] = {"x0", "dx", "y0", "dy", "w"};

int appraisal_index(const std::string& name) {
  for (int i = 0; i < AppraisalCount; ++i)
    if (name == AppraisalNames[i]) return i;
  return -1;
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::uint32_t& field(ContributionParameters& p, int key) {
  switch (key) {
    case 0:
      return p.x0;
    case 1:
      return p.dx;
    case 2:
      return p.y0;
    case 3:
      return p.dy;
    default:
      return p.w;
  }
}

}  // namespace

const char* appraisal_name(Appraisal a) { return AppraisalNames[static_cast<int>(a)]; }

bool is_spatial(Appraisal a) {
  switch (a) {
    case Appraisal::DistanceToGoal:
    case Appraisal::LocalizationQuality:
    case Appraisal::MapConfidence:
    case Appraisal::DirtLevel:
    case Appraisal::ObstacleProximity:
    case Appraisal::IntruderEvidence:
    case Appraisal::PathClearance:
    case Appraisal::RefinementGain:
    case Appraisal::CollisionRisk:
    case Appraisal::ConfidenceObservation:
    case Appraisal::Opportunity:
      return true;
    default:
      return false;
  }
}

std::vector<CharacterEntry> Character::entries() const {
  std::vector<CharacterEntry> out;
  for (int i = 0; i < AppraisalCount; ++i) {
    const ContributionParameters& p = parameters_[i];
    out.push_back(CharacterEntry{AppraisalNames[i], p.x0, p.dx, p.y0, p.dy, p.w});
  }
  return out;
}

Character Character::from_entries(const std::vector<CharacterEntry>& entries) {
  Character c;
  std::array<bool, AppraisalCount> seen{};
  for (const CharacterEntry& e : entries) {
    const int i = appraisal_index(e.name);
    if (i < 0) throw std::invalid_argument("unknown contribution type '" + e.name + "'");
    if (seen[i]) throw std::invalid_argument("contribution type '" + e.name + "' twice");
    seen[i] = true;
    c.parameters_[i] = ContributionParameters{e.x0, e.dx, e.y0, e.dy, e.w};
  }
  for (int i = 0; i < AppraisalCount; ++i)
    if (!seen[i])
      throw std::invalid_argument(std::string("contribution type '") + AppraisalNames[i] +
                                  "' missing");
  return c;
}

std::string Character::to_ini() const {
  std::ostringstream out;
  out << "# agent character: x0, dx, y0, dy, w per contribution type (exact hex floats)\n";
  for (int i = 0; i < AppraisalCount; ++i) {
    out << "\n[" << AppraisalNames[i] << "]\n";
    ContributionParameters p = parameters_[i];
    for (int k = 0; k < 5; ++k) {
      char text[64];
      const float v = golden::float_of(field(p, k));
      std::snprintf(text, sizeof text, "%s = %a  # %.9g\n", KeyNames[k], static_cast<double>(v),
                    static_cast<double>(v));
      out << text;
    }
  }
  return out.str();
}

Character parse_character(const std::string& text, const std::string& name) {
  Character c;
  std::array<std::array<bool, 5>, AppraisalCount> seen{};
  std::array<bool, AppraisalCount> section_seen{};
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  int section = -1;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(name + ": line " + std::to_string(line) + ": " + what);
  };
  ContributionParameters params[AppraisalCount];
  while (std::getline(in, raw)) {
    ++line;
    std::string s = raw;
    const std::size_t comment = s.find_first_of("#;");
    if (comment != std::string::npos) s.erase(comment);
    s = trim(s);
    if (s.empty()) continue;
    if (s.front() == '[') {
      if (s.back() != ']') fail("section header '" + s + "' lacks its ']'");
      const std::string section_name = trim(s.substr(1, s.size() - 2));
      section = appraisal_index(section_name);
      if (section < 0) fail("unknown contribution type [" + section_name + "]");
      if (section_seen[section]) fail("section [" + section_name + "] appears twice");
      section_seen[section] = true;
      continue;
    }
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos) fail("expected 'key = value', found '" + s + "'");
    if (section < 0) fail("'" + s + "' before any [section]");
    const std::string key = trim(s.substr(0, eq));
    const std::string value = trim(s.substr(eq + 1));
    int k = -1;
    for (int i = 0; i < 5; ++i)
      if (key == KeyNames[i]) k = i;
    if (k < 0) fail("unknown key '" + key + "' (expected x0, dx, y0, dy or w)");
    if (seen[section][k]) fail("key '" + key + "' twice in [" + AppraisalNames[section] + "]");
    std::uint32_t bits;
    std::string reason;
    if (!parse_binary32(value, bits, reason)) fail(key + ": " + reason);
    if (!is_finite_bits(bits)) fail(key + ": non-finite value '" + value + "'");
    seen[section][k] = true;
    field(params[section], k) = bits;
  }
  for (int i = 0; i < AppraisalCount; ++i) {
    if (!section_seen[i])
      throw std::runtime_error(name + ": section [" + AppraisalNames[i] + "] missing");
    for (int k = 0; k < 5; ++k)
      if (!seen[i][k])
        throw std::runtime_error(name + ": [" + AppraisalNames[i] + "] lacks key '" + KeyNames[k] +
                                 "'");
    c.set(static_cast<Appraisal>(i), params[i]);
  }
  return c;
}

Character load_character(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open character file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_character(text.str(), path);
}

const std::string& default_character_text() {
  static const std::string text =
#include "default_character.inc"
      ;
  return text;
}

Character default_character() {
  return parse_character(default_character_text(),
                         "workload/agent/default_character.ini (built in)");
}

}  // namespace emo::workload
