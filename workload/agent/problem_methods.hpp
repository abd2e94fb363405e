// SPDX-License-Identifier: Apache-2.0
// The robot's problem types and their solving methods (paper §3.2, §4.1): a sequence of stages,
// each a decision point whose non-intrinsic emotions (1 to 6 contributions, the alternatives of
// that stage) decide when to build the next sub-problem.
#pragma once

#include <cstdint>

#include "workload/agent/character.hpp"

namespace emo::workload {

enum class ProblemType : std::uint8_t {
  // The four services: the roots of the agenda tree.
  Transportation,
  Diagnosis,
  Cleaning,
  Surveillance,
  // The displacement chain every service needs.
  Displacement,
  PathPlanning,
  TrajectoryPlanning,
  MotorAction,
  // The services' own leaves.
  Manipulation,
  Inspection,
  Sweeping,
  Monitoring,
  Count
};
inline constexpr int ProblemTypeCount = static_cast<int>(ProblemType::Count);
inline constexpr int ServiceTypeCount = 4;

enum class Response : std::uint8_t {
  Spawn,     // build a sub-problem; when it is solved, the method goes on (or repeats the stage)
  Delegate,  // build a sub-problem that solves this problem: when it is solved, so is this one
  Monitor,   // no sub-problem: the robot reacts in place (stops, regrips, avoids)
};

inline constexpr int MaxAlternatives = 2;
inline constexpr int MaxStages = 4;

struct Decision {
  const char* name;  // "Generate New Path"
  Response response;
  ProblemType child;     // for Spawn and Delegate
  std::uint8_t repeats;  // a Spawn stage is done after this many solved sub-problems
  std::uint8_t size;     // contributions, 1 to 6
  Appraisal appraisals[6];
};

struct Stage {
  std::uint8_t alternatives;
  Decision decisions[MaxAlternatives];
};

struct Method {
  const char* problem;  // "Path Planning"
  bool leaf;            // solved by attention alone (progress), its decisions only monitor
  float leaf_rate;      // progress per attended cycle at full motivation and 1 m/s
  std::uint8_t stages;
  Stage stage[MaxStages];
};

const Method& method_of(ProblemType type);
const char* problem_name(ProblemType type);

// Path planning refines over three levels of location volatility (static, moveable, mobile
// objects); at the last level "Generate New Path" is no longer a decision point.
inline constexpr std::uint8_t PathRefinementLevels = 3;

}  // namespace emo::workload
