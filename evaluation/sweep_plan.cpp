// SPDX-License-Identifier: Apache-2.0
#include "evaluation/sweep_plan.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "evaluation/sweep_ceilings.hpp"
#include "paper/platform_presets.hpp"

namespace emo::evaluation {

double estimated_replica_cycles(const std::string& device, const std::string& link, int replicas,
                                std::uint64_t contributions, StreamForm form) {
  const auto& d = paper::find_device(device);
  const auto& l = paper::find_link(link);
  const double n = static_cast<double>(contributions);
  const double fmax_hz = paper::fmax_for(d, replicas).mhz * 1e6;
  const double compute_cycles = n / replicas;
  const double link_cycles = n / (link_ceiling_mops(l, form) * 1e6) * fmax_hz;
  return std::max(compute_cycles, link_cycles) * replicas;
}

std::vector<SweepPoint> plan_sweep(const SweepPlanRule& rule) {
  if (rule.devices.empty() || rule.links.empty() || rule.forms.empty() ||
      rule.replica_counts.empty()) {
    throw std::invalid_argument(
        "plan_sweep: the rule names no device, link, stream form or replica count");
  }
  if (rule.contributions > rule.full_contributions) {
    throw std::invalid_argument("plan_sweep: a cycle of " + std::to_string(rule.contributions) +
                                " contributions is larger than the full one (" +
                                std::to_string(rule.full_contributions) + ")");
  }
  const std::uint64_t contributions =
      rule.contributions > 0 ? rule.contributions : rule.full_contributions;
  std::vector<SweepPoint> points;
  for (const auto& device : rule.devices) {
    paper::find_device(device);
    for (const auto& link : rule.links) {
      paper::find_link(link);
      for (StreamForm form : rule.forms) {
        for (int r : rule.replica_counts) {
          if (r < 1) throw std::invalid_argument("plan_sweep: replica counts start at 1");
          SweepPoint p;
          p.device = device;
          p.link = link;
          p.form = form;
          p.replicas = r;
          p.contributions = contributions;
          p.full_size = contributions == rule.full_contributions;
          p.estimated_replica_cycles =
              estimated_replica_cycles(device, link, r, contributions, form);
          points.push_back(std::move(p));
        }
      }
    }
  }
  return points;
}

}  // namespace emo::evaluation
