// SPDX-License-Identifier: Apache-2.0
// A co-simulated sweep point beside its ceilings, and the sweep's CSV and figure.
#pragma once

#include <string>
#include <vector>

#include "evaluation/cosim_json.hpp"
#include "evaluation/sweep_ceilings.hpp"
#include "evaluation/sweep_plan.hpp"

namespace emo::evaluation {

struct SweepResult {
  SweepPoint point;
  CosimPoint measured;
  Ceilings ceilings;  // compute at the schedule's slot utilization of this point's cycle
  // measured MOPS <= both ceilings (a relative 1e-9 for the printing of doubles)
  bool under_both() const;
  double fraction_of_lower() const { return measured.mops / ceilings.lower_mops(); }
  // Bytes the stream spent per contribution (24 B of operands or the compact 5 B, plus a flag bit
  // per slot, the header and the queue table), and the link's rate at that cost: what a link-bound
  // point can reach.
  double stream_bytes_per_contribution() const;
  double framed_link_mops() const;
  // measured / min(compute ceiling, framed link rate): how close a point comes to what its
  // processor and its link, with the stream's real framing, allow.
  double fraction_of_framed_lower() const;
};

// The ceilings of a co-simulated point, with the utilization its schedule achieved.
SweepResult evaluate_sweep_point(const SweepPoint& point, const CosimPoint& measured);

// device,link,stream,replicas,device_max_replicas,contributions,full_size,fmax_mhz,fmax_extrapolated,
// slot_utilization,compute_ceiling_mops,link_ceiling_mops,bound,measured_mops,fraction_of_lower,
// under_both,t_e_ms,processor_cycles,link_utilization,stream_bytes_per_contribution,
// framed_link_mops,fraction_of_framed_lower,wall_s
std::string sweep_csv(const std::vector<SweepResult>& results);

// One panel per device x link: measured MOPS against R beside the compute ceiling curve and the
// link ceiling, open markers where Fmax is extrapolated, triangles for reduced-size cycles, a
// line where the configuration turns link-bound and one at the device's capacity.
std::string sweep_figure_gnuplot(const std::vector<SweepResult>& results,
                                 const std::string& png_path, const std::string& svg_path,
                                 const std::string& subtitle);

}  // namespace emo::evaluation
