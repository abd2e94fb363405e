// SPDX-License-Identifier: Apache-2.0
// The agent simulator (docs/design.md §7): a deterministic, seeded simulation of the paper's
// multipurpose robot whose agenda of problems produces one attention cycle of emotions after
// another.
//
// Closed loop: each cycle's emotions are evaluated with the bit-exact golden model, and those
// emotional states decide what happens next -
//   * intrinsic states rank the problems; the most motivated share is attended (the CC's
//     processing saturates), attended problems progress and reach their decision points;
//   * a decision point's non-intrinsic emotion fires above half its range and builds the next
//     sub-problem (Generate New Path, Generate Trajectory, ...), or makes the robot react;
//   * problems whose intrinsic state stays low for long are abandoned with their sub-problems;
//     solved problems leave and their parents' methods go on.
// The agenda's size is held by the processor's saturation: growth (new sub-problems, next
// decision points, new service requests) is admitted most-motivated first while the cycle's
// contributions stay within the scenario's Mopc, as the paper's complexity classes describe.
#pragma once

#include <cstdint>
#include <vector>

#include "core/attention_cycle.hpp"
#include "paper/scenario.hpp"
#include "workload/agent/character.hpp"
#include "workload/agent/problem_methods.hpp"
#include "workload/agent/random.hpp"
#include "workload/trace/trace_header.hpp"

namespace emo::workload {

struct AgentStatistics {
  std::uint64_t cycle = 0;  // index of the current cycle
  std::uint64_t problems = 0;
  std::uint64_t problems_by_type[ProblemTypeCount] = {};
  std::uint64_t attended = 0;
  std::uint64_t decisions_fired = 0;
  std::uint64_t spawned = 0;
  std::uint64_t solved = 0;
  std::uint64_t abandoned = 0;
  std::uint64_t new_services = 0;
  std::uint64_t growth_deferred = 0;  // growth refused this cycle for lack of processor
  std::uint32_t max_depth = 0;        // of the agenda tree (a service is depth 0)
};

class AgentSimulator {
 public:
  // target_contributions 0 means the scenario's Mopc; smaller targets make small test traces
  // with the same dynamics.
  AgentSimulator(const paper::Scenario& scenario, Character character, std::uint64_t seed,
                 std::uint64_t target_contributions = 0);

  // The emotions of the current attention cycle.
  const AttentionCycle& cycle() const { return cycle_; }
  // Evaluates the current cycle with the golden model, lets its emotional states decide, moves
  // the robot one attention cycle on and builds the next cycle.
  void advance();
  // The current cycle and the closed-loop cycles after it, `count` in all: the agent is left at
  // the last of them.
  std::vector<AttentionCycle> record_cycles(unsigned count);
  // The golden results of the cycle advance() last evaluated.
  const std::vector<std::uint32_t>& last_results() const { return results_; }
  const AgentStatistics& statistics() const { return stats_; }

  const paper::Scenario& scenario() const { return scenario_; }
  const Character& character() const { return character_; }
  std::uint64_t target_contributions() const { return target_; }
  TraceHeader trace_header() const;

 private:
  struct Problem {
    std::uint64_t id = 0;
    std::int32_t parent = -1;
    std::int32_t child = -1;  // the outstanding sub-problem, if any
    ProblemType type = ProblemType::Transportation;
    std::uint8_t stage = 0;
    std::uint8_t level = 0;         // path refinement level
    std::uint8_t repeats_done = 0;  // solved sub-problems of the current Spawn stage
    std::uint8_t low_cycles = 0;    // consecutive cycles with a low intrinsic state
    std::uint8_t depth = 0;
    bool alive = false;
    bool attended = false;
    bool advance_pending = false;  // the sub-problem is solved; the next stage awaits admission
    float progress = 0.f;
    float intrinsic[IntrinsicContributions] = {};
    float decision[MaxAlternatives][6] = {};
    std::uint32_t intrinsic_es = 0;
    std::uint32_t decision_es[MaxAlternatives] = {};
  };
  struct Growth {
    std::uint32_t motivation;  // es bits of what asks (non-negative floats order as integers)
    std::int32_t problem;
    std::uint64_t id;
    std::int32_t decision;  // alternative that fired, or -1 for a stage advance
  };

  // Which decisions are registered (evaluated every cycle) for a problem now.
  int registered_alternatives(const Problem& p) const;
  const Decision& registered_decision(const Problem& p, int alternative) const;
  std::uint32_t load_of(const Problem& p) const;
  std::uint32_t load_of_stage(ProblemType type, std::uint8_t stage, std::uint8_t level) const;
  std::uint32_t new_problem_load(ProblemType type, std::uint8_t level) const;

  std::int32_t create_problem(ProblemType type, std::int32_t parent, std::uint8_t level);
  void initialise_decision_appraisals(Problem& p);
  void remove_subtree(std::int32_t index);
  void solve(std::int32_t index);
  void bootstrap();
  bool add_service();
  void decide();
  void admit_growth(std::vector<Growth>& requests);
  void move_appraisals();
  void build_cycle();
  void evaluate();
  float fire_threshold(const Decision& d) const;

  paper::Scenario scenario_;
  Character character_;
  std::uint64_t seed_;
  std::uint64_t target_;
  SeededRandom random_;
  float spatial_step_;   // appraisal noise amplitude from the distance travelled per cycle
  float temporal_step_;  // appraisal noise amplitude from the time elapsed per cycle
  float risk_baseline_;  // collision risk a robot at this speed lives with (paper §4.1)
  std::vector<Problem> problems_;
  std::vector<std::int32_t> free_slots_;
  std::uint64_t next_id_ = 0;
  std::uint64_t load_ = 0;  // contributions of the agenda as it stands
  AttentionCycle cycle_;
  std::vector<std::uint32_t> results_;
  AgentStatistics stats_;
};

}  // namespace emo::workload
