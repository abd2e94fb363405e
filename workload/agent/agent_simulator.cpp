// SPDX-License-Identifier: Apache-2.0
#include "workload/agent/agent_simulator.hpp"

#include <algorithm>

#include "golden/emotion_batch.hpp"
#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"

namespace emo::workload {

namespace {

// A path-planning problem's path-planning sub-problem is one level deeper (a finer plan); every
// other sub-problem starts at level 0.
std::uint8_t child_level(ProblemType parent, std::uint8_t parent_level, ProblemType child) {
  return parent == ProblemType::PathPlanning && child == ProblemType::PathPlanning
             ? static_cast<std::uint8_t>(parent_level + 1)
             : 0;
}

// How the loop reads emotional states (all fractions of an emotion's full range, i.e. of the sum
// of its weights, since every th* of the shipped character lies in [0, 1]).
constexpr float AttendedShare = 0.25f;  // of the agenda, the most motivated first
constexpr float FireFraction = 0.55f;   // a decision point fires above this share of its range
constexpr float AbandonLevel = 0.28f;   // intrinsic state under which a problem loses interest
constexpr std::uint8_t AbandonPatience = 20;  // cycles of low interest before it leaves
constexpr float MonitorSetback = 0.1f;        // progress a leaf loses when the robot reacts
// Appraisal dynamics.
constexpr float SpatialNoisePerMetre = 0.25f;
constexpr float TemporalNoisePerSecond = 0.02f;
constexpr float UrgencyPerSecond = 1.0f / 60.0f;  // deadlines about a minute away
constexpr float BatteryPerSecond = 0.0005f;
constexpr float ImportancePropagation = 1.0f;  // a sub-problem inherits its parent's importance
constexpr float BootstrapDescent = 0.8f;
// Closed-loop cycles run after the bootstrap before cycle 0, so that cycle 0 already carries the
// scenario's dynamics (speed, Ta) rather than only the bootstrap's draw.
constexpr int WarmupCycles = 2;
// Attending a problem gathers what its decision points need: their appraisals rise.
constexpr float AttentionGain = 0.12f;

// Orders binary32 bit patterns as their values (finite ones), for ranking emotional states.
std::uint32_t ordered(std::uint32_t bits) {
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

float clamp01(float v) { return v < 0.f ? 0.f : (v > 1.f ? 1.f : v); }

int first_alternative(ProblemType type, std::uint8_t level) {
  // The last refinement level has no "Generate New Path" any more.
  return (type == ProblemType::PathPlanning && level + 1 >= PathRefinementLevels) ? 1 : 0;
}

}  // namespace

AgentSimulator::AgentSimulator(const paper::Scenario& scenario, Character character,
                               std::uint64_t seed, std::uint64_t target_contributions)
    : scenario_(scenario),
      character_(std::move(character)),
      seed_(seed),
      target_(target_contributions ? target_contributions : scenario.contributions_per_cycle()),
      // The scenario is mixed into the seed: the same seed gives different agents in different
      // scenarios (and the same agent in the same scenario).
      random_(seed ^ (0x9e3779b97f4a7c15ull *
                      static_cast<std::uint64_t>(1 + 9 * static_cast<int>(scenario.complexity) +
                                                 3 * static_cast<int>(scenario.state) +
                                                 scenario.speed_index))) {
  const float ta = static_cast<float>(scenario_.attention_cycle_s());
  const float metres_per_cycle = static_cast<float>(scenario_.speed_mps()) * ta;
  spatial_step_ = SpatialNoisePerMetre * metres_per_cycle;
  temporal_step_ = TemporalNoisePerSecond * ta;
  problems_.reserve(target_ / 8 + 16);
  risk_baseline_ = 0.2f + 0.15f * static_cast<float>(scenario_.speed_mps());
  bootstrap();
  build_cycle();
  for (int k = 0; k < WarmupCycles; ++k) advance();
  stats_.cycle = 0;
}

TraceHeader AgentSimulator::trace_header() const {
  TraceHeader h;
  h.scenario = scenario_.name();
  h.seed = seed_;
  h.attention_cycle_s = scenario_.attention_cycle_s();
  h.budget_s = scenario_.budget_s();
  h.epsilon_low = scenario_.epsilon_low();
  h.epsilon_high = scenario_.epsilon_high();
  h.target_contributions = target_;
  h.character = character_.entries();
  return h;
}

int AgentSimulator::registered_alternatives(const Problem& p) const {
  const Method& m = method_of(p.type);
  if (p.stage >= m.stages) return 0;
  return m.stage[p.stage].alternatives - first_alternative(p.type, p.level);
}

const Decision& AgentSimulator::registered_decision(const Problem& p, int alternative) const {
  return method_of(p.type)
      .stage[p.stage]
      .decisions[alternative + first_alternative(p.type, p.level)];
}

std::uint32_t AgentSimulator::load_of_stage(ProblemType type, std::uint8_t stage,
                                            std::uint8_t level) const {
  const Method& m = method_of(type);
  std::uint32_t load = IntrinsicContributions;
  if (stage >= m.stages) return load;
  for (int j = first_alternative(type, level); j < m.stage[stage].alternatives; ++j)
    load += m.stage[stage].decisions[j].size;
  return load;
}

std::uint32_t AgentSimulator::load_of(const Problem& p) const {
  return load_of_stage(p.type, p.stage, p.level);
}

std::uint32_t AgentSimulator::new_problem_load(ProblemType type, std::uint8_t level) const {
  return load_of_stage(type, 0, level);
}

float AgentSimulator::fire_threshold(const Decision& d) const {
  float full_scale = 0.f;
  for (int k = 0; k < d.size; ++k) full_scale += golden::float_of(character_.of(d.appraisals[k]).w);
  return FireFraction * full_scale;
}

void AgentSimulator::initialise_decision_appraisals(Problem& p) {
  const int n = registered_alternatives(p);
  for (int j = 0; j < n; ++j) {
    const Decision& d = registered_decision(p, j);
    for (int k = 0; k < d.size; ++k) {
      const Appraisal a = d.appraisals[k];
      // Collision risk and obstacle proximity start near the level the robot's speed sets.
      p.decision[j][k] = (a == Appraisal::CollisionRisk || a == Appraisal::ObstacleProximity)
                             ? clamp01(risk_baseline_ + 0.25f * random_.symmetric())
                             : random_.unit();
    }
  }
}

std::int32_t AgentSimulator::create_problem(ProblemType type, std::int32_t parent,
                                            std::uint8_t level) {
  std::int32_t index;
  if (!free_slots_.empty()) {
    index = free_slots_.back();
    free_slots_.pop_back();
  } else {
    index = static_cast<std::int32_t>(problems_.size());
    problems_.emplace_back();
  }
  Problem& p = problems_[index];
  p = Problem{};
  p.id = next_id_++;
  p.parent = parent;
  p.type = type;
  p.level = level;
  p.alive = true;
  if (parent >= 0) {
    const Problem& q = problems_[parent];
    p.depth = static_cast<std::uint8_t>(q.depth + 1);
    p.intrinsic[0] = q.intrinsic[0] * ImportancePropagation;
    p.intrinsic[4] = q.intrinsic[4];  // the parent's deadline is the sub-problem's deadline
  } else {
    p.intrinsic[0] = 0.2f + 0.8f * random_.unit();
    p.intrinsic[4] = 0.5f * random_.unit();
  }
  p.intrinsic[1] = 0.3f + 0.6f * random_.unit();
  p.intrinsic[2] = 0.2f;
  p.intrinsic[3] = 0.5f;
  p.intrinsic[5] = random_.unit();
  initialise_decision_appraisals(p);
  load_ += load_of(p);
  return index;
}

void AgentSimulator::remove_subtree(std::int32_t index) {
  while (index >= 0) {
    Problem& p = problems_[index];
    const std::int32_t child = p.child;
    load_ -= load_of(p);
    p.alive = false;
    free_slots_.push_back(index);
    index = child;
  }
}

// A solved problem leaves; its parent's method goes on: a Delegate parent is solved with it, a
// Spawn parent repeats its stage or moves to the next decision point.
void AgentSimulator::solve(std::int32_t index) {
  while (index >= 0) {
    Problem& p = problems_[index];
    const std::int32_t parent = p.parent;
    remove_subtree(index);
    ++stats_.solved;
    if (parent < 0) return;
    Problem& q = problems_[parent];
    q.child = -1;
    if (registered_alternatives(q) == 0) return;
    const Decision& d = registered_decision(q, 0);
    if (d.response == Response::Delegate) {
      index = parent;
      continue;
    }
    if (++q.repeats_done < d.repeats) return;
    if (q.stage + 1 >= method_of(q.type).stages) {
      index = parent;  // the method's last stage is done: so is the problem
      continue;
    }
    q.advance_pending = true;
    return;
  }
}

bool AgentSimulator::add_service() {
  const auto type = static_cast<ProblemType>(random_.below(ServiceTypeCount));
  if (load_ + new_problem_load(type, 0) > target_) return false;
  create_problem(type, -1, 0);
  ++stats_.new_services;
  return true;
}

// The agenda at cycle 0 is drawn from the methods, as if the robot had been at work for a while:
// services at random stages, each with a chain of sub-problems down its method tree.
void AgentSimulator::bootstrap() {
  while (true) {
    const auto type = static_cast<ProblemType>(random_.below(ServiceTypeCount));
    if (load_ + new_problem_load(type, 0) > target_) break;
    std::int32_t current = create_problem(type, -1, 0);
    problems_[current].low_cycles = static_cast<std::uint8_t>(random_.below(AbandonPatience));
    while (true) {
      Problem& p = problems_[current];
      const Method& m = method_of(p.type);
      if (m.leaf || !random_.chance(BootstrapDescent)) break;
      const auto stage = static_cast<std::uint8_t>(random_.below(m.stages));
      const std::uint32_t stage_delta = load_of_stage(p.type, stage, p.level) - load_of(p);
      int alternatives = m.stage[stage].alternatives - first_alternative(p.type, p.level);
      int pick = first_alternative(p.type, p.level) +
                 static_cast<int>(random_.below(static_cast<std::uint32_t>(alternatives)));
      const Decision& d = m.stage[stage].decisions[pick];
      if (d.response == Response::Monitor) break;
      const std::uint8_t level = child_level(p.type, p.level, d.child);
      if (load_ + stage_delta + new_problem_load(d.child, level) > target_) break;
      load_ += stage_delta;
      p.stage = stage;
      p.repeats_done = static_cast<std::uint8_t>(random_.below(d.repeats));
      initialise_decision_appraisals(p);
      const std::int32_t child = create_problem(d.child, current, level);
      problems_[current].child = child;
      current = child;
      // Spread the bootstrap cohort's histories so they do not all lose interest in step.
      problems_[child].low_cycles = static_cast<std::uint8_t>(random_.below(AbandonPatience));
    }
  }
  stats_.new_services = 0;
}

void AgentSimulator::evaluate() {
  results_ = golden::cycle_emotion_values(cycle_);  // the vectorised kernel, golden_results' bits
  std::size_t e = 0;
  for (Problem& p : problems_) {
    if (!p.alive) continue;
    p.intrinsic_es = results_[e++];
    const int n = registered_alternatives(p);
    for (int j = 0; j < n; ++j) p.decision_es[j] = results_[e++];
  }
}

void AgentSimulator::decide() {
  const std::uint64_t cycle = stats_.cycle;
  stats_ = AgentStatistics{};
  stats_.cycle = cycle;

  // Attention: the most motivated share of the agenda, ties to the older slot. A problem
  // waiting for its sub-problem has nothing to run: the attention goes to the sub-problem.
  std::vector<std::uint64_t> ranking;
  ranking.reserve(problems_.size());
  std::size_t alive = 0;
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    Problem& p = problems_[i];
    p.attended = false;
    alive += p.alive ? 1 : 0;
    if (p.alive && p.child < 0)
      ranking.push_back(static_cast<std::uint64_t>(ordered(p.intrinsic_es)) << 32 |
                        (0xFFFFFFFFu - static_cast<std::uint32_t>(i)));
  }
  const std::size_t attended = static_cast<std::size_t>(static_cast<float>(alive) * AttendedShare);
  if (attended > 0 && attended < ranking.size())
    std::nth_element(ranking.begin(), ranking.begin() + static_cast<std::ptrdiff_t>(attended - 1),
                     ranking.end(), std::greater<std::uint64_t>());
  for (std::size_t k = 0; k < std::min(attended, ranking.size()); ++k)
    problems_[0xFFFFFFFFu - static_cast<std::uint32_t>(ranking[k])].attended = true;
  stats_.attended = std::min(attended, ranking.size());

  const float abandon_level = AbandonLevel;
  std::vector<Growth> requests;
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    Problem& p = problems_[i];
    if (!p.alive) continue;
    const auto index = static_cast<std::int32_t>(i);
    const float motivation = golden::float_of(p.intrinsic_es);
    p.low_cycles = motivation < abandon_level ? static_cast<std::uint8_t>(p.low_cycles + 1) : 0;
    if (!p.attended) {
      if (p.low_cycles >= AbandonPatience) {
        // Abandoned with its sub-problems; the parent may build it again later.
        const std::int32_t parent = p.parent;
        remove_subtree(index);
        if (parent >= 0) problems_[parent].child = -1;
        ++stats_.abandoned;
      }
      continue;
    }
    const Method& m = method_of(p.type);
    const int n = registered_alternatives(p);
    bool asked = false;
    for (int j = 0; j < n; ++j) {
      const Decision& d = registered_decision(p, j);
      if (!(golden::float_of(p.decision_es[j]) > fire_threshold(d))) continue;
      if (d.response == Response::Monitor) {
        // The robot reacts: the situation that worried it eases, a leaf loses some progress.
        ++stats_.decisions_fired;
        for (int k = 0; k < d.size; ++k) p.decision[j][k] = 0.7f * p.decision[j][k];
        if (m.leaf) p.progress -= MonitorSetback;
      } else if (!asked && p.child < 0 && !p.advance_pending) {
        ++stats_.decisions_fired;
        requests.push_back(Growth{p.decision_es[j], index, p.id, j});
        asked = true;
      }
    }
    if (p.advance_pending) requests.push_back(Growth{p.intrinsic_es, index, p.id, -1});
    if (m.leaf) {
      const float pace = p.type == ProblemType::MotorAction
                             ? 0.5f + 0.5f * static_cast<float>(scenario_.speed_mps())
                             : 1.0f;
      p.progress += m.leaf_rate * pace * (0.5f + motivation);
      if (p.progress >= 1.0f) solve(index);
    }
  }
  admit_growth(requests);
  while (add_service()) {}
}

// Growth is admitted most motivated first while the agenda's contributions stay within the
// target: the processor is saturated, the rest waits for a later cycle.
void AgentSimulator::admit_growth(std::vector<Growth>& requests) {
  std::sort(requests.begin(), requests.end(), [](const Growth& a, const Growth& b) {
    if (a.motivation != b.motivation) return ordered(a.motivation) > ordered(b.motivation);
    return a.id < b.id;
  });
  for (const Growth& g : requests) {
    Problem& p = problems_[g.problem];
    if (!p.alive || p.id != g.id) continue;  // left the agenda earlier in this cycle
    if (g.decision < 0) {
      if (!p.advance_pending) continue;
      const auto next = static_cast<std::uint8_t>(p.stage + 1);
      const std::uint32_t now = load_of(p);
      const std::uint32_t then = load_of_stage(p.type, next, p.level);
      if (then > now && load_ + (then - now) > target_) {
        ++stats_.growth_deferred;
        continue;
      }
      load_ = load_ - now + then;
      p.stage = next;
      p.repeats_done = 0;
      p.advance_pending = false;
      initialise_decision_appraisals(p);
      continue;
    }
    if (p.child >= 0 || p.advance_pending) continue;
    const Decision& d = registered_decision(p, g.decision);
    const std::uint8_t level = child_level(p.type, p.level, d.child);
    if (load_ + new_problem_load(d.child, level) > target_) {
      ++stats_.growth_deferred;
      continue;
    }
    const std::int32_t child = create_problem(d.child, g.problem, level);
    problems_[g.problem].child = child;
    ++stats_.spawned;
  }
}

void AgentSimulator::move_appraisals() {
  const float ta = static_cast<float>(scenario_.attention_cycle_s());
  const float speed = static_cast<float>(scenario_.speed_mps());
  const float urgency_step = UrgencyPerSecond * ta;
  const float battery_step = BatteryPerSecond * ta;
  const float progress_step = 0.02f * speed * ta;
  // A faster robot lives closer to collisions (paper §4.1: speed sets the collision risk).
  const float risk_baseline = risk_baseline_;
  for (Problem& p : problems_) {
    if (!p.alive) continue;
    float* in = p.intrinsic;
    if (p.parent >= 0)
      in[0] = ImportancePropagation * problems_[p.parent].intrinsic[0] +
              temporal_step_ * random_.symmetric();
    else in[0] += temporal_step_ * random_.symmetric();
    in[1] += spatial_step_ * random_.symmetric();
    const Method& m = method_of(p.type);
    const float method_confidence =
        m.leaf ? p.progress
               : (static_cast<float>(p.stage) + 0.3f * static_cast<float>(p.repeats_done)) /
                     static_cast<float>(m.stages);
    in[2] = 0.7f * in[2] + 0.3f * method_confidence;
    in[3] = 0.5f * in[3] + 0.5f * (p.attended ? 0.8f : 0.3f) + temporal_step_ * random_.symmetric();
    in[4] += urgency_step;
    in[5] += spatial_step_ * random_.symmetric();
    for (float& v : p.intrinsic) v = clamp01(v);

    const int n = registered_alternatives(p);
    for (int j = 0; j < n; ++j) {
      const Decision& d = registered_decision(p, j);
      for (int k = 0; k < d.size; ++k) {
        float& v = p.decision[j][k];
        const Appraisal a = d.appraisals[k];
        switch (a) {
          case Appraisal::DistanceToGoal:
            if (p.attended) v -= progress_step;
            v += spatial_step_ * random_.symmetric();
            break;
          case Appraisal::CollisionRisk:
          case Appraisal::ObstacleProximity:
            v += 0.05f * (risk_baseline - v) + spatial_step_ * random_.symmetric();
            break;
          case Appraisal::BatteryLevel:
            v -= battery_step;
            break;
          default:
            if (p.attended) v += AttentionGain * (1.0f - v);
            v += (is_spatial(a) ? spatial_step_ : temporal_step_) * random_.symmetric();
        }
        v = clamp01(v);
      }
    }
  }
}

void AgentSimulator::build_cycle() {
  cycle_.clear();
  cycle_.reserve(static_cast<std::size_t>(target_ / 3 + 16),
                 static_cast<std::size_t>(target_ + 64));
  Contribution buffer[6];
  std::uint64_t problems = 0;
  std::uint64_t by_type[ProblemTypeCount] = {};
  std::uint32_t depth = 0;
  for (const Problem& p : problems_) {
    if (!p.alive) continue;
    ++problems;
    ++by_type[static_cast<int>(p.type)];
    depth = std::max<std::uint32_t>(depth, p.depth);
    for (int k = 0; k < IntrinsicContributions; ++k) {
      const ContributionParameters& c = character_.of(static_cast<Appraisal>(k));
      buffer[k] = Contribution{golden::bits_of(p.intrinsic[k]), c.x0, c.dx, c.y0, c.dy, c.w};
    }
    cycle_.add_emotion(p.id * 4, buffer, IntrinsicContributions);
    const int n = registered_alternatives(p);
    for (int j = 0; j < n; ++j) {
      const Decision& d = registered_decision(p, j);
      for (int k = 0; k < d.size; ++k) {
        const ContributionParameters& c = character_.of(d.appraisals[k]);
        buffer[k] = Contribution{golden::bits_of(p.decision[j][k]), c.x0, c.dx, c.y0, c.dy, c.w};
      }
      cycle_.add_emotion(p.id * 4 + 1 + static_cast<std::uint64_t>(j), buffer, d.size);
    }
  }
  stats_.problems = problems;
  stats_.max_depth = depth;
  std::copy(std::begin(by_type), std::end(by_type), stats_.problems_by_type);
}

std::vector<AttentionCycle> AgentSimulator::record_cycles(unsigned count) {
  std::vector<AttentionCycle> out;
  for (unsigned k = 0; k < count; ++k) {
    if (k > 0) advance();
    out.push_back(cycle());
  }
  return out;
}

void AgentSimulator::advance() {
  evaluate();
  decide();
  move_appraisals();
  build_cycle();
  ++stats_.cycle;
}

}  // namespace emo::workload
