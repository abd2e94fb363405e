// SPDX-License-Identifier: Apache-2.0
// emotrace: generate, inspect, convert and replay agent traces (build/emosched measures the
// stream scheduler on them). Every failure is one line on stderr; the exit codes are cli/'s.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "core/digest.hpp"
#include "golden/emotion_model.hpp"
#include "workload/agent/agent_simulator.hpp"
#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"
#include "workload/trace/number_text.hpp"
#include "workload/trace/trace_cycles.hpp"

namespace po = boost::program_options;
using namespace emo;
using namespace emo::workload;

namespace {

constexpr const char* Overview = R"(emotrace: agent traces for the emotion co-processor

usage: emotrace <command> [options]        emotrace <command> --help for its options

commands:
  scenarios     list the 27 scenarios of the paper's Table 4 (Mopc, MOPS, t_e budget, Ta)
  generate      run the agent simulator and record a trace (.bin, or .csv for one cycle)
  info          print a trace's header and per-cycle counts
  convert       binary <-> CSV (the format follows each file's extension)
  golden        bit-exact golden results of a trace: results CSV and their digest
  character     print the shipped default character (or a trace's) as INI

examples:
  emotrace generate --scenario complex/relaxed/2.0 --seed 1 --out workload/traces/generated/c.bin
  emotrace golden --trace workload/traces/agent_complex_relaxed_2.0.bin --results /tmp/r.csv
Formats: workload/trace/FORMAT.md. The stream scheduler's slot utilization on traces: emosched utilization.
)";

// Every command's --help: "emotrace <command>: <summary>", then its options.
bool parse(const std::string& command, po::options_description& options,
           const std::vector<std::string>& args, const std::string& summary) {
  return cli::parse(options, args, cli::subcommand_help("emotrace " + command, summary));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int command_scenarios(const std::vector<std::string>& args) {
  po::options_description opts("options");
  if (!parse("scenarios", opts, args, "the 27 scenarios of Table 4")) return cli::ExitOk;
  std::printf("%-22s %10s %6s %12s %9s %14s\n", "scenario", "Mopc", "MOPS", "t_e budget", "Ta",
              "epsilon band");
  for (const paper::Scenario& s : paper::all_scenarios())
    std::printf("%-22s %10llu %6d %9.3f ms %7.3f s  [%.2f, %.2f]\n", s.name().c_str(),
                static_cast<unsigned long long>(s.contributions_per_cycle()), s.required_mops(),
                s.budget_s() * 1e3, s.attention_cycle_s(), s.epsilon_low(), s.epsilon_high());
  std::printf(
      "Ta = budget / epsilon_high (the project's reading of Tables 3-4; see docs/design.md §7).\n");
  return cli::ExitOk;
}

int command_generate(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string scenario_name, out, character_path;
  std::uint64_t seed = 0, contributions = 0;
  unsigned cycles = 1;
  opts.add_options()("scenario", po::value(&scenario_name)->required(),
                     "complexity/state/speed, e.g. complex/relaxed/2.0 (see 'emotrace scenarios')")(
      "seed", po::value(&seed)->default_value(1), "the simulator's seed: same seed, same bytes")(
      "cycles", po::value(&cycles)->default_value(1), "attention cycles to record")(
      "contributions", po::value(&contributions)->default_value(0),
      "contributions per cycle; 0 = the scenario's Mopc (use less for small test traces)")(
      "character", po::value(&character_path),
      "character INI file (default: the shipped workload/agent/default_character.ini)")(
      "out", po::value(&out)->required(),
      "output trace: FILE.bin (any cycles) or FILE.csv (one cycle)");
  if (!parse("generate", opts, args, "run the agent simulator and record its attention cycles"))
    return cli::ExitOk;
  if (cycles == 0) throw std::invalid_argument("--cycles must be at least 1");
  if (is_csv_path(out) && cycles != 1)
    throw std::invalid_argument("--out " + out + ": a CSV trace holds one cycle (use .bin for " +
                                std::to_string(cycles) + ")");
  const paper::Scenario scenario = paper::parse_scenario(scenario_name);
  Character character =
      character_path.empty() ? default_character() : load_character(character_path);
  std::printf("generate: scenario %s, seed %llu, %u cycle(s), target %llu contributions/cycle\n",
              scenario.name().c_str(), static_cast<unsigned long long>(seed), cycles,
              static_cast<unsigned long long>(contributions ? contributions
                                                            : scenario.contributions_per_cycle()));
  const auto start = std::chrono::steady_clock::now();
  AgentSimulator agent(scenario, std::move(character), seed, contributions);
  std::unique_ptr<BinaryTraceWriter> writer;
  if (!is_csv_path(out)) writer = std::make_unique<BinaryTraceWriter>(out, agent.trace_header());
  for (unsigned k = 0; k < cycles; ++k) {
    if (k > 0) agent.advance();
    const AttentionCycle& cycle = agent.cycle();
    const AgentStatistics& s = agent.statistics();
    std::printf(
        "  cycle %u: %llu problems, %zu emotions, %zu contributions (%.2f per emotion); "
        "attended %llu, fired %llu, spawned %llu, solved %llu, abandoned %llu, new services %llu\n",
        k, static_cast<unsigned long long>(s.problems), cycle.emotion_count(),
        cycle.contribution_count(),
        static_cast<double>(cycle.contribution_count()) /
            static_cast<double>(cycle.emotion_count()),
        static_cast<unsigned long long>(s.attended),
        static_cast<unsigned long long>(s.decisions_fired),
        static_cast<unsigned long long>(s.spawned), static_cast<unsigned long long>(s.solved),
        static_cast<unsigned long long>(s.abandoned),
        static_cast<unsigned long long>(s.new_services));
    if (writer) writer->write_cycle(cycle);
    else write_csv_trace(out, cycle);
  }
  if (writer) writer->finish();
  std::printf("wrote %s in %.2f s\n", out.c_str(), seconds_since(start));
  return cli::ExitOk;
}

int command_info(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string trace;
  bool allow_non_finite = false;
  opts.add_options()("trace", po::value(&trace)->required(), "trace file (.bin or .csv)")(
      "allow-non-finite", po::bool_switch(&allow_non_finite),
      "accept inf/NaN appraisals and parameters");
  if (!parse("info", opts, args, "print a trace's header and per-cycle counts")) return cli::ExitOk;
  std::vector<std::string> lines;
  const TraceHeader h = for_each_trace_cycle(
      trace, ReadOptions{allow_non_finite}, [&](std::uint32_t index, const AttentionCycle& c) {
        std::size_t by_size[7] = {};
        for (std::size_t e = 0; e < c.emotion_count(); ++e) ++by_size[c.contribution_count(e)];
        char line[256];
        std::snprintf(line, sizeof line,
                      "cycle %u: %zu emotions, %zu contributions (%.3f per emotion; sizes 1..6: "
                      "%zu %zu %zu %zu %zu %zu)",
                      index, c.emotion_count(), c.contribution_count(),
                      c.emotion_count()
                          ? static_cast<double>(c.contribution_count()) / c.emotion_count()
                          : 0.0,
                      by_size[1], by_size[2], by_size[3], by_size[4], by_size[5], by_size[6]);
        lines.push_back(line);
      });
  std::printf("trace %s\n", trace.c_str());
  if (!is_csv_path(trace)) {
    std::printf(
        "scenario %s, seed %llu, Ta %.6g s, t_e budget %.6g s, epsilon band [%g, %g], "
        "target %llu contributions/cycle, %u cycles, character of %zu contribution types\n",
        h.scenario.empty() ? "(none)" : h.scenario.c_str(), static_cast<unsigned long long>(h.seed),
        h.attention_cycle_s, h.budget_s, h.epsilon_low, h.epsilon_high,
        static_cast<unsigned long long>(h.target_contributions), h.cycle_count, h.character.size());
  }
  for (const std::string& l : lines) std::printf("%s\n", l.c_str());
  return cli::ExitOk;
}

int command_convert(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string in, out;
  unsigned cycle_index = 0;
  bool allow_non_finite = false;
  opts.add_options()("in", po::value(&in)->required(), "input trace (.bin or .csv)")(
      "out", po::value(&out)->required(), "output trace (.bin or .csv)")(
      "cycle", po::value(&cycle_index)->default_value(0),
      "for .bin -> .csv: which cycle (a CSV holds one)")(
      "allow-non-finite", po::bool_switch(&allow_non_finite),
      "accept inf/NaN appraisals and parameters");
  if (!parse("convert", opts, args, "convert a trace between the binary and CSV forms"))
    return cli::ExitOk;
  const ReadOptions options{allow_non_finite};
  if (is_csv_path(out)) {
    // Written only once the whole input has been read: a bad cycle after the one asked for must
    // not leave a CSV behind as if the conversion had succeeded.
    std::optional<AttentionCycle> wanted;
    for_each_trace_cycle(in, options, [&](std::uint32_t index, const AttentionCycle& c) {
      if (index == cycle_index) wanted = c;
    });
    if (!wanted) throw std::invalid_argument(in + ": has no cycle " + std::to_string(cycle_index));
    write_csv_trace(out, *wanted);
  } else {
    std::unique_ptr<BinaryTraceWriter> writer;
    TraceHeader header;
    if (!is_csv_path(in)) header = BinaryTraceReader(in, options).header();
    writer = std::make_unique<BinaryTraceWriter>(out, header);
    for_each_trace_cycle(in, options,
                         [&](std::uint32_t, const AttentionCycle& c) { writer->write_cycle(c); });
    writer->finish();
  }
  std::printf("wrote %s\n", out.c_str());
  return cli::ExitOk;
}

int command_golden(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string trace, results;
  int cycle_index = -1;
  bool allow_non_finite = false;
  opts.add_options()("trace", po::value(&trace)->required(), "trace file (.bin or .csv)")(
      "results", po::value(&results), "write the results CSV (emotion,es,es_hex) here")(
      "cycle", po::value(&cycle_index)->default_value(-1),
      "only this cycle (default: all, one after another)")(
      "allow-non-finite", po::bool_switch(&allow_non_finite),
      "accept inf/NaN appraisals and parameters");
  if (!parse("golden", opts, args,
             "bit-exact golden results of a trace, and their digest (64-bit FNV-1a, "
             "workload/trace/FORMAT.md)"))
    return cli::ExitOk;
  std::vector<std::uint64_t> ids;
  std::vector<std::uint32_t> values;
  ResultsDigest digest;
  std::size_t cycles = 0;
  for_each_trace_cycle(trace, ReadOptions{allow_non_finite},
                       [&](std::uint32_t index, const AttentionCycle& c) {
                         if (cycle_index >= 0 && index != static_cast<std::uint32_t>(cycle_index))
                           return;
                         const std::vector<std::uint32_t> r = golden::golden_results(c);
                         digest.add(r);
                         ++cycles;
                         if (!results.empty()) {
                           ids.insert(ids.end(), c.emotion_ids().begin(), c.emotion_ids().end());
                           values.insert(values.end(), r.begin(), r.end());
                         }
                       });
  if (cycle_index >= 0 && cycles == 0)
    throw std::invalid_argument(trace + ": has no cycle " + std::to_string(cycle_index));
  if (!results.empty()) write_results_csv(results, ids, values);
  std::printf("%s: %zu cycle(s), results digest fnv1a64 %016llx\n", trace.c_str(), cycles,
              static_cast<unsigned long long>(digest.value()));
  return cli::ExitOk;
}

int command_character(const std::vector<std::string>& args) {
  po::options_description opts("options");
  std::string trace;
  opts.add_options()("trace", po::value(&trace), "print this binary trace's character instead");
  if (!parse("character", opts, args, "print a character as INI (exact hex floats)"))
    return cli::ExitOk;
  const Character c = trace.empty()
                          ? default_character()
                          : Character::from_entries(BinaryTraceReader(trace).header().character);
  std::cout << c.to_ini();
  return cli::ExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_subcommand("emotrace", Overview,
                             {{"scenarios", command_scenarios},
                              {"generate", command_generate},
                              {"info", command_info},
                              {"convert", command_convert},
                              {"golden", command_golden},
                              {"character", command_character}},
                             argc, argv);
}
