// SPDX-License-Identifier: Apache-2.0
// Which points the replica sweep runs, and what each costs.
//
// A point's cost is the Verilated processor's: about one evaluation per replica per simulated
// processor cycle. A compute-bound point simulates N / R cycles (N contributions), a link-bound
// one t_e x Fmax = N x Fmax / link rate cycles, so a slow link at many replicas costs the most
// (Stratix III at 7 replicas behind 10 GbE: 11 M cycles for a full 2 M cycle). Every point runs
// the same cycle size (the full 2 M of complex/relaxed/2.0 unless a quick sweep asks for less);
// the cost only orders the runs, costliest first, so that the job slots finish together.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/link_stream_layout.hpp"

namespace emo::evaluation {

struct SweepPlanRule {
  std::vector<std::string> devices;  // device presets
  std::vector<std::string> links;    // link presets
  std::vector<StreamForm> forms = {StreamForm::Paper};
  std::vector<int> replica_counts;               // e.g. 1..16
  std::uint64_t full_contributions = 2'000'000;  // complex/relaxed/2.0's Mopc
  std::uint64_t contributions = 0;               // the cycle every point runs; 0: full size
};

struct SweepPoint {
  std::string device, link;
  StreamForm form = StreamForm::Paper;
  int replicas = 0;
  std::uint64_t contributions = 0;      // of the cycle the point simulates
  bool full_size = false;               // contributions == the rule's full_contributions
  double estimated_replica_cycles = 0;  // at the size it runs
};

// Replica-cycles a point costs on a cycle of `contributions` (slot utilization taken as 1).
double estimated_replica_cycles(const std::string& device, const std::string& link, int replicas,
                                std::uint64_t contributions, StreamForm form = StreamForm::Paper);

// Every device x link x stream form x replica count of the rule, in that order, each on the rule's
// cycle size. Throws std::invalid_argument for an unknown preset (naming the known ones), an empty
// rule or a cycle larger than the full one.
std::vector<SweepPoint> plan_sweep(const SweepPlanRule& rule);

}  // namespace emo::evaluation
