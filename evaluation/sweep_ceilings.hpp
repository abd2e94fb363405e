// SPDX-License-Identifier: Apache-2.0
// The two ceilings a co-simulated sweep point must lie under (docs/design.md §4, §6): the
// processor's, R x Fmax(R) x slot utilization (one contribution per replica per cycle, Fmax from
// the paper's Tables 7/8, interpolated and extrapolated as paper/platform_presets says), and the
// link's contribution rate at the stream form's bytes per contribution (24 B in the paper's form, 5
// B and a flag bit in the compact one, core/link_stream_layout.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/link_stream_layout.hpp"
#include "paper/platform_presets.hpp"

namespace emo::evaluation {

// R x Fmax x utilization, in MOPS (Fmax in MHz, utilization in [0, 1]).
double compute_ceiling_mops(int replicas, double fmax_mhz, double utilization);
// The link preset's contribution rate at a stream form's bytes per contribution
// (core/link_stream_layout.hpp: the paper's 24 B, its flag bit left out as the paper counts, or the
// compact record and its flag bit), in MOPS.
double link_ceiling_mops(const paper::LinkPreset& link, StreamForm form = StreamForm::Paper);

enum class Bound { Compute, Link };

struct Ceilings {
  double fmax_mhz = 0;
  bool fmax_extrapolated = false;
  double compute_mops = 0;
  double link_mops = 0;

  double lower_mops() const { return compute_mops < link_mops ? compute_mops : link_mops; }
  // Which ceiling is the lower one: the configuration is link-bound once the link's is.
  Bound bound() const { return link_mops < compute_mops ? Bound::Link : Bound::Compute; }
};

Ceilings ceilings_for(const paper::DevicePreset& device, const paper::LinkPreset& link,
                      int replicas, double utilization, StreamForm form = StreamForm::Paper);

// The smallest replica count in [1, max_replicas] at which the configuration is link-bound, with
// utilization[r-1] the slot utilization at r replicas; 0 when it never is.
int first_link_bound_replicas(const paper::DevicePreset& device, const paper::LinkPreset& link,
                              int max_replicas, const std::vector<double>& utilization);

const char* bound_name(Bound bound);

}  // namespace emo::evaluation
