// SPDX-License-Identifier: Apache-2.0
// The agent's character (docs/design.md §7, paper §3.2): the x0, dx, y0, dy, w of every
// contribution type, read from a readable INI file (workload/agent/default_character.ini is the
// shipped default).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "workload/trace/trace_header.hpp"

namespace emo::workload {

// The appraisals that contribute to emotions. The first six make every problem's intrinsic
// emotion; the rest appear in the non-intrinsic emotions of the methods' decision points.
enum class Appraisal : std::uint8_t {
  Importance,
  ConfidenceObservation,
  ConfidenceMethod,
  ConfidenceProcessor,
  Urgency,
  Opportunity,
  RequestPriority,
  DistanceToGoal,
  BatteryLevel,
  LoadSecurity,
  LocalizationQuality,
  DeviceFault,
  MapConfidence,
  DirtLevel,
  ObstacleProximity,
  IntruderEvidence,
  PathClearance,
  RefinementGain,
  CollisionRisk,
  MotorLoad,
  Count
};
inline constexpr int AppraisalCount = static_cast<int>(Appraisal::Count);
inline constexpr int IntrinsicContributions = 6;

// The INI section name, e.g. "confidence_observation".
const char* appraisal_name(Appraisal a);
// Whether the appraisal follows the robot through space (it changes with distance travelled)
// rather than with time alone.
bool is_spatial(Appraisal a);

struct ContributionParameters {
  std::uint32_t x0 = 0, dx = 0, y0 = 0, dy = 0, w = 0;  // binary32 bits
};

class Character {
 public:
  const ContributionParameters& of(Appraisal a) const { return parameters_[static_cast<int>(a)]; }
  void set(Appraisal a, const ContributionParameters& p) { parameters_[static_cast<int>(a)] = p; }

  // As a trace header stores it, and back (throws std::invalid_argument on unknown or missing
  // types).
  std::vector<CharacterEntry> entries() const;
  static Character from_entries(const std::vector<CharacterEntry>& entries);
  // INI text with every value as a C99 hex float and its decimal value in a comment.
  std::string to_ini() const;

 private:
  std::array<ContributionParameters, AppraisalCount> parameters_{};
};

// Parses INI text: one [section] per appraisal, each with x0, dx, y0, dy and w (decimal or hex
// float), '#' or ';' comments. Every section and key is required once; errors throw
// std::runtime_error "<name>: line N: <what>".
Character parse_character(const std::string& text, const std::string& name);
Character load_character(const std::string& path);
// The shipped workload/agent/default_character.ini, compiled in.
Character default_character();
const std::string& default_character_text();

}  // namespace emo::workload
