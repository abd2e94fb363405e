// SPDX-License-Identifier: Apache-2.0
// The figure of the paper's Figs. 18-26: one panel per complexity x emotional state, the
// platforms' capacities as bars and each speed's required MOPS as a horizontal line, written as
// a self-contained gnuplot script (data inline) that draws a PNG and an SVG.
#pragma once

#include <string>
#include <vector>

#include "evaluation/comparison_table.hpp"

namespace emo::evaluation {

struct FigureBar {
  std::string column_key;   // a column of the report
  std::string short_label;  // under the bar
  std::string color;        // "#1f77b4"
};

// A panel's bar for a measured column is its lowest capacity over the panel's three scenarios
// (the figures of one complexity differ by a fraction of a percent; the lowest is the one a
// designer can count on). Throws std::out_of_range for a key the report lacks.
std::string comparison_figure_gnuplot(const ComparisonReport& report,
                                      const std::vector<FigureBar>& bars,
                                      const std::string& png_path, const std::string& svg_path);

}  // namespace emo::evaluation
