// SPDX-License-Identifier: Apache-2.0
// What the paper says about the comparison (§5, Figs. 18-26, Table 9; docs/design.md §8), as data:
// the five platforms' capacities, its summary counts, and every sentence of §5 that says which
// platform solves which scenario, so that the report can check each one against Table 4, the
// paper's own capacities and our measurements instead of restating them.
#pragma once

#include <string>
#include <vector>

namespace emo::paper {

enum class PaperPlatform { SingleCore, StratixIII, DualCore, QuadCore, StratixIV };

struct PaperPlatformFigure {
  PaperPlatform platform;
  std::string key;    // "single", "stratix3", "dual", "quad", "stratix4"
  std::string label;  // "Single core"
  double capacity_mops;
  std::string where;  // where the paper gives the figure
};

// In the order of the paper's bars: single 25, Stratix III 40, dual 46, quad 91, Stratix IV 208.
const std::vector<PaperPlatformFigure>& paper_platforms();
const PaperPlatformFigure& paper_platform(PaperPlatform platform);

struct PaperSummaryCount {
  PaperPlatform platform;
  int solved;
  int percent;  // as the paper rounds it
  std::string quote;
};
// Quad core 24 of 27 (89 %), single core 15 (55 %), Stratix IV all 27.
const std::vector<PaperSummaryCount>& paper_summary();

// One assertion of the text: `platform` solves (or not) `scenario`.
struct ClaimAssertion {
  PaperPlatform platform;
  std::string scenario;  // "complex/stressed/2.0"
  bool solves;
};

struct TextClaim {
  std::string quote;  // the sentence, shortened
  std::vector<ClaimAssertion> assertions;
};
// Every platform/scenario statement of §5, in the paper's order.
const std::vector<TextClaim>& paper_text_claims();

// Numbers the text quotes that differ from Table 4, and why it matters (or not).
struct QuotedFigure {
  std::string scenario;
  double quoted_mops;
  std::string quote;
};
const std::vector<QuotedFigure>& paper_quoted_requirements();

}  // namespace emo::paper
