// SPDX-License-Identifier: Apache-2.0
#include "paper/scenario.hpp"

#include <stdexcept>

namespace emo::paper {

namespace {
constexpr const char* ComplexityNames[] = {"simple", "normal", "complex"};
constexpr const char* StateNames[] = {"stressed", "normal", "relaxed"};
constexpr const char* SpeedNames[] = {"0.1", "1.0", "2.0"};
constexpr double Speeds[] = {0.1, 1.0, 2.0};
// Table 4, [complexity][state][speed].
constexpr int RequiredMops[3][3][3] = {
    {{3, 5, 11}, {4, 8, 17}, {13, 25, 51}},
    {{6, 11, 19}, {8, 17, 33}, {26, 49, 99}},
    {{9, 21, 39}, {17, 33, 68}, {51, 99, 200}},
};
constexpr double EpsilonBands[3][2] = {{0.25, 0.4}, {0.1, 0.25}, {0.0, 0.1}};

int index_of(const char* const* names, int count, const std::string& text) {
  for (int i = 0; i < count; ++i)
    if (text == names[i]) return i;
  return -1;
}
}  // namespace

std::string complexity_name(Complexity complexity) {
  return ComplexityNames[static_cast<int>(complexity)];
}
std::string state_name(EmotionalState state) { return StateNames[static_cast<int>(state)]; }

std::string Scenario::name() const {
  return complexity_name(complexity) + "/" + state_name(state) + "/" + SpeedNames[speed_index];
}

double Scenario::speed_mps() const { return Speeds[speed_index]; }

std::uint64_t Scenario::contributions_per_cycle() const {
  constexpr std::uint64_t Mopc[] = {500'000, 1'000'000, 2'000'000};
  return Mopc[static_cast<int>(complexity)];
}

int Scenario::required_mops() const {
  return RequiredMops[static_cast<int>(complexity)][static_cast<int>(state)][speed_index];
}

double Scenario::budget_s() const {
  return static_cast<double>(contributions_per_cycle()) / (required_mops() * 1e6);
}

double Scenario::epsilon_low() const { return EpsilonBands[static_cast<int>(state)][0]; }
double Scenario::epsilon_high() const { return EpsilonBands[static_cast<int>(state)][1]; }
double Scenario::attention_cycle_s() const { return budget_s() / epsilon_high(); }

Scenario parse_scenario(const std::string& name) {
  const auto bad = [&name]() {
    return std::invalid_argument(
        "scenario '" + name +
        "' is not complexity/state/speed with complexity simple|normal|complex, state "
        "stressed|normal|relaxed, speed 0.1|1.0|2.0 (e.g. complex/relaxed/2.0)");
  };
  const std::size_t a = name.find('/');
  const std::size_t b = a == std::string::npos ? a : name.find('/', a + 1);
  if (b == std::string::npos || name.find('/', b + 1) != std::string::npos) throw bad();
  Scenario s;
  const int c = index_of(ComplexityNames, 3, name.substr(0, a));
  const int st = index_of(StateNames, 3, name.substr(a + 1, b - a - 1));
  std::string speed = name.substr(b + 1);
  if (speed == "1") speed = "1.0";
  if (speed == "2") speed = "2.0";
  const int sp = index_of(SpeedNames, 3, speed);
  if (c < 0 || st < 0 || sp < 0) throw bad();
  s.complexity = static_cast<Complexity>(c);
  s.state = static_cast<EmotionalState>(st);
  s.speed_index = sp;
  return s;
}

std::vector<Scenario> all_scenarios() {
  std::vector<Scenario> all;
  for (int c = 0; c < 3; ++c)
    for (int st = 0; st < 3; ++st)
      for (int sp = 0; sp < 3; ++sp)
        all.push_back(Scenario{static_cast<Complexity>(c), static_cast<EmotionalState>(st), sp});
  return all;
}

}  // namespace emo::paper
