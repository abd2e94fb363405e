// SPDX-License-Identifier: Apache-2.0
// A small replica sweep run for real: co-simulated points, run through the sweep's job
// pool (one at a time here: the suite itself runs tests in parallel), lie under both ceilings,
// and the link-bound ones close to the link's (the full-size figures, within a few percent of the
// lower ceiling, are measured by `make sweep` and recorded in docs/results.md: they take minutes,
// not a test's seconds).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "evaluation/cosim_json.hpp"
#include "evaluation/jobs/job_pool.hpp"
#include "evaluation/multicore_capacity.hpp"
#include "evaluation/sweep_results.hpp"
#include "paper/scenario.hpp"

using namespace emo::evaluation;

namespace {

struct SmallPoint {
  const char* device;
  const char* link;
  int replicas;
  emo::StreamForm form = emo::StreamForm::Paper;
};

}  // namespace

TEST(SweepPoints, CosimulatedPointsLieUnderBothCeilings) {
  // A compute-bound point (one Stratix III replica behind PCIe 4.0 x16), link-bound ones on the
  // paper's two links, one with extrapolated Fmax beyond the device, and the compact stream on the
  // paper's PCIe and on jumbo-frame 10 GbE.
  using emo::StreamForm;
  const std::vector<SmallPoint> points = {
      {"stratix3", "pcie-gen4-x16", 1},
      {"stratix4", "pcie-paper", 8},
      {"stratix3", "ethernet-10g", 2},
      {"stratix4", "pcie-gen3-x8", 16},
      {"stratix4", "pcie-paper", 8, StreamForm::Compact},
      {"stratix3", "ethernet-10g-jumbo", 7, StreamForm::Compact}};
  const std::string dir = ::testing::TempDir();
  std::vector<Job> jobs;
  std::vector<SweepPoint> plan;
  for (const auto& p : points) {
    // A compact cycle is five times as quick on the link: the table load before it (some 11 us)
    // would be a large part of a 20 k cycle's t_e, so it runs ten times the contributions.
    const std::uint64_t contributions = p.form == StreamForm::Compact ? 200'000 : 20'000;
    const std::string form = emo::stream_form_name(p.form);
    const std::string stem = dir + "/sweep_point_" + p.device + "_" + p.link + "_" +
                             std::to_string(p.replicas) + "_" + form;
    jobs.push_back({stem,
                    {EMOCOSIM_BINARY, "run", "--scenario", "complex/relaxed/2.0", "--seed", "1",
                     "--contributions", std::to_string(contributions), "--device", p.device,
                     "--link", p.link, "--replicas", std::to_string(p.replicas), "--stream", form,
                     "--json", stem + ".json", "--no-progress"},
                    stem + ".log"});
    SweepPoint sp;
    sp.device = p.device;
    sp.link = p.link;
    sp.replicas = p.replicas;
    sp.form = p.form;
    sp.contributions = contributions;
    plan.push_back(sp);
  }
  const auto results = run_jobs(jobs, 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(results[i].exit_status, 0)
        << jobs[i].name << ": " << results[i].failure << " (log " << jobs[i].log_path << ")";
    const CosimPoint measured = read_cosim_json(jobs[i].name + ".json");
    ASSERT_TRUE(measured.ok) << measured.error;
    EXPECT_EQ(measured.mismatched, 0u);
    EXPECT_GT(measured.contributions, plan[i].contributions * 99 / 100);
    EXPECT_EQ(measured.form, emo::stream_form_name(points[i].form)) << jobs[i].name;
    const SweepResult r = evaluate_sweep_point(plan[i], measured);
    EXPECT_TRUE(r.under_both()) << jobs[i].name << ": " << measured.mops << " MOPS, compute "
                                << r.ceilings.compute_mops << ", link " << r.ceilings.link_mops;
    // The JSON's own ceilings agree with the sweep's arithmetic.
    const double json_link = points[i].form == StreamForm::Paper
                                 ? measured.link_ceiling_mops
                                 : measured.compact_link_ceiling_mops;
    EXPECT_NEAR(json_link, r.ceilings.link_mops, 1e-6 * r.ceilings.link_mops);
    EXPECT_NEAR(measured.fmax_mhz, r.ceilings.fmax_mhz, 1e-6);
    EXPECT_EQ(measured.fmax_extrapolated, r.ceilings.fmax_extrapolated);
    if (r.ceilings.bound() == Bound::Link) {
      // Even a 20 k cycle is long enough for the link to dominate: within 10 % of its ceiling
      // (the stream's framing costs 0.5 %; the rest is the fixed latency of link and pipeline).
      EXPECT_GT(r.fraction_of_lower(), 0.90) << jobs[i].name;
    }
  }
  EXPECT_EQ(evaluate_sweep_point(plan[0], read_cosim_json(jobs[0].name + ".json")).ceilings.bound(),
            Bound::Compute);
}

// Throughput where the processor is the limit: a compute-bound configuration must reach its
// compute ceiling R x Fmax(R) x slot utilization, less only the fixed latency of the link and the
// pipeline (a fixed few hundred cycles against the N / R = 100 000 of the cycle: under 1 % here).
// A processor that took a beat only every other cycle would reach half of it.
TEST(SweepPoints, ComputeBoundPointsReachTheComputeCeiling) {
  const std::vector<SmallPoint> points = {{"stratix3", "pcie-gen4-x16", 1},
                                          {"stratix4", "pcie-gen4-x16", 4}};
  const std::string dir = ::testing::TempDir();
  for (const auto& p : points) {
    const std::string stem = dir + "/compute_point_" + p.device + "_" + std::to_string(p.replicas);
    const std::uint64_t contributions = 100'000 * static_cast<std::uint64_t>(p.replicas);
    const auto r = run_jobs(
        {{stem,
          {EMOCOSIM_BINARY, "run", "--scenario", "complex/relaxed/2.0", "--seed", "1",
           "--contributions", std::to_string(contributions), "--device", p.device, "--link", p.link,
           "--replicas", std::to_string(p.replicas), "--json", stem + ".json", "--no-progress"},
          stem + ".log"}},
        1);
    ASSERT_EQ(r[0].exit_status, 0) << stem << ": " << r[0].failure << " (log " << stem << ".log)";
    const CosimPoint measured = read_cosim_json(stem + ".json");
    ASSERT_TRUE(measured.ok) << measured.error;
    SweepPoint sp;
    sp.device = p.device;
    sp.link = p.link;
    sp.replicas = p.replicas;
    sp.contributions = contributions;
    const SweepResult result = evaluate_sweep_point(sp, measured);
    ASSERT_EQ(result.ceilings.bound(), Bound::Compute) << stem;
    EXPECT_GT(result.fraction_of_lower(), 0.99)
        << stem << ": " << measured.mops << " MOPS against a compute ceiling of "
        << result.ceilings.compute_mops;
    EXPECT_LE(result.fraction_of_lower(), 1.0) << stem;
  }
}

// --reuse: a reused point made with other settings is refused before anything runs, naming the
// file and the setting; one made with the run's settings is taken.
TEST(SweepReuse, APointOfAnotherSeedIsRefusedBeforeAnythingRuns) {
  const std::string dir = ::testing::TempDir() + "/sweep_reuse";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/points");
  const std::string point = dir + "/points/stratix3_pcie-paper_r1_n20000.json";
  const auto made =
      run_jobs({{"seed 2 point",
                 {EMOCOSIM_BINARY, "run", "--scenario", "complex/relaxed/2.0", "--seed", "2",
                  "--contributions", "20000", "--device", "stratix3", "--link", "pcie-paper",
                  "--replicas", "1", "--json", point, "--no-progress"},
                 dir + "/made.log"}},
               1);
  ASSERT_EQ(made[0].exit_status, 0);
  EXPECT_EQ(
      read_reused_cosim_json(point, {"complex/relaxed/2.0", "stratix3", "pcie-paper", 1, 2}).seed,
      2u);
  try {
    read_reused_cosim_json(point, {"complex/relaxed/2.0", "stratix3", "pcie-paper", 1, 1});
    FAIL() << "a seed-2 report was taken for seed 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(point), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("seed 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      read_reused_cosim_json(point, {"complex/relaxed/2.0", "stratix3", "pcie-paper", 2, 2}),
      std::invalid_argument);

  // The tool: exit 2 and one line, and no point run (the log of the first job would be there).
  const std::string log = dir + "/emosweep.log";
  const auto r =
      run_jobs({{"emosweep --reuse",
                 {EMOSWEEP_BINARY, "--quick", "--replicas", "1", "--contributions", "20000",
                  "--seed", "1", "--reuse", "--out", dir, "--emocosim", EMOCOSIM_BINARY},
                 log}},
               1);
  EXPECT_EQ(r[0].exit_status, 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(point + ": reused report made with seed 2, this run asks for 1"),
            std::string::npos)
      << text;
  EXPECT_FALSE(std::filesystem::exists(dir + "/points/stratix4_pcie-paper_r1_n20000.log"))
      << "a point ran";
}

// emoreport --reuse: multicore measurements made with another seed are refused, naming the file.
TEST(ReportReuse, MulticoreMeasurementsOfAnotherSeedAreRefused) {
  const std::string dir = ::testing::TempDir() + "/report_reuse";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<MulticoreMeasurement> rows;
  for (const auto& s : emo::paper::all_scenarios()) {
    for (std::size_t cores : {1, 2}) {
      for (const char* kernel : {"scalar", "vector"}) {
        MulticoreMeasurement m;
        m.scenario = s.name();
        m.cores = cores;
        m.kernel = kernel;
        m.median_t_e_s = 0.01;
        m.median_mops = 30;
        m.min_mops = 29;
        m.states_equal_golden = true;
        m.seed = 2;
        m.cycles = 2;
        rows.push_back(m);
      }
    }
  }
  const std::string csv = dir + "/multicore.csv";
  std::ofstream(csv) << multicore_measurements_csv(rows);
  ASSERT_EQ(read_multicore_measurements_csv(csv).front().seed, 2u);
  const std::string log = dir + "/emoreport.log";
  const auto r = run_jobs({{"emoreport --reuse",
                            {EMOREPORT_BINARY, "--quick", "--seed", "1", "--reuse", "--out", dir,
                             "--emocosim", EMOCOSIM_BINARY},
                            log}},
                          1);
  EXPECT_EQ(r[0].exit_status, 2);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(
      text.find(csv +
                ": reused measurements made with seed 2 and 2 cycles, this run asks for seed 1"),
      std::string::npos)
      << text;
  EXPECT_TRUE(!std::filesystem::exists(dir + "/cosim") || std::filesystem::is_empty(dir + "/cosim"))
      << "a co-simulation ran";
}

// One slot: the jobs start costliest first (ties in the given order), and the results still
// come back in the given order.
TEST(SweepJobPool, StartsTheCostliestFirst) {
  const std::string order = ::testing::TempDir() + "/pool_order.txt";
  std::remove(order.c_str());
  auto job = [&](const std::string& name, double cost) {
    return Job{name, {"/bin/sh", "-c", "echo " + name + " >> " + order}, "", cost};
  };
  const std::vector<Job> jobs = {job("a", 1), job("b", 5), job("c", 1), job("d", 9)};
  std::vector<std::size_t> done;
  const auto r = run_jobs(jobs, 1, [&](std::size_t i, const JobResult&) { done.push_back(i); });
  EXPECT_EQ(done, (std::vector<std::size_t>{3, 1, 0, 2}));
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].name, "a");
  EXPECT_EQ(r[3].name, "d");
  std::ifstream in(order);
  std::string line, started;
  while (std::getline(in, line)) started += line;
  EXPECT_EQ(started, "dbac");
}

TEST(SweepJobPool, RunsEveryJobAndReportsHowEachEnded) {
  const std::string dir = ::testing::TempDir();
  const std::vector<Job> jobs = {
      {"ok", {"/bin/sh", "-c", "echo hello"}, dir + "/pool_ok.log"},
      {"exit3", {"/bin/sh", "-c", "exit 3"}, dir + "/pool_exit3.log"},
      {"missing", {"/nonexistent/program"}, dir + "/pool_missing.log"},
      {"killed", {"/bin/sh", "-c", "kill -9 $$"}, dir + "/pool_killed.log"},
      {"ok2", {"/bin/sh", "-c", "true"}, ""},
  };
  std::vector<std::size_t> done;
  const auto r = run_jobs(jobs, 2, [&](std::size_t i, const JobResult&) { done.push_back(i); });
  ASSERT_EQ(r.size(), jobs.size());
  EXPECT_EQ(done.size(), jobs.size());
  EXPECT_EQ(r[0].exit_status, 0);
  EXPECT_EQ(r[0].name, "ok");
  EXPECT_EQ(r[1].exit_status, 3);
  EXPECT_EQ(r[2].exit_status, 127);
  EXPECT_FALSE(r[2].failure.empty());
  EXPECT_EQ(r[3].exit_status, -1);
  EXPECT_NE(r[3].failure.find("signal 9"), std::string::npos);
  EXPECT_EQ(r[4].exit_status, 0);
  std::ifstream log(dir + "/pool_ok.log");
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "hello");
  EXPECT_THROW(run_jobs(jobs, 0), std::invalid_argument);
}
