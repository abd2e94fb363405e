// SPDX-License-Identifier: Apache-2.0
// emoregress: the randomized suites over many seeds. Every test executable whose source takes its
// seed from EMOCOSIM_SEED (tests/test_seed.hpp; the build lists them in randomized_suites.txt) runs
// once per seed, the runs in parallel on the machine's cores; prints a table of suite x seed,
// writes one JUnit file with the seed of each testcase, and for each failure the one command that
// replays it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

// Boost 1.74's property tree pulls in the old global bind placeholders and warns unless asked for
// them.
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "cli/command_line.hpp"
#include "core/atomic_file.hpp"
#include "evaluation/jobs/job_pool.hpp"
#include "evaluation/jobs/launcher.hpp"
#include "evaluation/jobs/machine_info.hpp"

namespace po = boost::program_options;
namespace pt = boost::property_tree;
namespace fs = std::filesystem;
using namespace emo;
using namespace emo::evaluation;

namespace {

struct RegressOptions {
  std::string build_dir = "build", out_dir, suites_file, only;
  unsigned seeds = 4, jobs = 0;
  std::uint64_t first_seed = 1;
  LauncherOptions launcher;
};

bool read_options(int argc, char** argv, RegressOptions& o) {
  po::options_description opts("emoregress: the randomized suites over many seeds. Options");
  cli::add_help(opts);
  std::string seeds_text = "4", first_text = "1";
  opts.add_options()("seeds", po::value(&seeds_text)->default_value(seeds_text),
                     "how many seeds (1 to 10000)")(
      "first-seed", po::value(&first_text)->default_value(first_text),
      "the first seed; the others follow it")("jobs", po::value(&o.jobs)->default_value(0),
                                              "runs at a time (0: the machine's cores)")(
      "build", po::value(&o.build_dir)->default_value(o.build_dir), "the build folder")(
      "out", po::value(&o.out_dir), "output folder (default BUILD/regress)")(
      "suites", po::value(&o.suites_file),
      "the list of randomized suites (default BUILD/randomized_suites.txt)")(
      "only", po::value(&o.only), "run only the suites whose name contains this text");
  add_launcher_options(opts, o.launcher);
  if (!cli::parse(opts, argc, argv)) return false;
  check_launcher_options(o.launcher);
  const std::uint64_t seeds = cli::parse_unsigned("--seeds", seeds_text, seeds_text);
  if (seeds < 1 || seeds > 10000) throw po::error("--seeds must be 1 to 10000, got " + seeds_text);
  o.seeds = static_cast<unsigned>(seeds);
  o.first_seed = cli::parse_unsigned("--first-seed", first_text, first_text);
  if (o.first_seed + seeds - 1 < o.first_seed)
    throw po::error("--first-seed " + first_text + ": the seeds overflow");
  if (o.jobs == 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  if (o.out_dir.empty()) o.out_dir = o.build_dir + "/regress";
  if (o.suites_file.empty()) o.suites_file = o.build_dir + "/randomized_suites.txt";
  return true;
}

struct Suite {
  std::string name, path;
};

// "name path" a line, as tests/CMakeLists.txt writes them.
std::vector<Suite> read_suites(const std::string& file, const std::string& only) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file + ": cannot open (run make build first)");
  std::vector<Suite> suites;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::istringstream fields(line);
    Suite s;
    if (!(fields >> s.name >> s.path)) {
      throw std::invalid_argument(file + ": line " + std::to_string(number) +
                                  ": expected 'name path'");
    }
    if (!fs::exists(s.path))
      throw std::invalid_argument(file + ": line " + std::to_string(number) + ": " + s.path +
                                  " does not exist (run make build)");
    if (only.empty() || s.name.find(only) != std::string::npos) suites.push_back(std::move(s));
  }
  if (suites.empty())
    throw std::invalid_argument(file + ": no suite" +
                                (only.empty() ? "" : " matches --only " + only));
  return suites;
}

struct CaseResult {
  std::string name;  // Suite.Test as gtest names it
  double time_s = 0;
  bool failed = false, skipped = false;
  std::string failure;  // the first failure's message
};

// The testcases of one gtest XML report; throws std::runtime_error naming the file when it is
// missing or not gtest's XML (a run that crashed before writing it).
std::vector<CaseResult> read_gtest_xml(const std::string& path) {
  pt::ptree root;
  try {
    pt::read_xml(path, root);
  } catch (const pt::xml_parser_error& e) {
    throw std::runtime_error(path + ": no gtest XML report (" + e.message() + ")");
  }
  std::vector<CaseResult> cases;
  for (const auto& [tag, suite] : root.get_child("testsuites")) {
    if (tag != "testsuite") continue;
    for (const auto& [ctag, c] : suite) {
      if (ctag != "testcase") continue;
      CaseResult r;
      r.name =
          c.get<std::string>("<xmlattr>.classname") + "." + c.get<std::string>("<xmlattr>.name");
      r.time_s = c.get<double>("<xmlattr>.time", 0);
      r.skipped = c.get<std::string>("<xmlattr>.result", "") == "skipped";
      for (const auto& [ftag, f] : c) {
        if (ftag != "failure") continue;
        if (!r.failed) r.failure = f.get<std::string>("<xmlattr>.message", "");
        r.failed = true;
      }
      cases.push_back(std::move(r));
    }
  }
  return cases;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

struct Run {
  const Suite* suite = nullptr;
  std::uint64_t seed = 0;
  std::string xml, log;
  JobResult job;
  std::vector<CaseResult> cases;
  std::string error;  // the run itself failed: crashed, no report
};

std::string replay_command(const Run& run, const std::string& test) {
  return "EMOCOSIM_SEED=" + std::to_string(run.seed) + " " + run.suite->path +
         " --gtest_filter=" + test;
}

std::string junit(const std::vector<Run>& runs) {
  std::ostringstream x;
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const auto& r : runs) {
    tests += r.cases.size() + (r.error.empty() ? 0 : 1);
    errors += r.error.empty() ? 0 : 1;
    for (const auto& c : r.cases) failures += c.failed ? 1 : 0;
  }
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"emoregress\" tests=\""
    << tests << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n";
  for (const auto& r : runs) {
    const std::string seed = std::to_string(r.seed);
    x << "  <testsuite name=\"" << xml_escape(r.suite->name) << " seed " << seed << "\" tests=\""
      << r.cases.size() + (r.error.empty() ? 0 : 1) << "\">\n"
      << "    <properties><property name=\"seed\" value=\"" << seed << "\"/></properties>\n";
    for (const auto& c : r.cases) {
      x << "    <testcase classname=\"" << xml_escape(r.suite->name) << "\" name=\""
        << xml_escape(c.name) << " [seed " << seed << "]\" time=\"" << c.time_s << "\">\n"
        << "      <properties><property name=\"seed\" value=\"" << seed << "\"/>"
        << "<property name=\"replay\" value=\"" << xml_escape(replay_command(r, c.name))
        << "\"/></properties>\n";
      if (c.failed) x << "      <failure message=\"" << xml_escape(c.failure) << "\"/>\n";
      if (c.skipped) x << "      <skipped/>\n";
      x << "    </testcase>\n";
    }
    if (!r.error.empty()) {
      x << "    <testcase classname=\"" << xml_escape(r.suite->name) << "\" name=\"(the run) [seed "
        << seed << "]\">\n      <error message=\"" << xml_escape(r.error)
        << "\"/>\n    </testcase>\n";
    }
    x << "  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

// One job a suite x seed, each writing its GoogleTest XML beside its log in the output folder.
void plan_runs(const RegressOptions& o, const std::vector<Suite>& suites, std::vector<Run>& runs,
               std::vector<Job>& jobs) {
  for (unsigned k = 0; k < o.seeds; ++k) {
    for (const auto& s : suites) {
      Run r;
      r.suite = &s;
      r.seed = o.first_seed + k;
      const std::string stem = o.out_dir + "/" + s.name + ".seed" + std::to_string(r.seed);
      r.xml = stem + ".xml";
      r.log = stem + ".log";
      fs::remove(r.xml);
      jobs.push_back({s.name + " seed " + std::to_string(r.seed),
                      {"/usr/bin/env", "EMOCOSIM_SEED=" + std::to_string(r.seed), s.path,
                       "--gtest_output=xml:" + r.xml},
                      r.log});
      runs.push_back(std::move(r));
    }
  }
}

// Reads each run's XML back; whether every run passed.
bool collect(std::vector<Run>& runs, const std::vector<JobResult>& results) {
  bool all_passed = true;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    Run& r = runs[i];
    r.job = results[i];
    try {
      r.cases = read_gtest_xml(r.xml);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    if (!r.job.failure.empty()) {
      r.error = r.job.failure + (r.job.where.empty() ? "" : " (" + r.job.where + ")") +
                (r.error.empty() ? "" : "; " + r.error);
    }
    const bool any_failed =
        std::any_of(r.cases.begin(), r.cases.end(), [](const CaseResult& c) { return c.failed; });
    // A non-zero exit without a failing testcase is a run that ended badly (a crash after the
    // report).
    if (r.job.exit_status != 0 && !any_failed && r.error.empty())
      r.error = "exit " + std::to_string(r.job.exit_status);
    all_passed = all_passed && !any_failed && r.error.empty();
  }
  return all_passed;
}

// suite x seed: tests passed / tests run.
void print_table(const RegressOptions& o, const std::vector<Suite>& suites,
                 const std::vector<Run>& runs) {
  std::printf("\n  %-28s", "suite");
  for (unsigned k = 0; k < o.seeds; ++k)
    std::printf(" %12s", ("seed " + std::to_string(o.first_seed + k)).c_str());
  std::printf("\n");
  for (const auto& s : suites) {
    std::printf("  %-28s", s.name.c_str());
    for (const auto& r : runs) {
      if (r.suite != &s) continue;
      std::size_t passed = 0;
      for (const auto& c : r.cases) passed += c.failed ? 0 : 1;
      const std::string cell = !r.error.empty()
                                   ? "ERROR"
                                   : std::to_string(passed) + "/" + std::to_string(r.cases.size());
      std::printf(" %12s", cell.c_str());
    }
    std::printf("\n");
  }
}

// Each failure with the command that replays it; how many there were.
std::size_t print_failures(const std::vector<Run>& runs) {
  std::size_t failures = 0;
  for (const auto& r : runs) {
    if (!r.error.empty()) {
      ++failures;
      std::printf("FAILED %s seed %llu: %s (log %s); replay: EMOCOSIM_SEED=%llu %s\n",
                  r.suite->name.c_str(), static_cast<unsigned long long>(r.seed), r.error.c_str(),
                  r.log.c_str(), static_cast<unsigned long long>(r.seed), r.suite->path.c_str());
    }
    for (const auto& c : r.cases) {
      if (!c.failed) continue;
      ++failures;
      std::printf("FAILED %s seed %llu; replay: %s\n", c.name.c_str(),
                  static_cast<unsigned long long>(r.seed), replay_command(r, c.name).c_str());
    }
  }
  return failures;
}

int run(int argc, char** argv) {
  RegressOptions o;
  if (!read_options(argc, argv, o)) return cli::ExitOk;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Suite> suites = read_suites(o.suites_file, o.only);
  fs::create_directories(o.out_dir);

  std::vector<Run> runs;
  std::vector<Job> jobs;
  plan_runs(o, suites, runs, jobs);
  // Each suite x seed is one job (with --launcher slurm one array task), read back from its XML.
  const auto launcher = make_launcher(o.launcher, o.jobs, o.out_dir + "/slurm", "emoregress");
  std::printf("emoregress: %zu randomized suite(s) x %u seed(s) (%llu to %llu), %s (%s)\n",
              suites.size(), o.seeds, static_cast<unsigned long long>(o.first_seed),
              static_cast<unsigned long long>(o.first_seed + o.seeds - 1),
              launcher->description().c_str(), machine_description().c_str());
  std::fflush(stdout);
  std::size_t done = 0;
  const auto results = launcher->run(jobs, [&](std::size_t, const JobResult& r) {
    std::printf("  [%zu/%zu %5.0f s] %s: %s, %.1f s\n", ++done, jobs.size(), seconds_since(start),
                r.name.c_str(), failure_text(r).empty() ? "passed" : "FAILED", r.wall_s);
    std::fflush(stdout);
  });

  const bool all_passed = collect(runs, results);
  print_table(o, suites, runs);
  const std::string junit_path = o.out_dir + "/junit.xml";
  write_text_file(junit_path, junit(runs));
  const std::size_t failures = print_failures(runs);
  std::printf("%s; wrote %s; run time %s\n",
              all_passed ? "every test passed with every seed"
                         : (std::to_string(failures) + " failure(s)").c_str(),
              junit_path.c_str(), run_time_text(seconds_since(start)).c_str());
  return all_passed ? cli::ExitOk : cli::ExitFail;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_tool({"emoregress", "emoregress --help"}, [&] { return run(argc, argv); });
}
