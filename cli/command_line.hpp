// SPDX-License-Identifier: Apache-2.0
// What the project's command-line tools (emocosim, emotrace, emosched, emomulticore, emoreport,
// emosweep) share: their exit codes, parsing with --help, the one place that turns an exception
// into one line on stderr and an exit code, the replica-list option, numbers in option text, and
// the check that an output path can be written.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace emo::workload {
struct WorkloadRequest;
}

namespace emo::cli {

namespace po = boost::program_options;

// Every tool exits with one of these, so that a script can tell a failed run from a bad call.
inline constexpr int ExitOk = 0;
inline constexpr int ExitFail =
    1;  // a run that failed: a mismatch, a failed check, a runtime error
inline constexpr int ExitUsage = 2;  // bad options or bad input: an unknown name, a malformed trace

// What --help prints around the option list.
struct Help {
  std::string heading;
  std::string footing;
};

// The help of a tool's subcommand: "<command>: <summary>", a blank line, the options, a blank line.
Help subcommand_help(const std::string& command, const std::string& summary);

// Puts --help/-h ("this help") at the head of the option list; returns `options`.
po::options_description& add_help(po::options_description& options);

// Parses `args` (argv without the program's name) into the options' bound values. --help/-h is
// added after the other options unless add_help has put it first. On --help, prints `help` and
// the options and returns false: the caller returns ExitOk. Otherwise notifies (required options,
// notifiers) and returns true. Throws po::error for bad options.
bool parse(po::options_description& options, const std::vector<std::string>& args,
           const Help& help = {});
// The same for main's argc/argv (argv[0] is the program's name and is skipped).
bool parse(po::options_description& options, int argc, char** argv, const Help& help = {});

struct Tool {
  std::string name;  // how its error lines start: "emocosim", "emotrace generate"
  // Appended in parentheses to a bad option's line; empty: nothing appended.
  std::string usage_hint = "--help for the options";
};

// Runs `body` and returns its exit code, or turns what it throws into one line on stderr:
//   po::error                       "<name>: <message> (<usage_hint>)", ExitUsage
//   workload::TraceError,
//   std::invalid_argument           "<name>: <message>", ExitUsage
//   any other std::exception        "<name>: <message>", ExitFail
// A results file that cannot be written or a thread that cannot start is one line, not an abort.
int run_tool(const Tool& tool, const std::function<int()>& body);

// A tool made of subcommands ("emotrace generate ..."): each takes the arguments after its name.
struct Command {
  std::string name;
  std::function<int(const std::vector<std::string>& args)> run;
};

// No command or --help/-h/help: prints `overview` (ExitUsage without a command, else ExitOk).
// An unknown command: "<tool>: unknown command '<name>' (<tool> --help lists them)", ExitUsage.
// Otherwise the command under run_tool, its errors starting "<tool> <command>: ", no usage hint.
int run_subcommand(const std::string& tool, const std::string& overview,
                   const std::vector<Command>& commands, int argc, char** argv);

// A list of replica counts: N, A..B, A,B,C or a mix ("1..4,8"), in the order given, each in
// 1..MaxReplicas (core/beat.hpp). Throws std::invalid_argument with one line naming `option` and
// `text`, e.g. "--replicas '0..8': 0 is not in 1..16".
std::vector<int> parse_replica_list(const std::string& option, const std::string& text);

// A whole decimal number in 0..2^64-1, nothing else: no sign, blank or suffix. Throws
// std::invalid_argument with one line naming `option` and `text`, e.g.
// "--inject-fault 'keep:12x': '12x' is not a whole number in 0..18446744073709551615".
std::uint64_t parse_unsigned(const std::string& option, const std::string& text,
                             const std::string& number);

// Throws std::invalid_argument naming `option`, `path` and the reason when a file cannot be
// written there (a missing or read-only folder, a folder under that name), so that a long run is
// refused before it starts instead of failing at its end. Leaves nothing behind.
void check_output_path(const std::string& option, const std::string& path);

// The options every tool that runs attention cycles reads them by: --trace, or --scenario with
// --seed, --cycles (default `default_cycles`) and --contributions, into `request`.
void add_workload_options(po::options_description& options, workload::WorkloadRequest& request,
                          unsigned default_cycles);

}  // namespace emo::cli
