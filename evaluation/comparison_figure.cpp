// SPDX-License-Identifier: Apache-2.0
#include "evaluation/comparison_figure.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "evaluation/printf_text.hpp"

namespace emo::evaluation {

namespace {

// The paper's figure order: Fig. 18 simple/relaxed, 19 simple/normal, 20 simple/stressed, ...
constexpr paper::Complexity PanelRows[] = {paper::Complexity::Simple, paper::Complexity::Normal,
                                           paper::Complexity::Complex};
constexpr paper::EmotionalState PanelColumns[] = {
    paper::EmotionalState::Relaxed, paper::EmotionalState::Normal, paper::EmotionalState::Stressed};

std::string number(double v, const char* fmt = "%.4g") { return printf_text(v, fmt); }

// Writes the drawing commands once; the script runs them for each terminal.
void draw_panels(std::ostringstream& gp, const ComparisonReport& report) {
  gp << "set multiplot layout 3,3 title \"Capacity (bars) against each speed's required MOPS "
        "(lines): "
        "hatched = the paper's figure, solid = measured here (log scale)\" font \",13\"\n";
  int figure = 18;
  int panel = 0;
  for (paper::Complexity complexity : PanelRows) {
    for (paper::EmotionalState state : PanelColumns) {
      std::vector<std::size_t> scenarios;
      for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
        if (report.scenarios[s].complexity == complexity && report.scenarios[s].state == state)
          scenarios.push_back(s);
      }
      gp << "unset arrow\nunset label\n";
      gp << "set title \"Fig. " << figure++ << ": " << paper::complexity_name(complexity)
         << " problem, " << paper::state_name(state) << " agent\"\n";
      for (std::size_t s : scenarios) {
        const paper::Scenario& sc = report.scenarios[s];
        gp << "set arrow from graph 0, first " << sc.required_mops() << " to graph 1, first "
           << sc.required_mops() << " nohead dt 2 lw 1.5 lc rgb \"#d62728\" front\n";
        gp << "set label \"" << number(sc.speed_mps(), "%.1f") << " m/s: " << sc.required_mops()
           << "\" at graph 0.99, first " << sc.required_mops()
           << " right offset 0,0.45 font \",8\" tc rgb \"#d62728\" front\n";
      }
      gp << "plot $P" << panel
         << "_paper using 1:3:(0.7):4:xtic(2) with boxes fs pattern 4 lc rgb variable "
            "notitle, \\\n"
         << "     $P" << panel
         << "_measured using 1:3:(0.7):4:xtic(2) with boxes fs solid 0.85 lc rgb variable "
            "notitle, \\\n"
         << "     $P" << panel
         << "_paper using 1:3:(sprintf(\"%.0f\",$3)) with labels offset 0,0.6 font \",8\" "
            "notitle, \\\n"
         << "     $P" << panel
         << "_measured using 1:3:(sprintf(\"%.1f\",$3)) with labels offset 0,0.6 font \",8\" "
            "notitle\n";
      ++panel;
    }
  }
  gp << "unset multiplot\n";
}

}  // namespace

std::string comparison_figure_gnuplot(const ComparisonReport& report,
                                      const std::vector<FigureBar>& bars,
                                      const std::string& png_path, const std::string& svg_path) {
  std::ostringstream gp;
  gp << "# Made by emoreport: the paper's Figs. 18-26 from the comparison report. Run: gnuplot "
        "THIS_FILE\n";
  int panel = 0;
  for (paper::Complexity complexity : PanelRows) {
    for (paper::EmotionalState state : PanelColumns) {
      std::ostringstream paper, measured;
      for (std::size_t b = 0; b < bars.size(); ++b) {
        const CapacityColumn& column = report.column(bars[b].column_key);
        double lowest = -1;
        for (std::size_t s = 0; s < report.scenarios.size(); ++s) {
          if (report.scenarios[s].complexity != complexity || report.scenarios[s].state != state)
            continue;
          lowest = lowest < 0 ? column.capacity_mops[s] : std::min(lowest, column.capacity_mops[s]);
        }
        std::string color = bars[b].color;
        color.erase(std::remove(color.begin(), color.end(), '#'), color.end());
        (column.measured ? measured : paper) << b << " \"" << bars[b].short_label << "\" "
                                             << number(lowest, "%.6g") << " 0x" << color << "\n";
      }
      // gnuplot refuses an empty datablock in plot, so each one holds at least a zero-height bar
      // off the axis.
      gp << "$P" << panel << "_paper << EOD\n"
         << (paper.str().empty() ? "-9 \"\" 1 0x000000\n" : paper.str()) << "EOD\n";
      gp << "$P" << panel << "_measured << EOD\n"
         << (measured.str().empty() ? "-9 \"\" 1 0x000000\n" : measured.str()) << "EOD\n";
      ++panel;
    }
  }
  // Room right of the bars for the requirement lines' labels.
  gp << "set style fill solid border -1\nset logscale y\nset yrange [1:500]\nset xrange [-0.6:"
     << number(bars.size() + 1.0) << "]\n"
     << "set ylabel \"MOPS\"\nset xtics rotate by -35 font \",8\" nomirror\nset grid ytics lc rgb "
        "\"#dddddd\"\n"
     << "set ytics (1, 3, 10, 30, 100, 300) nomirror\nset tmargin 2.5\nset bmargin 3.5\n";
  std::ostringstream panels;
  draw_panels(panels, report);
  gp << "set terminal pngcairo size 1500,1250 font \"DejaVu Sans,10\"\nset output \"" << png_path
     << "\"\n"
     << panels.str() << "set output\n";
  gp << "set terminal svg size 1500,1250 font \"DejaVu Sans,10\"\nset output \"" << svg_path
     << "\"\n"
     << panels.str() << "set output\n";
  return gp.str();
}

}  // namespace emo::evaluation
