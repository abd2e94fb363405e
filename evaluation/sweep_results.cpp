// SPDX-License-Identifier: Apache-2.0
#include "evaluation/sweep_results.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <type_traits>

#include "core/link_stream_layout.hpp"
#include "evaluation/printf_text.hpp"
#include "paper/platform_presets.hpp"

namespace emo::evaluation {

namespace {
std::string num(double v, const char* fmt = "%.6g") { return printf_text(v, fmt); }
}  // namespace

bool SweepResult::under_both() const {
  const double tolerance = 1e-9;
  return measured.mops <= ceilings.compute_mops * (1 + tolerance) &&
         measured.mops <= ceilings.link_mops * (1 + tolerance);
}

double SweepResult::stream_bytes_per_contribution() const {
  return measured.contributions ? static_cast<double>(measured.stream_bytes) /
                                      static_cast<double>(measured.contributions)
                                : 0.0;
}

double SweepResult::framed_link_mops() const {
  const double bytes = stream_bytes_per_contribution();
  return bytes > 0 ? ceilings.link_mops * link_bytes_per_contribution(point.form) / bytes : 0.0;
}

double SweepResult::fraction_of_framed_lower() const {
  const double framed = framed_link_mops();
  const double lower =
      framed > 0 && framed < ceilings.compute_mops ? framed : ceilings.compute_mops;
  return measured.mops / lower;
}

SweepResult evaluate_sweep_point(const SweepPoint& point, const CosimPoint& measured) {
  SweepResult r;
  r.point = point;
  r.measured = measured;
  r.ceilings = ceilings_for(paper::find_device(point.device), paper::find_link(point.link),
                            point.replicas, measured.scheduler_utilization, point.form);
  return r;
}

std::string sweep_csv(const std::vector<SweepResult>& results) {
  std::ostringstream csv;
  csv << "device,link,stream,replicas,device_max_replicas,contributions,full_size,fmax_mhz,fmax_"
         "extrapolated,"
         "slot_utilization,compute_ceiling_mops,link_ceiling_mops,bound,measured_mops,fraction_of_"
         "lower,under_both,"
         "t_e_ms,processor_cycles,link_utilization,stream_bytes_per_contribution,framed_link_mops,"
         "fraction_of_framed_lower,wall_s\n";
  for (const auto& r : results) {
    csv << r.point.device << "," << r.point.link << "," << stream_form_name(r.point.form) << ","
        << r.point.replicas << "," << paper::find_device(r.point.device).max_replicas << ","
        << r.point.contributions << "," << (r.point.full_size ? 1 : 0) << ","
        << num(r.ceilings.fmax_mhz, "%.4f") << "," << (r.ceilings.fmax_extrapolated ? 1 : 0) << ","
        << num(r.measured.scheduler_utilization, "%.6f") << ","
        << num(r.ceilings.compute_mops, "%.3f") << "," << num(r.ceilings.link_mops, "%.3f") << ","
        << bound_name(r.ceilings.bound()) << "," << num(r.measured.mops, "%.3f") << ","
        << num(r.fraction_of_lower(), "%.5f") << "," << (r.under_both() ? 1 : 0) << ","
        << num(r.measured.t_e_s * 1e3, "%.6f") << "," << r.measured.processor_cycles << ","
        << num(r.measured.link_utilization, "%.4f") << ","
        << num(r.stream_bytes_per_contribution(), "%.4f") << ","
        << num(r.framed_link_mops(), "%.3f") << "," << num(r.fraction_of_framed_lower(), "%.5f")
        << "," << num(r.measured.wall_s, "%.2f") << "\n";
  }
  return csv.str();
}

namespace {

// One device x link panel: its data blocks (one a stream form) into `gp`, what draws them into
// `draw`.
void sweep_panel(std::ostream& gp, std::ostream& draw, const std::vector<SweepResult>& results,
                 const std::vector<StreamForm>& forms, const std::string& device,
                 const std::string& link, int panel) {
  auto colour = [](StreamForm f) { return f == StreamForm::Paper ? "#000000" : "#2ca02c"; };
  auto link_colour = [](StreamForm f) { return f == StreamForm::Paper ? "#d62728" : "#2ca02c"; };
  const int capacity = paper::find_device(device).max_replicas;
  const bool any_reduced = std::any_of(results.begin(), results.end(),
                                       [](const SweepResult& r) { return !r.point.full_size; });
  draw << "unset arrow\nunset label\nset title \"" << device << " + " << link << "\"\n";
  draw << "set arrow from " << capacity << ", graph 0 to " << capacity
       << ", graph 1 nohead dt 3 lc rgb \"#555555\"\n";
  std::string plots;
  for (std::size_t f = 0; f < forms.size(); ++f) {
    const StreamForm form = forms[f];
    std::vector<const SweepResult*> rs;
    for (const auto& r : results) {
      if (r.point.device == device && r.point.link == link && r.point.form == form)
        rs.push_back(&r);
    }
    std::sort(rs.begin(), rs.end(),
              [](auto a, auto b) { return a->point.replicas < b->point.replicas; });
    // columns: R compute link measured point_type framed_link
    const std::string block = "$S" + std::to_string(panel) + "_" + stream_form_name(form);
    gp << block << " << EOD\n";
    int first_link_bound = 0;
    for (const SweepResult* r : rs) {
      // gnuplot point types 7/6: filled/open circle (full size), 9/8: filled/open triangle
      // (reduced).
      const int type = r->point.full_size ? (r->ceilings.fmax_extrapolated ? 6 : 7)
                                          : (r->ceilings.fmax_extrapolated ? 8 : 9);
      gp << r->point.replicas << " " << num(r->ceilings.compute_mops) << " "
         << num(r->ceilings.link_mops) << " " << num(r->measured.mops) << " " << type << " "
         << num(r->framed_link_mops()) << "\n";
      if (!first_link_bound && r->ceilings.bound() == Bound::Link)
        first_link_bound = r->point.replicas;
    }
    if (rs.empty()) gp << "1 1 1 1 7 1\n";
    gp << "EOD\n";
    const double y = 0.96 - 0.07 * static_cast<double>(f);
    const std::string name = stream_form_name(form);
    if (first_link_bound) {
      draw << "set arrow from " << first_link_bound << ", graph " << y - 0.03 << " to "
           << first_link_bound << ", graph " << y - 0.14
           << " head filled size screen 0.008,20 lc rgb \"" << link_colour(form) << "\" lw 1.5\n"
           << "set label \"" << name << ": link-bound from R=" << first_link_bound << "\" at "
           << first_link_bound << ", graph " << y << " center font \",8\" tc rgb \""
           << link_colour(form) << "\"\n";
    } else {
      draw << "set label \"" << name << ": compute-bound throughout\" at graph 0.5, graph " << y
           << " center font \",8\" tc rgb \"" << link_colour(form) << "\"\n";
    }
    if (f == 0)
      plots += block + " using 1:2 with lines lw 2 lc rgb \"#1f77b4\" title \"compute\", \\\n     ";
    plots += block + " using 1:3 with lines lw 2 dt 2 lc rgb \"" + link_colour(form) +
             "\" title \"link, " + name + "\", \\\n     " + block +
             " using 1:6 with lines lw 1 dt 3 lc rgb \"#ff7f0e\" notitle, \\\n     " + block +
             " using 1:4:5 with points pt variable ps 1.1 lc rgb \"" + colour(form) +
             "\" notitle, \\\n     ";
  }
  draw << "plot " << plots << "NaN with points pt 7 lc rgb \"#000000\" title \"co-sim, full size\""
       << (any_reduced ? ", \\\n     NaN with points pt 9 lc rgb \"#000000\" title \"co-sim, "
                         "reduced cycle\""
                       : "")
       << "\n";
}

// Each value of `key` over the results, in the order the results first name it.
template <class Key>
auto first_seen(const std::vector<SweepResult>& results, Key key) {
  std::vector<std::decay_t<decltype(key(results.front()))>> seen;
  for (const auto& r : results) {
    if (std::find(seen.begin(), seen.end(), key(r)) == seen.end()) seen.push_back(key(r));
  }
  return seen;
}

}  // namespace

std::string sweep_figure_gnuplot(const std::vector<SweepResult>& results,
                                 const std::string& png_path, const std::string& svg_path,
                                 const std::string& subtitle) {
  // Panels in the order the results first name each device and link.
  const auto devices = first_seen(results, [](const SweepResult& r) { return r.point.device; });
  const auto links = first_seen(results, [](const SweepResult& r) { return r.point.link; });
  std::ostringstream gp, draw;
  gp << "# Made by emosweep: the replica sweep. Run: gnuplot THIS_FILE\n";
  int max_r = 1;
  double y_max = 10, y_min = 1e9;
  const bool any_reduced = std::any_of(results.begin(), results.end(),
                                       [](const SweepResult& r) { return !r.point.full_size; });
  for (const auto& r : results) {
    max_r = std::max(max_r, r.point.replicas);
    y_max = std::max({y_max, r.ceilings.compute_mops, r.ceilings.link_mops});
    y_min = std::min({y_min, r.measured.mops > 0 ? r.measured.mops : y_min, r.ceilings.link_mops});
  }
  draw << "set multiplot layout " << devices.size() << "," << links.size()
       << " title \"Replica sweep: co-simulated MOPS (points; black: the paper's 24 B stream, "
          "green: the compact 5 B one) "
          "under the compute ceiling R x Fmax(R) x utilization (solid) and each form's link "
          "ceiling (dashed; dotted: at "
          "the bytes the stream really spent). "
       << subtitle << "\\n"
       << (any_reduced ? "circle: full-size cycle, triangle: reduced cycle"
                       : "every point on a full-size cycle")
       << "; filled: Fmax from the paper's Tables 7/8 "
          "(measured or interpolated), open: extrapolated; grey dotted: the device's capacity; "
          "arrow: first "
          "link-bound R\" font \",11\"\n";
  // Each stream form its own data, drawn in its own colour; the compact form's link ceiling is
  // what its points run into.
  const auto forms = first_seen(results, [](const SweepResult& r) { return r.point.form; });
  int panel = 0;
  for (const auto& device : devices) {
    for (const auto& link : links) sweep_panel(gp, draw, results, forms, device, link, panel++);
  }
  draw << "unset multiplot\n";
  gp << "set logscale y\nset yrange [" << num(std::max(1.0, y_min * 0.6)) << ":" << num(y_max * 1.6)
     << "]\n"
     << "set xrange [0.5:" << max_r + 0.5 << "]\nset xtics 1,1," << max_r << " font \",7\"\n"
     << "set xlabel \"replicas R\" font \",9\"\nset ylabel \"MOPS\" font \",9\"\nset grid lc rgb "
        "\"#dddddd\"\n"
     << "unset key\nset tmargin 2.5\n";
  const std::size_t width = std::max<std::size_t>(1900, 380 * links.size());
  gp << "set terminal pngcairo size " << width << ",900 font \"DejaVu Sans,9\"\nset output \""
     << png_path << "\"\n"
     << draw.str() << "set output\n";
  gp << "set terminal svg size " << width << ",900 font \"DejaVu Sans,9\"\nset output \""
     << svg_path << "\"\n"
     << draw.str() << "set output\n";
  return gp.str();
}

}  // namespace emo::evaluation
