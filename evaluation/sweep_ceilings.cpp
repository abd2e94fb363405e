// SPDX-License-Identifier: Apache-2.0
#include "evaluation/sweep_ceilings.hpp"

#include <stdexcept>

#include "core/link_stream_layout.hpp"

namespace emo::evaluation {

double compute_ceiling_mops(int replicas, double fmax_mhz, double utilization) {
  return static_cast<double>(replicas) * fmax_mhz * utilization;
}

double link_ceiling_mops(const paper::LinkPreset& link, StreamForm form) {
  return paper::link_contribution_rate(link, link_bytes_per_contribution(form)) / 1e6;
}

Ceilings ceilings_for(const paper::DevicePreset& device, const paper::LinkPreset& link,
                      int replicas, double utilization, StreamForm form) {
  const paper::FmaxEstimate fmax = paper::fmax_for(device, replicas);
  Ceilings c;
  c.fmax_mhz = fmax.mhz;
  c.fmax_extrapolated = fmax.extrapolated;
  c.compute_mops = compute_ceiling_mops(replicas, fmax.mhz, utilization);
  c.link_mops = link_ceiling_mops(link, form);
  return c;
}

int first_link_bound_replicas(const paper::DevicePreset& device, const paper::LinkPreset& link,
                              int max_replicas, const std::vector<double>& utilization) {
  if (static_cast<int>(utilization.size()) < max_replicas) {
    throw std::invalid_argument("first_link_bound_replicas: need a utilization for each of 1.." +
                                std::to_string(max_replicas) + " replicas");
  }
  for (int r = 1; r <= max_replicas; ++r) {
    if (ceilings_for(device, link, r, utilization[r - 1]).bound() == Bound::Link) return r;
  }
  return 0;
}

const char* bound_name(Bound bound) { return bound == Bound::Link ? "link" : "compute"; }

}  // namespace emo::evaluation
