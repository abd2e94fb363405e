#include "evaluation/sweep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "evaluation/sweep_ceilings.hpp"
#include "paper/platform_presets.hpp"

namespace emo::evaluation {

double estimated_replica_cycles(const std::string& device, const std::string& link, int replicas,
                                std::uint64_t contributions) {
  const auto& d = paper::find_device(device);
  const auto& l = paper::find_link(link);
  const double n = static_cast<double>(contributions);
  const double fmax_hz = paper::fmax_for(d, replicas).mhz * 1e6;
  const double compute_cycles = n / replicas;
  const double link_cycles = n / (link_ceiling_mops(l) * 1e6) * fmax_hz;
  return std::max(compute_cycles, link_cycles) * replicas;
}

std::vector<SweepPoint> plan_sweep(const SweepPlanRule& rule) {
  if (rule.devices.empty() || rule.links.empty() || rule.replica_counts.empty()) {
    throw std::invalid_argument("plan_sweep: the rule names no device, link or replica count");
  }
  if (rule.replica_cycle_cap <= 0) throw std::invalid_argument("plan_sweep: the replica-cycle cap must be positive");
  std::vector<SweepPoint> points;
  for (const auto& device : rule.devices) {
    const int capacity = paper::find_device(device).max_replicas;
    for (const auto& link : rule.links) {
      paper::find_link(link);
      for (int r : rule.replica_counts) {
        if (r < 1) throw std::invalid_argument("plan_sweep: replica counts start at 1");
        const bool always_full =
            std::any_of(rule.always_full.begin(), rule.always_full.end(), [&](const SweepPlanRule::FullSizeRange& f) {
              return (f.device.empty() || f.device == device) && f.link == link && r >= f.from_replicas &&
                     r <= (f.up_to_replicas > 0 ? f.up_to_replicas : capacity);
            });
        SweepPoint p;
        p.device = device;
        p.link = link;
        p.replicas = r;
        const double full_cost = estimated_replica_cycles(device, link, r, rule.full_contributions);
        if (full_cost <= rule.replica_cycle_cap || always_full) {
          p.contributions = rule.full_contributions;
        } else {
          // Scaled to the cap, in whole thousands, never under the floor nor over full size.
          const double scaled = static_cast<double>(rule.full_contributions) * rule.replica_cycle_cap / full_cost;
          const auto thousands = static_cast<std::uint64_t>(std::floor(scaled / 1000.0)) * 1000;
          p.contributions = std::min(rule.full_contributions, std::max(rule.min_contributions, thousands));
        }
        p.full_size = p.contributions == rule.full_contributions;
        p.estimated_replica_cycles = estimated_replica_cycles(device, link, r, p.contributions);
        points.push_back(std::move(p));
      }
    }
  }
  return points;
}

}  // namespace emo::evaluation
