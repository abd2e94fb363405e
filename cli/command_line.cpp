// SPDX-License-Identifier: Apache-2.0
#include "cli/command_line.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/beat.hpp"
#include "workload/trace/trace_error.hpp"
#include "workload/workload_source.hpp"

namespace emo::cli {

Help subcommand_help(const std::string& command, const std::string& summary) {
  return {command + ": " + summary + "\n\n", "\n"};
}

po::options_description& add_help(po::options_description& options) {
  options.add_options()("help,h", "this help");
  return options;
}

bool parse(po::options_description& options, const std::vector<std::string>& args,
           const Help& help) {
  if (!options.find_nothrow("help", false)) add_help(options);
  po::variables_map values;
  po::store(po::command_line_parser(args).options(options).run(), values);
  if (values.count("help")) {
    std::cout << help.heading << options << help.footing;
    return false;
  }
  po::notify(values);
  return true;
}

bool parse(po::options_description& options, int argc, char** argv, const Help& help) {
  return parse(options, std::vector<std::string>(argv + (argc > 0 ? 1 : 0), argv + argc), help);
}

int run_tool(const Tool& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const po::error& e) {
    std::cerr << tool.name << ": " << e.what()
              << (tool.usage_hint.empty() ? "" : " (" + tool.usage_hint + ")") << "\n";
    return ExitUsage;
  } catch (const workload::RequestError& e) {
    std::cerr << tool.name << ": " << e.what()
              << (tool.usage_hint.empty() ? "" : " (" + tool.usage_hint + ")") << "\n";
    return ExitUsage;
  } catch (const workload::TraceError& e) {
    std::cerr << tool.name << ": " << e.what() << "\n";
    return ExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << tool.name << ": " << e.what() << "\n";
    return ExitUsage;
  } catch (const std::exception& e) {
    std::cerr << tool.name << ": " << e.what() << "\n";
    return ExitFail;
  }
}

int run_subcommand(const std::string& tool, const std::string& overview,
                   const std::vector<Command>& commands, int argc, char** argv) {
  const std::string first = argc < 2 ? "" : argv[1];
  if (argc < 2 || first == "--help" || first == "-h" || first == "help") {
    std::cout << overview;
    return argc < 2 ? ExitUsage : ExitOk;
  }
  for (const Command& command : commands) {
    if (command.name != first) continue;
    const std::vector<std::string> args(argv + 2, argv + argc);
    return run_tool({tool + " " + command.name, ""}, [&] { return command.run(args); });
  }
  std::cerr << tool << ": unknown command '" << first << "' (" << tool << " --help lists them)\n";
  return ExitUsage;
}

namespace {

// One replica count of `part`; the whole of it must be a decimal number.
int replica_count(const std::string& option, const std::string& text, const std::string& part) {
  if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument(option + " '" + text + "': expected N, A..B or A,B,C");
  int value = 0;
  const std::errc error = std::from_chars(part.data(), part.data() + part.size(), value).ec;
  if (error != std::errc() || value < 1 || value > MaxReplicas)
    throw std::invalid_argument(option + " '" + text + "': " + part + " is not in 1.." +
                                std::to_string(MaxReplicas));
  return value;
}

}  // namespace

std::uint64_t parse_unsigned(const std::string& option, const std::string& text,
                             const std::string& number) {
  std::uint64_t value = 0;
  // Digits only: std::stoull would take "12x" as 12 and "-1" as 2^64 - 1.
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos ||
      std::from_chars(number.data(), number.data() + number.size(), value).ec != std::errc())
    throw std::invalid_argument(option + " '" + text + "': '" + number +
                                "' is not a whole number in 0.." +
                                std::to_string(std::numeric_limits<std::uint64_t>::max()));
  return value;
}

void check_output_path(const std::string& option, const std::string& path) {
  if (path.empty()) throw std::invalid_argument(option + ": an empty path");
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw std::invalid_argument(option + " " + path + ": is a folder, not a file");
  try {
    // The same temporary file the real writer makes beside the target, removed unused.
    AtomicOutputFile probe(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(option + " " + e.what());
  }
}

std::vector<int> parse_replica_list(const std::string& option, const std::string& text) {
  std::vector<int> counts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t dots = part.find("..");
    if (dots == std::string::npos) {
      counts.push_back(replica_count(option, text, part));
    } else {
      const int low = replica_count(option, text, part.substr(0, dots));
      const int high = replica_count(option, text, part.substr(dots + 2));
      if (low > high)
        throw std::invalid_argument(option + " '" + text + "': " + part + " is empty");
      for (int r = low; r <= high; ++r) counts.push_back(r);
    }
    if (comma == std::string::npos) return counts;
    start = comma + 1;
  }
}

void add_workload_options(po::options_description& options, workload::WorkloadRequest& request,
                          unsigned default_cycles) {
  options.add_options()                                                               //
      ("trace", po::value(&request.trace), "replay a recorded trace (.bin or .csv)")  //
      ("scenario", po::value(&request.scenario),
       "or generate cycles of a Table 4 scenario, e.g. complex/relaxed/2.0")  //
      ("seed", po::value(&request.seed)->default_value(1),
       "the agent simulator's seed (with --scenario)")  //
      ("cycles", po::value(&request.cycles)->default_value(default_cycles),
       "attention cycles to generate (with --scenario)")  //
      ("contributions", po::value(&request.contributions)->default_value(0),
       "contributions per generated cycle (0: the scenario's Mopc)");
}

}  // namespace emo::cli
