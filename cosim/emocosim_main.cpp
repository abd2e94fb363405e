// SPDX-License-Identifier: Apache-2.0
// emocosim: the co-simulation's command line. `emocosim --help` for the commands.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <systemc>
#include <vector>

#include "cli/command_line.hpp"
#include "core/atomic_file.hpp"
#include "cosim/mismatch_triage.hpp"
#include "cosim/platform.hpp"
#include "cosim/report.hpp"
#include "cosim/stream_format.hpp"
#include "golden/emotion_model.hpp"
#include "paper/platform_presets.hpp"
#include "paper/scenario.hpp"
#include "tb/emotion_replay.hpp"
#include "verilated/processor_driver.hpp"
#include "verilated/wave_dump.hpp"
#include "workload/trace/csv_trace.hpp"
#include "workload/trace/trace_error.hpp"
#include "workload/workload_source.hpp"

namespace po = boost::program_options;
using namespace emo;
using namespace emo::cosim;

namespace {

const char* Usage = R"(emocosim: the emotion co-processor's co-simulation (SystemC TLM-2.0 platform
around the Verilated RTL, checked against the golden model).

Commands:
  emocosim run [options]       run attention cycles through the platform and report
  emocosim replay [options]    run one emotion alone on a one-replica processor and diagnose it
  emocosim list [what]         list platforms, devices, links and scenarios

Examples:
  emocosim run --scenario complex/relaxed/2.0 --platform stratix4-pcie --replicas 8
  emocosim run --trace workload/traces/agent_simple_stressed_0.1.bin --platform stratix3-ethernet --replicas 1 --results out.csv
  emocosim replay --trace workload/traces/agent_simple_stressed_0.1.bin --emotion 17 --lane 3
  emocosim list platforms

`emocosim run --help` and `emocosim replay --help` lists its options; build/emotrace records traces (emotrace generate).
)";

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled)
      : enabled_(enabled && isatty(STDERR_FILENO)), start_(clock::now()) {}
  void update(std::uint64_t done, std::uint64_t total) {
    if (!enabled_ || total == 0) return;
    const auto now = clock::now();
    // Only runs longer than a second get a bar, redrawn at most ten times a second.
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
      return;
    last_ = now;
    const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
    const int width = 30, filled = static_cast<int>(f * width);
    std::fprintf(stderr, "\r[%s%s] %5.1f %% of %llu contributions",
                 std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                 100 * f, static_cast<unsigned long long>(total));
    drawn_ = true;
  }
  // Clears the bar so that the report starts on a clean line.
  void finish() {
    if (drawn_) std::fprintf(stderr, "\r%60s\r", "");
    drawn_ = false;
    enabled_ = false;
  }
  ~ProgressBar() { finish(); }

 private:
  using clock = std::chrono::steady_clock;
  bool enabled_;
  clock::time_point start_, last_ = clock::time_point{};
  bool drawn_ = false;
};

bool show_systemc_info = false;   // --verbose
std::string systemc_error_shown;  // the last error line the handler wrote, before it threw

// SystemC's reports as one line each on stderr, like the tool's own messages: warnings and errors
// always, info only with --verbose (whatever actions the platform set to keep SystemC's default
// handler quiet). An error is thrown as SystemC would throw it, and a fatal error too: it ends the
// run, which fails, instead of aborting the process.
void handle_systemc_report(const sc_core::sc_report& report, const sc_core::sc_actions& actions) {
  const sc_core::sc_severity severity = report.get_severity();
  const bool shown = severity == sc_core::SC_INFO
                         ? show_systemc_info
                         : (severity >= sc_core::SC_ERROR || (actions & sc_core::SC_DISPLAY) != 0);
  const std::string line = cosim::systemc_report_line(report);
  if (shown) std::cerr << "emocosim: " << line << "\n";
  if (severity == sc_core::SC_FATAL || (actions & (sc_core::SC_THROW | sc_core::SC_ABORT))) {
    if (shown) systemc_error_shown = line;
    sc_core::sc_report_handler::default_handler(report, sc_core::SC_THROW);
  }
  if (actions & sc_core::SC_STOP) sc_core::sc_stop();
}

// --inject-fault KIND or KIND:N.
FaultInjection parse_fault(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const bool counted = kind == "keep" || kind == "flip" || kind == "table-keep" ||
                       kind == "table-flip" || kind == "processor-hang" || kind == "result-flip";
  if (counted != (colon != std::string::npos)) {
    throw po::error("--inject-fault '" + text + "': " +
                    (counted ? kind + " takes a count, " + kind + ":N" : kind + " takes no count"));
  }
  const std::uint64_t n =
      counted ? cli::parse_unsigned("--inject-fault", text, text.substr(colon + 1)) : 0;
  using Report = FaultInjection::SystemcReport;
  FaultInjection faults;
  if (kind == "keep") faults.keep_stream_bytes = n;
  else if (kind == "flip") faults.flip_stream_byte = n;
  else if (kind == "table-keep") faults.keep_table_bytes = n;
  else if (kind == "table-flip") faults.flip_table_byte = n;
  else if (kind == "table-skip") faults.skip_table_load = true;
  else if (kind == "nios-hang") faults.nios_hang_after_commands = 2;  // after PING, at RUN1
  else if (kind == "processor-hang")
    faults.processor_hang_after_cycles = std::max<std::uint64_t>(n, 1);
  else if (kind == "unknown-command") faults.send_unknown_command = true;
  else if (kind == "result-flip") faults.flip_result_record = n;
  else if (kind == "systemc-info") faults.systemc_report = Report::Info;
  else if (kind == "systemc-warning") faults.systemc_report = Report::Warning;
  else if (kind == "systemc-error") faults.systemc_report = Report::Error;
  else if (kind == "systemc-fatal") faults.systemc_report = Report::Fatal;
  else throw po::error("unknown --inject-fault '" + text + "'");
  return faults;
}

// Why the results file cannot be written, or "": every emotion's result must have arrived, since
// one that did not would be written as a result the hardware never gave.
std::string results_incomplete(const PlatformReport& report, std::size_t cycles) {
  for (const CycleReport& c : report.cycles) {
    if (c.missing != 0 || c.results.size() != c.emotions) {
      return "cycle " + std::to_string(c.index) + " is missing " + std::to_string(c.missing) +
             " of " + std::to_string(c.emotions) + " results";
    }
  }
  if (report.cycles.size() < cycles) {
    return "the run stopped after " + std::to_string(report.cycles.size()) + " of " +
           std::to_string(cycles) + " cycles";
  }
  return "";
}

int cmd_list(const std::vector<std::string>& args) {
  const std::string what = args.empty() ? "all" : args.front();
  const bool all = what == "all";
  if (!all && what != "platforms" && what != "devices" && what != "links" && what != "scenarios") {
    std::cerr << "emocosim list: unknown list '" << what
              << "' (platforms, devices, links, scenarios)\n";
    return cli::ExitUsage;
  }
  if (all || what == "platforms") {
    std::printf("platforms (--platform):\n");
    for (const auto& p : paper::platform_presets()) {
      const auto& d = paper::find_device(p.device);
      const double link =
          paper::link_contribution_rate(paper::find_link(p.link), ContributionBytes) / 1e6;
      std::printf("  %-24s %s + %s: link %.1f MOPS, compute %.0f MOPS at %d replicas. %s\n",
                  p.name.c_str(), p.device.c_str(), p.link.c_str(), link,
                  d.max_replicas * paper::fmax_for(d, d.max_replicas).mhz, d.max_replicas,
                  p.description.c_str());
    }
  }
  if (all || what == "devices") {
    std::printf("devices (--device):\n");
    for (const auto& d : paper::device_presets()) {
      std::printf("  %-10s up to %d replicas; Fmax", d.name.c_str(), d.max_replicas);
      for (const auto& p : d.fmax) std::printf(" %d:%.2f", p.replicas, p.mhz);
      std::printf(" MHz. %s\n", d.description.c_str());
    }
  }
  if (all || what == "links") {
    std::printf("links (--link):\n");
    for (const auto& l : paper::link_presets()) {
      std::printf(
          "  %-18s %.2f Gb/s, %d B packets + %d B, %.0f ns: %.1f M contributions/s (%.1f M "
          "compact). %s\n",
          l.name.c_str(), l.bit_rate_bps / 1e9, l.max_payload_bytes, l.overhead_bytes, l.latency_ns,
          paper::link_contribution_rate(l, ContributionBytes) / 1e6,
          paper::link_contribution_rate(l, link_bytes_per_contribution(StreamForm::Compact)) / 1e6,
          l.description.c_str());
    }
  }
  if (all || what == "scenarios") {
    std::printf(
        "scenarios (--scenario): complexity/state/speed, Mopc, required MOPS, t_e budget\n");
    for (const auto& s : paper::all_scenarios()) {
      std::printf("  %-22s %.1f M  %3d MOPS  %7.3f ms\n", s.name().c_str(),
                  s.contributions_per_cycle() / 1e6, s.required_mops(), s.budget_s() * 1e3);
    }
  }
  std::printf("replica counts built into this binary:");
  for (int r : verilated::built_replica_counts()) std::printf(" %d", r);
  std::printf(
      "\nreplica counts this binary runs (a count without its own model on the next larger one):");
  for (int r : verilated::runnable_replica_counts()) std::printf(" %d", r);
  std::printf("\n");
  return 0;
}

// What `emocosim run` was told, as given on the command line.
struct RunOptions {
  workload::WorkloadRequest request;
  std::string platform_name, device, link, results_path, json_path;
  int replicas = 0;
  bool no_progress = false, no_idle_skip = false, ungated_stages = false, verbose = false;
  std::string fault, wave, wave_from, wave_to, wave_scope, stream_form = "paper";
  std::size_t table_depth = MaxTableDepth;
  double host_prep_ms = 0;
  int wave_depth = 0;
  std::size_t diagnose = 3;
  std::string wave_on_mismatch;
};

void add_run_options(po::options_description& opts, RunOptions& o) {
  cli::add_workload_options(opts, o.request, 1);
  opts.add_options()  //
      ("platform", po::value(&o.platform_name)->default_value("stratix4-pcie"),
       "platform preset (emocosim list platforms)")                                          //
      ("device", po::value(&o.device), "override the preset's device (stratix3, stratix4)")  //
      ("link", po::value(&o.link), "override the preset's link (emocosim list links)")       //
      ("replicas", po::value(&o.replicas)->default_value(0),
       "emotion operators (0: the device's maximum)")  //
      ("stream", po::value(&o.stream_form)->default_value("paper"),
       "the link stream's form: paper (every operand in each slot, 24 B, as in the paper) or "
       "compact (the appraisal and a parameter table index, 5 B; the CC loads the table of "
       "distinct parameters first)")  //
      ("table-depth", po::value(&o.table_depth)->default_value(MaxTableDepth),
       "parameter table entries the CC may use with --stream compact (1 to the processor's 256); "
       "a cycle with more distinct parameter tuples runs in the paper's form, reported")  //
      ("results", po::value(&o.results_path),
       "write the hardware's results as CSV (emotion,es,es_hex)")         //
      ("json", po::value(&o.json_path), "also write the report as JSON")  //
      ("allow-non-finite", po::bool_switch(&o.request.allow_non_finite),
       "accept NaN/inf parameters in the trace")                           //
      ("no-progress", po::bool_switch(&o.no_progress), "no progress bar")  //
      ("verbose", po::bool_switch(&o.verbose),
       "also print SystemC's info messages (its warnings and errors always are)")  //
      ("host-prep-ms", po::value(&o.host_prep_ms)->default_value(0),
       "count this much host preparation (schedule, pack) into each cycle's t_e, which then runs "
       "from the moment the trace is available (0: the host prepares a cycle during the previous "
       "one)")  //
      ("no-idle-skip", po::bool_switch(&o.no_idle_skip),
       "evaluate every processor cycle, idle rounds too (the idle-round skip off: same results, "
       "cycles and t_e, slower)")  //
      ("ungated-stages", po::bool_switch(&o.ungated_stages),
       "run the reference processor model whose stages compute on every cycle (built for one "
       "replica count, EMO_UNGATED_REPLICAS; same results, cycles and t_e, slower)")  //
      ("wave", po::value(&o.wave),
       "dump the processor and the platform's activity: FILE.fst (or FILE.vcd); open it with the "
       "views in waves/ (make waves)")  //
      ("wave-on-mismatch", po::value(&o.wave_on_mismatch),
       "when a result is wrong, dump the window around the first wrong emotion (its first "
       "contribution entering to its result leaving, and a margin) to FILE.fst, by running the "
       "platform a second time; nothing is written when every result matches")  //
      ("diagnose", po::value(&o.diagnose)->default_value(3),
       "diagnose the first N (0 to 10) wrong results of each cycle, each replayed alone and "
       "compared with the golden model stage by stage; every wrong result is counted whatever N "
       "is")  //
      ("wave-from", po::value(&o.wave_from),
       "start the dump at a cycle (5000) or a time (20us, 1.5ms)")             //
      ("wave-to", po::value(&o.wave_to), "end the dump at a cycle or a time")  //
      ("wave-depth", po::value(&o.wave_depth)->default_value(0),
       "hierarchy levels to dump (0: all)")  //
      ("wave-scope", po::value(&o.wave_scope),
       "dump only this hierarchy, e.g. TOP.emo_processor_probe.u_processor")  //
      ("inject-fault", po::value(&o.fault),
       "for testing the platform: keep:N (the link loses stream bytes after N), flip:N (a bit of "
       "stream byte N), table-keep:N, table-flip:N (the same for a parameter table load), "
       "table-skip (the CC skips its table load), nios-hang, processor-hang:N (after N cycles), "
       "result-flip:N (the result engine flips a bit of the run's N-th result, from 0), "
       "unknown-command, systemc-info, systemc-warning, systemc-error, systemc-fatal (a SystemC "
       "report mid-run)");
}

// The platform as the options ask for it; throws po::error naming the option that is out of
// range. The workload's budget and the progress callback are set by the caller.
PlatformConfig platform_config(const RunOptions& o) {
  PlatformConfig config;
  const paper::PlatformPreset& preset = paper::find_platform(o.platform_name);
  config.device = o.device.empty() ? preset.device : o.device;
  config.link = o.link.empty() ? preset.link : o.link;
  const paper::DevicePreset& dev = paper::find_device(config.device);
  paper::find_link(config.link);
  config.replicas = o.replicas == 0 ? dev.max_replicas : o.replicas;
  if (config.replicas < 1 || config.replicas > MaxReplicas) {
    throw po::error("--replicas must be 1 to " + std::to_string(MaxReplicas) + ", got " +
                    std::to_string(config.replicas));
  }
  config.skip_idle_rounds = !o.no_idle_skip;
  const std::optional<StreamForm> form = stream_form_from_name(o.stream_form);
  if (!form) throw po::error("--stream must be paper or compact, got '" + o.stream_form + "'");
  config.stream = *form;
  if (o.table_depth < 1 || o.table_depth > MaxTableDepth) {
    throw po::error("--table-depth must be 1 to " + std::to_string(MaxTableDepth) +
                    " (the processor's table), got " + std::to_string(o.table_depth));
  }
  config.table_depth = o.table_depth;
  if (!(o.host_prep_ms >= 0 && o.host_prep_ms <= 1e6)) {
    throw po::error("--host-prep-ms must be 0 to 1000000, got " + std::to_string(o.host_prep_ms));
  }
  config.host_prep_s = o.host_prep_ms / 1e3;
  config.stage_gating =
      o.ungated_stages ? verilated::StageGating::Ungated : verilated::StageGating::Gated;
  // Fails early, naming the built models.
  verilated::make_processor(config.replicas, config.stage_gating);

  if (!o.fault.empty()) config.faults = parse_fault(o.fault);

  if (!o.wave.empty()) {
    if (o.wave_depth < 0) throw po::error("--wave-depth must be 0 or more");
    config.wave.path = o.wave;
    config.wave.from = verilated::WaveBound::parse(o.wave_from, "--wave-from");
    config.wave.to = verilated::WaveBound::parse(o.wave_to, "--wave-to");
    config.wave.depth = o.wave_depth;
    config.wave.scope = o.wave_scope;
  } else if (!o.wave_from.empty() || !o.wave_to.empty() || !o.wave_scope.empty()) {
    throw po::error("--wave-from, --wave-to and --wave-scope need --wave FILE");
  }
  if (!o.wave_on_mismatch.empty() && !o.wave.empty())
    throw po::error("--wave-on-mismatch and --wave: one dump at a time");
  if (o.diagnose > tb::EmotionScoreboard::KeptProblems) {
    throw po::error("--diagnose must be 0 to " +
                    std::to_string(tb::EmotionScoreboard::KeptProblems) + ", got " +
                    std::to_string(o.diagnose));
  }
  // --wave-on-mismatch needs the first wrong result's place even when none is to be diagnosed.
  config.diagnose_count = std::max<std::size_t>(o.diagnose, o.wave_on_mismatch.empty() ? 0 : 1);
  return config;
}

// A word of a command line, quoted for a POSIX shell when it needs to be.
std::string shell_word(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-+=./:,@%") == std::string::npos) {
    return word;
  }
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// The emocosim replay command of one wrong result of this run (docs/design.md §6, "When a result
// is wrong"): the same workload, the emotion, its cycle and lane, the run's results file if one was
// written.
std::string replay_command(const char* program, const RunOptions& o, const tb::EmotionMismatch& m) {
  const workload::WorkloadRequest& r = o.request;
  std::string command = shell_word(program) + " replay";
  if (!r.trace.empty()) {
    command += " --trace " + shell_word(r.trace);
  } else {
    command += " --scenario " + shell_word(r.scenario) + " --seed " + std::to_string(r.seed) +
               " --cycles " + std::to_string(r.cycles);
    if (r.contributions != 0) command += " --contributions " + std::to_string(r.contributions);
  }
  if (r.allow_non_finite) command += " --allow-non-finite";
  command += " --cycle " + std::to_string(m.cycle) + " --emotion " + std::to_string(m.emotion_id) +
             " --lane " + std::to_string(std::max(m.lane, 0));
  if (!o.results_path.empty()) command += " --results " + shell_word(o.results_path);
  if (o.ungated_stages) command += " --ungated-stages";
  return command;
}

// The report on stdout, then the JSON and results files asked for; the exit status.
int write_outputs(const RunOptions& o, const RunContext& context, const PlatformReport& report,
                  const std::vector<AttentionCycle>& all) {
  print_report(std::cout, context, report);
  if (!o.json_path.empty()) write_text_file(o.json_path, report_json(context, report));
  if (!o.results_path.empty()) {
    const std::string gap = results_incomplete(report, all.size());
    if (!gap.empty()) {
      std::cerr << "emocosim: --results " << o.results_path << " not written: " << gap << "\n";
      return cli::ExitFail;
    }
    std::vector<std::uint64_t> ids;
    std::vector<std::uint32_t> es;
    for (std::size_t k = 0; k < report.cycles.size(); ++k) {
      ids.insert(ids.end(), all[k].emotion_ids().begin(), all[k].emotion_ids().end());
      es.insert(es.end(), report.cycles[k].results.begin(), report.cycles[k].results.end());
    }
    workload::write_results_csv(o.results_path, ids, es);
  }
  return report.ok() ? cli::ExitOk : cli::ExitFail;
}

// Cycles of margin either side of the dumped window: two rounds of the lanes.
constexpr std::uint64_t WaveMarginCycles = 2 * Lanes;

// The first wrong result that knows where it ran, or none.
const tb::EmotionMismatch* first_placed_mismatch(const PlatformReport& report) {
  for (const CycleReport& c : report.cycles) {
    for (const tb::EmotionMismatch& m : c.mismatch_facts) {
      if (m.result_cycle && m.first_beat_cycle) return &m;
    }
  }
  return nullptr;
}

// --wave-on-mismatch: the run again, as a child process of this same program, with the window
// from the first wrong emotion's first contribution to its result (and a margin) dumped. A
// rerun rather than a rolling window kept in memory: a clean run pays nothing, and a failed one
// pays one more run (docs/results.md). Returns the note to print, or throws on failure.
std::string dump_first_mismatch(const char* program, int argc, char** argv, const RunOptions& o,
                                const PlatformReport& report) {
  const tb::EmotionMismatch* m = first_placed_mismatch(report);
  if (m == nullptr) {
    bool mismatched = false;
    for (const CycleReport& c : report.cycles) mismatched = mismatched || c.mismatched != 0;
    return "--wave-on-mismatch " + o.wave_on_mismatch + " not written: " +
           (mismatched ? std::string("the first wrong result's place in the run is not known")
                       : std::string("no result mismatched") +
                             (report.ok() ? "" : " (the run failed otherwise)"));
  }
  const std::uint64_t from =
      *m->first_beat_cycle > WaveMarginCycles ? *m->first_beat_cycle - WaveMarginCycles : 0;
  const std::uint64_t to = *m->result_cycle + WaveMarginCycles;
  // The run's own options, less the outputs this run has written and those the rerun replaces.
  const std::vector<std::string> dropped = {"--wave-on-mismatch", "--results", "--json",
                                            "--diagnose"};
  std::vector<std::string> args = {program, "run"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    bool drop = false;
    for (const std::string& d : dropped) {
      if (a == d) {
        drop = true;
        ++i;  // and its value
      } else if (a.rfind(d + "=", 0) == 0) {
        drop = true;
      }
    }
    if (!drop && a != "--no-progress") args.push_back(a);
  }
  for (const std::string& a :
       {std::string("--no-progress"), std::string("--diagnose"), std::string("0"),
        std::string("--wave"), o.wave_on_mismatch, std::string("--wave-from"), std::to_string(from),
        std::string("--wave-to"), std::to_string(to)}) {
    args.push_back(a);
  }
  std::vector<char*> child_argv;
  for (std::string& a : args) child_argv.push_back(a.data());
  child_argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("--wave-on-mismatch: cannot start the rerun");
  if (child == 0) {
    // The rerun's report and notes are this run's again: only its dump is wanted.
    if (std::freopen("/dev/null", "w", stdout) == nullptr ||
        std::freopen("/dev/null", "w", stderr) == nullptr) {
      _exit(cli::ExitFail);
    }
    execv("/proc/self/exe", child_argv.data());
    _exit(cli::ExitFail);
  }
  int status = 0;
  if (waitpid(child, &status, 0) < 0 || !WIFEXITED(status) ||
      WEXITSTATUS(status) == cli::ExitUsage || access(o.wave_on_mismatch.c_str(), F_OK) != 0) {
    throw std::runtime_error("--wave-on-mismatch: the rerun did not write " + o.wave_on_mismatch);
  }
  return "waves of the first wrong emotion (" + std::to_string(m->emotion_id) + ", cycle " +
         std::to_string(m->cycle) + ", replica " + std::to_string(m->replica) + ", lane " +
         std::to_string(m->lane) + ", tag " + std::to_string(m->tag) + ", clock cycles " +
         std::to_string(from) + " to " + std::to_string(to) + ") in " + o.wave_on_mismatch +
         ": gtkwave " + o.wave_on_mismatch + " waves/processor.gtkw";
}

int cmd_run(int argc, char** argv, const char* program) {
  po::options_description opts("emocosim run options");
  cli::add_help(opts);
  RunOptions o;
  add_run_options(opts, o);
  if (!cli::parse(opts, argc, argv)) return cli::ExitOk;
  const workload::WorkloadRequest& request = o.request;
  workload::check_request(request);
  PlatformConfig config = platform_config(o);
  // A run can take minutes: an output it could not write at its end is refused now.
  if (!o.results_path.empty()) cli::check_output_path("--results", o.results_path);
  if (!o.json_path.empty()) cli::check_output_path("--json", o.json_path);
  if (!o.wave.empty()) cli::check_output_path("--wave", o.wave);
  if (!o.wave_on_mismatch.empty()) cli::check_output_path("--wave-on-mismatch", o.wave_on_mismatch);

  RunContext context;
  context.platform =
      o.platform_name +
      (o.device.empty() && o.link.empty() ? "" : " (" + config.device + "/" + config.link + ")");
  if (!request.scenario.empty()) {
    std::fprintf(stderr, "emocosim: generating %u cycle(s) of %s with seed %llu\n", request.cycles,
                 paper::parse_scenario(request.scenario).name().c_str(),
                 static_cast<unsigned long long>(request.seed));
  }
  const workload::Workload work = workload::load_workload(request);
  context.source = work.source;
  context.scenario = work.scenario;
  context.seed = work.seed;
  context.seeded = work.seeded;
  config.budget_s = work.budget_s;
  config.required_mops = work.reduced ? work.required_mops : 0;

  ProgressBar bar(!o.no_progress);
  config.progress = [&bar](std::uint64_t done, std::uint64_t total) { bar.update(done, total); };
  show_systemc_info = o.verbose;
  sc_core::sc_report_handler::set_handler(handle_systemc_report);
  PlatformReport report;
  try {
    report = run_platform(config, work.cycles);
  } catch (const sc_core::sc_report& e) {
    // Thrown before the simulation ran (while the platform was built): no report to print.
    bar.finish();
    const std::string line = cosim::systemc_report_line(e);
    if (line == systemc_error_shown) return cli::ExitFail;
    throw std::runtime_error(line);
  }
  bar.finish();
  // Only a run with wrong results replays any (docs/design.md §6, "When a result is wrong").
  diagnose_mismatches(
      report, [&](const tb::EmotionMismatch& m) { return replay_command(program, o, m); },
      config.stage_gating, o.diagnose);
  const int status = write_outputs(o, context, report, work.cycles);
  if (!o.wave_on_mismatch.empty()) {
    const std::string note = dump_first_mismatch(program, argc, argv, o, report);
    std::cerr << "emocosim: " << note << "\n";
  }
  return status;
}

// What `emocosim replay` was told.
struct ReplayOptions {
  workload::WorkloadRequest request;
  std::uint64_t emotion = 0;
  std::size_t cycle = 0;
  int lane = 0;
  std::string results_path;
  bool ungated_stages = false;
};

// The hardware's result for emotion `e` of cycle `k` in a run's results file, after checking that
// the file is that of `cycles`: one row per emotion, cycle after cycle, each naming the trace's
// emotion. Throws TraceError naming the file and the first row that disagrees.
std::uint32_t recorded_result(const std::string& path, const std::vector<AttentionCycle>& cycles,
                              std::size_t k, std::size_t e) {
  const std::vector<workload::EmotionResult> rows = workload::read_results_csv(path);
  std::size_t total = 0, row = 0;
  for (const AttentionCycle& c : cycles) total += c.emotion_count();
  std::uint32_t es = 0;
  for (std::size_t cycle = 0; cycle < cycles.size(); ++cycle) {
    for (std::size_t i = 0; i < cycles[cycle].emotion_count(); ++i, ++row) {
      const std::string record = "record " + std::to_string(row + 1);
      if (row >= rows.size()) {
        throw workload::TraceError(path, record,
                                   "missing: the trace has " + std::to_string(total) +
                                       " emotions, the file " + std::to_string(rows.size()) +
                                       " (not this trace's results)");
      }
      if (rows[row].emotion != cycles[cycle].emotion_id(i)) {
        throw workload::TraceError(
            path, record,
            "emotion " + std::to_string(rows[row].emotion) + " where the trace has " +
                std::to_string(cycles[cycle].emotion_id(i)) + " (not this trace's results)");
      }
      if (cycle == k && i == e) es = rows[row].es;
    }
  }
  if (rows.size() != total) {
    throw workload::TraceError(path, "record " + std::to_string(total + 1),
                               "one more than the trace's " + std::to_string(total) +
                                   " emotions (not this trace's results)");
  }
  return es;
}

int cmd_replay(int argc, char** argv) {
  po::options_description opts("emocosim replay options");
  cli::add_help(opts);
  ReplayOptions o;
  cli::add_workload_options(opts, o.request, 1);
  opts.add_options()                                                                        //
      ("emotion", po::value(&o.emotion)->required(), "the emotion's id (as in the trace)")  //
      ("cycle", po::value(&o.cycle)->default_value(0), "the attention cycle it is in")      //
      ("lane", po::value(&o.lane)->default_value(0),
       "the accumulator lane to run it in, 0 to 13 (a diagnosis names the run's)")  //
      ("results", po::value(&o.results_path),
       "the failed run's results file (emocosim run --results): checked to be this trace's, and "
       "its result for the emotion set beside the replay's")  //
      ("allow-non-finite", po::bool_switch(&o.request.allow_non_finite),
       "accept NaN/inf parameters in the trace")  //
      ("ungated-stages", po::bool_switch(&o.ungated_stages),
       "replay on the ungated reference model (as emocosim run --ungated-stages)");
  if (!cli::parse(opts, argc, argv)) return cli::ExitOk;
  workload::check_request(o.request);
  if (o.lane < 0 || o.lane >= static_cast<int>(Lanes))
    throw po::error("--lane must be 0 to 13, got " + std::to_string(o.lane));
  const workload::Workload work = workload::load_workload(o.request);
  if (o.cycle >= work.cycles.size()) {
    throw std::invalid_argument("--cycle " + std::to_string(o.cycle) + ": " + work.source +
                                " has " + std::to_string(work.cycles.size()) + " cycle(s)");
  }
  const AttentionCycle& cycle = work.cycles[o.cycle];
  const auto& ids = cycle.emotion_ids();
  const auto found = std::find(ids.begin(), ids.end(), o.emotion);
  if (found == ids.end()) {
    throw std::invalid_argument("--emotion " + std::to_string(o.emotion) +
                                ": no such emotion in "
                                "cycle " +
                                std::to_string(o.cycle) + " of " + work.source + " (" +
                                std::to_string(ids.size()) + " emotions)");
  }
  const std::size_t e = static_cast<std::size_t>(found - ids.begin());
  std::optional<std::uint32_t> recorded;
  if (!o.results_path.empty()) recorded = recorded_result(o.results_path, work.cycles, o.cycle, e);

  const verilated::StageGating gating =
      o.ungated_stages ? verilated::StageGating::Ungated : verilated::StageGating::Gated;
  tb::EmotionMismatch m;
  m.cycle = o.cycle;
  m.emotion = e;
  m.emotion_id = o.emotion;
  m.lane = o.lane;
  m.contributions.assign(cycle.contributions_of(e),
                         cycle.contributions_of(e) + cycle.contribution_count(e));
  m.expected = golden::emotion_value(m.contributions);
  const tb::EmotionReplay replay = tb::replay_emotion(m.contributions, o.lane, 0, gating);
  if (!replay.result_seen) throw std::runtime_error("the emotion gave no result alone");
  m.received = replay.es;
  m.result_cycle = replay.result_cycle;
  if (replay.es == m.expected) {
    std::cout << "emotion " << o.emotion << " (cycle " << o.cycle << ", lane " << replay.lane
              << "): alone it gives " << tb::hex_and_decimal(replay.es) << ", the golden result";
    if (recorded && *recorded != replay.es) {
      std::cout << "; the run's was " << tb::hex_and_decimal(*recorded)
                << ": the failure needs what ran beside it (emocosim run --wave-on-mismatch)\n";
      return cli::ExitFail;
    }
    std::cout << "\n";
    return cli::ExitOk;
  }
  tb::MismatchDiagnosis d;
  d.mismatch = m;
  d.replayed = true;
  d.replay_es = replay.es;
  d.replay_lane = replay.lane;
  d.divergence = tb::first_divergence(replay.taps, tb::golden_stage_values(m.contributions));
  for (const std::string& line : tb::diagnosis_lines(d)) std::cout << line << "\n";
  if (recorded && *recorded != replay.es)
    std::cout << "  the run's result was " << tb::hex_and_decimal(*recorded) << "\n";
  return cli::ExitFail;
}

}  // namespace

int sc_main(int argc, char** argv) {
  return cli::run_tool({"emocosim"}, [&] {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
        std::string(argv[1]) == "help") {
      std::cout << Usage;
      return argc < 2 ? cli::ExitUsage : cli::ExitOk;
    }
    const std::string command = argv[1];
    if (command == "run") return cmd_run(argc - 1, argv + 1, argv[0]);
    if (command == "replay") return cmd_replay(argc - 1, argv + 1);
    if (command == "list") return cmd_list(std::vector<std::string>(argv + 2, argv + argc));
    std::cerr << "emocosim: unknown command '" << command << "' (run, replay, list; --help)\n";
    return cli::ExitUsage;
  });
}

// Our own main, ahead of SystemC's: the kernel's banner would otherwise open every report.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}
