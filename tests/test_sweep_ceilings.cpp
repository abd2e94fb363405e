// SPDX-License-Identifier: Apache-2.0
// The replica sweep's arithmetic: compute ceiling = R x Fmax(R) x utilization, link
// ceiling = the link preset's contribution rate at 24 B, where each configuration turns
// link-bound, and how the plan sizes its points.
#include <gtest/gtest.h>

#include "evaluation/sweep_ceilings.hpp"
#include "evaluation/sweep_plan.hpp"
#include "paper/platform_presets.hpp"

using namespace emo;
using namespace emo::evaluation;
using paper::find_device;
using paper::find_link;

TEST(SweepCeilings, ComputeIsReplicasTimesFmaxTimesUtilization) {
  // The paper's text (§4.2.1): one operator delivers one contribution a cycle, 265 MOPS on
  // Stratix III and 311 on Stratix IV; Tables 7/8 give the clocks those figures round.
  EXPECT_NEAR(compute_ceiling_mops(1, paper::fmax_for(find_device("stratix3"), 1).mhz, 1.0), 265,
              1.0);
  EXPECT_NEAR(compute_ceiling_mops(1, paper::fmax_for(find_device("stratix4"), 1).mhz, 1.0), 311,
              1.0);
  // Linear in replicas and in utilization: doubling either doubles the ceiling, none gives none.
  for (double fmax : {100.0, 230.47}) {
    const double one = compute_ceiling_mops(1, fmax, 1.0);
    EXPECT_DOUBLE_EQ(compute_ceiling_mops(8, fmax, 1.0), 8 * one);
    EXPECT_DOUBLE_EQ(compute_ceiling_mops(8, fmax, 0.5), 4 * one);
    EXPECT_EQ(compute_ceiling_mops(8, fmax, 0.0), 0.0);
  }
  // At the paper's measured points.
  const Ceilings s4 =
      ceilings_for(paper::find_device("stratix4"), paper::find_link("pcie-paper"), 8, 0.99984);
  EXPECT_DOUBLE_EQ(s4.fmax_mhz, 230.47);
  EXPECT_FALSE(s4.fmax_extrapolated);
  EXPECT_DOUBLE_EQ(s4.compute_mops, 8 * 230.47 * 0.99984);
  const Ceilings s3 =
      ceilings_for(paper::find_device("stratix3"), paper::find_link("ethernet-10g"), 1, 1.0);
  EXPECT_DOUBLE_EQ(s3.compute_mops, 265.67);
  // Interpolated between Table 8's 1 and 4 replicas: a third of the way.
  const Ceilings s3r2 =
      ceilings_for(paper::find_device("stratix3"), paper::find_link("ethernet-10g"), 2, 0.5);
  EXPECT_NEAR(s3r2.fmax_mhz, 265.67 + (253.42 - 265.67) / 3, 1e-9);
  EXPECT_NEAR(s3r2.compute_mops, 2 * s3r2.fmax_mhz * 0.5, 1e-9);
  EXPECT_FALSE(s3r2.fmax_extrapolated);
}

TEST(SweepCeilings, BeyondTheMeasuredPointsFmaxIsExtrapolatedAndMarked) {
  const Ceilings s4r16 =
      ceilings_for(paper::find_device("stratix4"), paper::find_link("pcie-paper"), 16, 1.0);
  EXPECT_TRUE(s4r16.fmax_extrapolated);
  EXPECT_NEAR(s4r16.fmax_mhz, 230.47 + 8 * (230.47 - 269.54) / 4, 1e-9);
  EXPECT_NEAR(s4r16.compute_mops, 16 * s4r16.fmax_mhz, 1e-9);
  EXPECT_TRUE(ceilings_for(paper::find_device("stratix3"), paper::find_link("pcie-paper"), 8, 1.0)
                  .fmax_extrapolated);
  EXPECT_FALSE(ceilings_for(paper::find_device("stratix3"), paper::find_link("pcie-paper"), 7, 1.0)
                   .fmax_extrapolated);
}

TEST(SweepCeilings, LinkIsThePresetsContributionRateAt24Bytes) {
  EXPECT_NEAR(link_ceiling_mops(paper::find_link("pcie-paper")), 40e9 / 192 / 1e6, 1e-9);  // 208.3
  EXPECT_NEAR(link_ceiling_mops(paper::find_link("ethernet-10g")), 10e9 * 216.0 / 282.0 / 192 / 1e6,
              1e-9);  // 39.9
  EXPECT_NEAR(link_ceiling_mops(paper::find_link("pcie-gen2-x8")), 32e9 * 256.0 / 280.0 / 192 / 1e6,
              1e-9);
  for (const auto& l : paper::link_presets()) {
    EXPECT_DOUBLE_EQ(link_ceiling_mops(l), paper::link_contribution_rate(l, 24) / 1e6) << l.name;
    EXPECT_DOUBLE_EQ(ceilings_for(paper::find_device("stratix4"), l, 3, 0.9).link_mops,
                     link_ceiling_mops(l))
        << l.name;
  }
}

// The compact stream: 4 B of appraisal, a 1-byte table index and the slot's flag bit, 41 bits a
// contribution; jumbo frames pay the same 66 B of Ethernet, IP and UDP over 8972 B of payload.
TEST(SweepCeilings, TheCompactLinkIsThePresetsRateAtFiveBytesAndAFlagBit) {
  using emo::StreamForm;
  EXPECT_NEAR(link_ceiling_mops(paper::find_link("pcie-paper"), StreamForm::Compact),
              40e9 / 41 / 1e6, 1e-9);  // 975.6
  EXPECT_NEAR(link_ceiling_mops(paper::find_link("ethernet-10g"), StreamForm::Compact),
              10e9 * 216.0 / 282.0 / 41 / 1e6, 1e-9);  // 186.8
  EXPECT_NEAR(link_ceiling_mops(paper::find_link("ethernet-10g-jumbo"), StreamForm::Compact),
              10e9 * 8972.0 / 9038.0 / 41 / 1e6, 1e-9);  // 242.1
  for (const auto& l : paper::link_presets()) {
    EXPECT_DOUBLE_EQ(
        ceilings_for(paper::find_device("stratix3"), l, 2, 1.0, StreamForm::Compact).link_mops,
        link_ceiling_mops(l, StreamForm::Compact))
        << l.name;
  }
}

TEST(SweepCeilings, TheLowerCeilingSaysWhereAConfigurationTurnsLinkBound) {
  const std::vector<double> full(16, 1.0);
  // The paper's pair are link-bound from one replica: 311.53 > 208.3 and 265.67 > 39.9.
  EXPECT_EQ(first_link_bound_replicas(paper::find_device("stratix4"),
                                      paper::find_link("pcie-paper"), 16, full),
            1);
  EXPECT_EQ(first_link_bound_replicas(paper::find_device("stratix3"),
                                      paper::find_link("ethernet-10g"), 16, full),
            1);
  // PCIe 3.0 x8 carries 300.5 M/s: one Stratix III replica (265.67) is under it, two are over.
  EXPECT_EQ(first_link_bound_replicas(paper::find_device("stratix3"),
                                      paper::find_link("pcie-gen3-x8"), 16, full),
            2);
  // PCIe 4.0 x16 carries 1200.3 M/s: Stratix III at 5 replicas does 1194.1, at 6 1345.4.
  EXPECT_EQ(first_link_bound_replicas(paper::find_device("stratix3"),
                                      paper::find_link("pcie-gen4-x16"), 16, full),
            6);
  EXPECT_EQ(first_link_bound_replicas(paper::find_device("stratix4"),
                                      paper::find_link("pcie-gen4-x16"), 16, full),
            5);
  // Within the device's capacity only, Stratix III behind PCIe 4.0 x16 stays compute-bound up to 5.
  EXPECT_EQ(first_link_bound_replicas(paper::find_device("stratix3"),
                                      paper::find_link("pcie-gen4-x16"), 5, full),
            0);
  const Ceilings c =
      ceilings_for(paper::find_device("stratix4"), paper::find_link("pcie-gen4-x16"), 4, 1.0);
  EXPECT_EQ(c.bound(), Bound::Compute);
  EXPECT_DOUBLE_EQ(c.lower_mops(), c.compute_mops);
}

TEST(SweepPlan, EveryPointRunsTheRulesCycleSize) {
  SweepPlanRule rule;
  rule.devices = {"stratix3", "stratix4"};
  rule.links = {"pcie-paper", "ethernet-10g", "pcie-gen4-x16"};
  rule.replica_counts = {1, 4, 8, 16};
  const auto full = plan_sweep(rule);
  ASSERT_EQ(full.size(), 2u * 3u * 4u);
  for (const auto& p : full) {
    EXPECT_TRUE(p.full_size) << p.device << " " << p.link << " " << p.replicas;
    EXPECT_EQ(p.contributions, rule.full_contributions);
    EXPECT_DOUBLE_EQ(
        p.estimated_replica_cycles,
        estimated_replica_cycles(p.device, p.link, p.replicas, rule.full_contributions));
  }
  // Device-major, then link, then replica count.
  EXPECT_EQ(full[0].device, "stratix3");
  EXPECT_EQ(full[0].link, "pcie-paper");
  EXPECT_EQ(full[5].link, "ethernet-10g");
  EXPECT_EQ(full[5].replicas, 4);
  EXPECT_EQ(full[12].device, "stratix4");

  rule.contributions = 250'000;
  for (const auto& p : plan_sweep(rule)) {
    EXPECT_FALSE(p.full_size);
    EXPECT_EQ(p.contributions, 250'000u);
  }
  rule.contributions = rule.full_contributions + 1;
  EXPECT_THROW(plan_sweep(rule), std::invalid_argument);

  // A compute-bound point costs N replica-cycles whatever R.
  EXPECT_DOUBLE_EQ(estimated_replica_cycles("stratix3", "pcie-gen4-x16", 4, 2'000'000), 2e6);
  // A link-bound one N x Fmax / link rate cycles of R replicas.
  EXPECT_NEAR(estimated_replica_cycles("stratix4", "pcie-paper", 8, 2'000'000),
              2e6 / (40e9 / 192) * 230.47e6 * 8, 1);
}

TEST(SweepPlan, UnknownPresetsAreNamed) {
  SweepPlanRule rule;
  rule.devices = {"stratix5"};
  rule.links = {"pcie-paper"};
  rule.replica_counts = {1};
  try {
    plan_sweep(rule);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stratix5"), std::string::npos);
  }
}
