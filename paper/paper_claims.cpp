// SPDX-License-Identifier: Apache-2.0
#include "paper/paper_claims.hpp"

#include <stdexcept>

namespace emo::paper {

namespace {
using P = PaperPlatform;
constexpr P AllPlatforms[] = {P::SingleCore, P::StratixIII, P::DualCore, P::QuadCore, P::StratixIV};

// Every platform asserted to solve (or not) each scenario of a list.
std::vector<ClaimAssertion> every(std::initializer_list<P> platforms,
                                  std::initializer_list<const char*> scenarios, bool solves) {
  std::vector<ClaimAssertion> out;
  for (const char* s : scenarios) {
    for (P p : platforms) out.push_back({p, s, solves});
  }
  return out;
}
std::vector<ClaimAssertion> all_platforms(std::initializer_list<const char*> scenarios) {
  std::vector<ClaimAssertion> out;
  for (const char* s : scenarios) {
    for (P p : AllPlatforms) out.push_back({p, s, true});
  }
  return out;
}
std::vector<ClaimAssertion> join(std::vector<ClaimAssertion> a,
                                 const std::vector<ClaimAssertion>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
}  // namespace

const std::vector<PaperPlatformFigure>& paper_platforms() {
  static const std::vector<PaperPlatformFigure> platforms = {
      {P::SingleCore, "single", "Single core", 25, "§5 ('single-core (max. 25MOPS)'), Figs. 18-26"},
      {P::StratixIII, "stratix3", "Stratix III", 40, "Table 9 (Ethernet 10 Gb/s: 40 MOPS), §4.2.2"},
      {P::DualCore, "dual", "Dual core", 46, "§5 ('a Dual-Core reaches 46MOPS', Fig. 18)"},
      {P::QuadCore, "quad", "Quad core", 91,
       "§5 ('a Quad-core performs 91MOPS', Fig. 18; 3.64 x single)"},
      {P::StratixIV, "stratix4", "Stratix IV", 208, "Table 9 (PCIe 40 Gb/s: 208 MOPS), Fig. 18"},
  };
  return platforms;
}

const PaperPlatformFigure& paper_platform(PaperPlatform platform) {
  for (const auto& p : paper_platforms()) {
    if (p.platform == platform) return p;
  }
  throw std::logic_error("paper_platform: unknown platform");
}

const std::vector<PaperSummaryCount>& paper_summary() {
  static const std::vector<PaperSummaryCount> summary = {
      {P::QuadCore, 24, 89,
       "Using Quad-Core ... from the 27 proposed applications about 89% can be solved."},
      {P::SingleCore, 15, 55, "using the original implementation only 55 % can be tackled."},
      {P::StratixIV, 27, 100, "Stratix IV can tackle every situation (docs/design.md §8: all 27)."},
  };
  return summary;
}

const std::vector<TextClaim>& paper_text_claims() {
  static const std::vector<TextClaim> claims = {
      {"(simple, relaxed) at 2 m/s (51 MOPS): only Quad-Core and Stratix IV can solve it; at 0.1 "
       "m/s all the "
       "considered processors can.",
       join(join(every({P::QuadCore, P::StratixIV}, {"simple/relaxed/2.0"}, true),
                 every({P::SingleCore, P::StratixIII, P::DualCore}, {"simple/relaxed/2.0"}, false)),
            all_platforms({"simple/relaxed/0.1"}))},
      {"All the platforms can solve simple problems with a stressed or normal agent at any speed.",
       all_platforms({"simple/stressed/0.1", "simple/stressed/1.0", "simple/stressed/2.0",
                      "simple/normal/0.1", "simple/normal/1.0", "simple/normal/2.0"})},
      {"With a relaxed agent, single-core can only support the application at the lowest speed "
       "(0.1 m/s).",
       join(every({P::SingleCore}, {"simple/relaxed/0.1"}, true),
            every({P::SingleCore}, {"simple/relaxed/1.0", "simple/relaxed/2.0"}, false))},
      {"Stratix III and Dual-Core solve the problem at low and medium speeds, while Stratix IV can "
       "afford it even "
       "at the maximum speed.",
       join(join(every({P::StratixIII, P::DualCore}, {"simple/relaxed/0.1", "simple/relaxed/1.0"},
                       true),
                 every({P::StratixIII, P::DualCore}, {"simple/relaxed/2.0"}, false)),
            every({P::StratixIV}, {"simple/relaxed/2.0"}, true))},
      {"Normal problems, stressed agent: all the evaluated processors can solve the applications "
       "at any speed.",
       all_platforms({"normal/stressed/0.1", "normal/stressed/1.0", "normal/stressed/2.0"})},
      {"Normal agent: only the single-core fails to solve the problems at the maximum speed.",
       join(join(all_platforms({"normal/normal/0.1", "normal/normal/1.0"}),
                 every({P::SingleCore}, {"normal/normal/2.0"}, false)),
            every({P::StratixIII, P::DualCore, P::QuadCore, P::StratixIV}, {"normal/normal/2.0"},
                  true))},
      {"A relaxed agent can solve the applications by using Stratix III, Dual-Core, Quad-Core and "
       "Stratix IV at "
       "0.1 m/s.",
       every({P::StratixIII, P::DualCore, P::QuadCore, P::StratixIV}, {"normal/relaxed/0.1"},
             true)},
      {"If the speed is increased to 1 m/s only Quad-Core and Stratix IV can solve the problems.",
       join(every({P::QuadCore, P::StratixIV}, {"normal/relaxed/1.0"}, true),
            every({P::SingleCore, P::StratixIII, P::DualCore}, {"normal/relaxed/1.0"}, false))},
      {"Finally, at 2 m/s only Stratix IV can tackle the situation.",
       join(every({P::StratixIV}, {"normal/relaxed/2.0"}, true),
            every({P::SingleCore, P::StratixIII, P::DualCore, P::QuadCore}, {"normal/relaxed/2.0"},
                  false))},
      {"Complex problems, stressed agent: at low and medium speeds all solutions solve the "
       "applications.",
       all_platforms({"complex/stressed/0.1", "complex/stressed/1.0"})},
      {"At the maximum speed, only Dual-core, Quad-core and Stratix IV are applicable.",
       join(every({P::DualCore, P::QuadCore, P::StratixIV}, {"complex/stressed/2.0"}, true),
            every({P::SingleCore, P::StratixIII}, {"complex/stressed/2.0"}, false))},
      {"For a normal agent, at the minimum speed all solutions are valid.",
       all_platforms({"complex/normal/0.1"})},
      {"At 1 m/s a single-core cannot solve the situation.",
       every({P::SingleCore}, {"complex/normal/1.0"}, false)},
      {"Increasing the speed to 2 m/s only Quad-Core and Stratix IV can solve the applications.",
       join(every({P::QuadCore, P::StratixIV}, {"complex/normal/2.0"}, true),
            every({P::SingleCore, P::StratixIII, P::DualCore}, {"complex/normal/2.0"}, false))},
      {"If the agent is relaxed, at the minimum speed, only Quad-core and Stratix IV are adequate "
       "solutions.",
       join(every({P::QuadCore, P::StratixIV}, {"complex/relaxed/0.1"}, true),
            every({P::SingleCore, P::StratixIII, P::DualCore}, {"complex/relaxed/0.1"}, false))},
      {"Increasing the speed more than 1 m/s causes that only Stratix IV is a valid solution.",
       join(every({P::StratixIV}, {"complex/relaxed/1.0", "complex/relaxed/2.0"}, true),
            every({P::SingleCore, P::StratixIII, P::DualCore, P::QuadCore},
                  {"complex/relaxed/1.0", "complex/relaxed/2.0"}, false))},
      {"Stratix III could be applied to solve problems (e.g., complex problem and normal agent at "
       "1m/s - 38MOPS).",
       every({P::StratixIII}, {"complex/normal/1.0"}, true)},
      {"Dual-Core can be used to solve some problems that Stratix III cannot solve, such as the "
       "complex problem and "
       "normal agent at 1m/s (33MOPS).",
       join(every({P::DualCore}, {"complex/normal/1.0"}, true),
            every({P::StratixIII}, {"complex/normal/1.0"}, false))},
  };
  return claims;
}

const std::vector<QuotedFigure>& paper_quoted_requirements() {
  static const std::vector<QuotedFigure> quoted = {
      {"complex/normal/1.0", 38,
       "Stratix III ... (e.g., complex problem and normal agent at 1m/s -38MOPS)"},
      {"complex/relaxed/0.1", 50, "complex problem and relaxed robot -min. 50MOPS"},
  };
  return quoted;
}

}  // namespace emo::paper
