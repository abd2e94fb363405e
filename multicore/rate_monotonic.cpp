// SPDX-License-Identifier: Apache-2.0
#include "multicore/rate_monotonic.hpp"

#include <algorithm>
#include <cmath>

namespace emo::multicore {

std::vector<std::uint32_t> rate_monotonic_order(const std::vector<PeriodicProcess>& processes) {
  std::vector<PeriodicProcess> sorted = processes;
  std::stable_sort(
      sorted.begin(), sorted.end(),
      [](const PeriodicProcess& a, const PeriodicProcess& b) { return a.period_s < b.period_s; });
  std::vector<std::uint32_t> order;
  order.reserve(sorted.size());
  for (const auto& p : sorted) order.push_back(p.process);
  return order;
}

int rate_monotonic_priority(double period_s, const std::vector<double>& periods, int lowest,
                            int highest) {
  std::vector<double> distinct = periods;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const auto shorter =
      std::lower_bound(distinct.begin(), distinct.end(), period_s) - distinct.begin();
  return std::max(lowest, highest - static_cast<int>(shorter));
}

double liu_layland_bound(std::size_t processes) {
  if (processes == 0) return 1.0;
  const double n = static_cast<double>(processes);
  return n * (std::pow(2.0, 1.0 / n) - 1.0);
}

}  // namespace emo::multicore
