// SPDX-License-Identifier: Apache-2.0
#include "evaluation/cosim_json.hpp"

// Boost 1.74's JSON parser pulls in the old global bind placeholders and warns unless asked for
// them.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <stdexcept>

namespace emo::evaluation {

CosimPoint read_cosim_json(const std::string& path) {
  namespace pt = boost::property_tree;
  pt::ptree root;
  try {
    pt::read_json(path, root);
  } catch (const pt::json_parser_error& e) {
    throw std::runtime_error(path + ": not an emocosim JSON report: " + e.what());
  }
  try {
    CosimPoint p;
    p.scenario = root.get<std::string>("scenario", "");
    p.device = root.get<std::string>("device");
    p.link = root.get<std::string>("link");
    p.replicas = root.get<int>("replicas");
    p.stream = root.get<std::string>("stream", "paper");
    // null for a run of a trace file, which has no seed of its own.
    const std::string seed_text = root.get<std::string>("seed", "null");
    p.seeded = seed_text != "null";
    p.seed = p.seeded ? root.get<std::uint64_t>("seed") : 0;
    p.fmax_mhz = root.get<double>("fmax_mhz");
    p.fmax_extrapolated = root.get<bool>("fmax_extrapolated");
    p.link_ceiling_mops = root.get<double>("link_ceiling_mops");
    p.compact_link_ceiling_mops = root.get<double>("compact_link_ceiling_mops", 0);
    p.ok = root.get<bool>("ok");
    p.error = root.get<std::string>("error", "");
    p.wall_s = root.get<double>("wall_s", 0);
    const auto& cycles = root.get_child("cycles");
    if (cycles.empty()) throw std::runtime_error(path + ": the report has no cycle");
    const pt::ptree& c = cycles.front().second;
    p.emotions = c.get<std::uint64_t>("emotions");
    p.contributions = c.get<std::uint64_t>("contributions");
    p.beats = c.get<std::uint64_t>("beats");
    p.stream_bytes = c.get<std::uint64_t>("stream_bytes");
    p.form = c.get<std::string>("form", "paper");
    p.processor_cycles = c.get<std::uint64_t>("processor_cycles");
    p.mismatched = c.get<std::uint64_t>("mismatched");
    p.t_e_s = c.get<double>("t_e_s");
    p.budget_s = c.get<double>("budget_s");
    p.mops = c.get<double>("mops");
    p.budget_met = c.get<bool>("budget_met");
    p.slot_utilization = c.get<double>("slot_utilization");
    p.scheduler_utilization = c.get<double>("scheduler_utilization");
    p.link_utilization = c.get<double>("link_utilization");
    const std::string cycle_error = c.get<std::string>("error", "");
    if (p.error.empty()) p.error = cycle_error;
    return p;
  } catch (const pt::ptree_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

CosimPoint read_reused_cosim_json(const std::string& path, const CosimSettings& expected) {
  const CosimPoint p = read_cosim_json(path);
  auto refuse = [&](const std::string& what, const std::string& has, const std::string& wanted) {
    throw std::invalid_argument(path + ": reused report made with " + what + " " + has +
                                ", this run asks for " + wanted +
                                " (delete it, or run without --reuse)");
  };
  if (p.scenario != expected.scenario) refuse("scenario", p.scenario, expected.scenario);
  if (p.device != expected.device) refuse("device", p.device, expected.device);
  if (p.link != expected.link) refuse("link", p.link, expected.link);
  if (p.replicas != expected.replicas)
    refuse("replicas", std::to_string(p.replicas), std::to_string(expected.replicas));
  if (p.stream != expected.stream) refuse("stream", p.stream, expected.stream);
  if (!p.seeded) refuse("a trace file", "(no seed)", "seed " + std::to_string(expected.seed));
  if (p.seed != expected.seed)
    refuse("seed", std::to_string(p.seed), std::to_string(expected.seed));
  return p;
}

}  // namespace emo::evaluation
