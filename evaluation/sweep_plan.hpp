// Which points the replica sweep runs and on how large a cycle.
//
// A point's cost is the Verilated processor's: about one evaluation per replica per simulated
// processor cycle. A compute-bound point simulates N / R cycles (N contributions), a link-bound
// one t_e x Fmax = N x Fmax / link rate cycles, so a slow link at many replicas costs the most
// (Stratix III at 7 replicas behind 10 GbE: 11 M cycles for a full 2 M cycle). A link-bound
// point's throughput does not depend on the cycle's size beyond microseconds of fixed latency
// against milliseconds of t_e, so the plan runs a point at full size when its cost stays under a
// cap and scales its cycle down to fit the cap otherwise, recording the size it used.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace emo::evaluation {

struct SweepPlanRule {
  std::vector<std::string> devices;  // device presets
  std::vector<std::string> links;    // link presets
  std::vector<int> replica_counts;   // e.g. 1..16
  std::uint64_t full_contributions = 2'000'000;  // complex/relaxed/2.0's Mopc
  // Points whose full-size run would simulate more replica-cycles than this run a smaller cycle.
  double replica_cycle_cap = 0;
  // Points that stay at full size whatever they cost (the paper's platforms).
  struct FullSizeRange {
    std::string device;    // empty: every device
    std::string link;
    int up_to_replicas = 0;  // 0: the device's capacity
    int from_replicas = 1;
  };
  std::vector<FullSizeRange> always_full;
  std::uint64_t min_contributions = 100'000;
};

struct SweepPoint {
  std::string device, link;
  int replicas = 0;
  std::uint64_t contributions = 0;  // of the cycle the point simulates
  bool full_size = false;
  double estimated_replica_cycles = 0;  // at the size it runs
};

// Replica-cycles a point costs on a cycle of `contributions` (slot utilization taken as 1).
double estimated_replica_cycles(const std::string& device, const std::string& link, int replicas,
                                std::uint64_t contributions);

// Every device x link x replica count of the rule, in that order. Throws std::invalid_argument
// for an unknown preset (naming the known ones) or an empty rule.
std::vector<SweepPoint> plan_sweep(const SweepPlanRule& rule);

}  // namespace emo::evaluation
