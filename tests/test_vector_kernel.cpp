// SPDX-License-Identifier: Apache-2.0
// The vectorised kernel (golden/vector_kernel.hpp) on every Highway target this CPU can run, each
// forced in turn: its exp equals the scalar model fp_exp on all 2^32 inputs, and its contribution
// values and emotion states equal the scalar golden model bit for bit on the edge-case
// contributions, on batches of every size around the vector width, on random contributions and
// on every committed trace (whose digests it must also reproduce); and the same for its compact
// entry points (appraisals and a parameter table's indices), on tables of every size from 1 to 256
// entries.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "core/digest.hpp"
#include "golden/emotion_batch.hpp"
#include "golden/emotion_model.hpp"
#include "golden/fp_bits.hpp"
#include "golden/fp_ops.hpp"
#include "golden/vector_kernel.hpp"
#include "tests/hex_text.hpp"
#include "tests/test_seed.hpp"
#include "tests/trace_test_files.hpp"
#include "workload/trace/binary_trace.hpp"
#include "workload/trace/csv_trace.hpp"

namespace emo {
namespace {

using golden::bits_of;
using golden::VectorKernel;
using test::hex;

const std::vector<VectorKernel>& kernels() {
  static const std::vector<VectorKernel> all = golden::runnable_vector_kernels();
  return all;
}

TEST(VectorKernel, TheDispatchedTargetIsTheBestRunnableOneAndTheScalarFallbackIsAmongThem) {
  ASSERT_FALSE(kernels().empty());
  for (const VectorKernel& k : kernels()) {
    std::printf("runnable target %s: %zu float lanes\n", k.name, k.float_lanes);
    EXPECT_NE(k.exp, nullptr);
    EXPECT_NE(k.contribution_values, nullptr);
    EXPECT_NE(k.column_contribution_values, nullptr);
  }
  EXPECT_EQ(golden::dispatched_vector_kernel().target, kernels().front().target);
  EXPECT_STREQ(kernels().back().name, "SCALAR");
  EXPECT_EQ(kernels().back().float_lanes, 1u);
  // Forcing a target really selects it: the targets found are distinct.
  for (std::size_t i = 1; i < kernels().size(); ++i)
    EXPECT_NE(kernels()[i].target, kernels()[i - 1].target);
}

// ---- exp on every input ------------------------------------------------------------------------

struct ExpMismatch {
  std::uint32_t input, vector, scalar;
};

struct TargetExpCheck {
  std::uint64_t mismatches = 0;
  std::vector<ExpMismatch> first;
};

constexpr std::size_t ReportedMismatches = 8;

// Inputs [begin, end) of the given targets (indices into kernels()) against fp_exp, computed once
// per chunk.
std::vector<TargetExpCheck> check_exp_slice(const std::vector<std::size_t>& targets,
                                            std::uint64_t begin, std::uint64_t end,
                                            std::uint64_t stride, std::uint64_t chunk) {
  std::vector<TargetExpCheck> checks(targets.size());
  std::vector<std::uint32_t> in(chunk), scalar(chunk), vector(chunk);
  for (std::uint64_t lo = begin; lo < end; lo += stride) {
    const std::size_t n = static_cast<std::size_t>(std::min(chunk, end - lo));
    for (std::size_t i = 0; i < n; ++i) {
      in[i] = static_cast<std::uint32_t>(lo + i);
      scalar[i] = golden::fp_exp(in[i]);
    }
    for (std::size_t t = 0; t < targets.size(); ++t) {
      kernels()[targets[t]].exp(in.data(), vector.data(), n);
      for (std::size_t i = 0; i < n; ++i) {
        if (vector[i] == scalar[i]) continue;
        if (checks[t].first.size() < ReportedMismatches)
          checks[t].first.push_back({in[i], vector[i], scalar[i]});
        ++checks[t].mismatches;
      }
    }
  }
  return checks;
}

// The given targets' exp against fp_exp on all 2^32 inputs, on every core.
void expect_exp_equals_the_scalar_model_on_all_inputs(const std::vector<std::size_t>& targets) {
  const unsigned threads = std::max(2u, std::thread::hardware_concurrency());
  constexpr std::uint64_t Chunk = 1u << 16;
  constexpr std::uint64_t All = std::uint64_t{1} << 32;
  std::vector<std::vector<TargetExpCheck>> partial(threads);
  std::vector<std::thread> workers;
  // Interleaved chunks, so that every thread gets its share of the costly exponents.
  for (unsigned w = 0; w < threads; ++w) {
    workers.emplace_back(
        [&, w] { partial[w] = check_exp_slice(targets, w * Chunk, All, threads * Chunk, Chunk); });
  }
  for (auto& w : workers) w.join();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const char* name = kernels()[targets[t]].name;
    std::uint64_t mismatches = 0;
    for (const auto& p : partial) {
      mismatches += p[t].mismatches;
      for (const ExpMismatch& m : p[t].first) {
        ADD_FAILURE() << name << ": exp(" << hex(m.input) << ") = " << hex(m.vector)
                      << ", the scalar model gives " << hex(m.scalar);
      }
    }
    std::printf("%s: 2^32 inputs, %llu mismatches\n", name,
                static_cast<unsigned long long>(mismatches));
    EXPECT_EQ(mismatches, 0u) << name;
  }
}

// The target the kernel dispatches to on this CPU (kernels().front(), checked above): the one
// every run uses, so make test checks it (label unit-slow).
TEST(VectorExp, EqualsTheScalarModelOnAllInputsOnTheDispatchedTarget) {
  ASSERT_FALSE(kernels().empty());
  expect_exp_equals_the_scalar_model_on_all_inputs({0});
}

// Every other runnable target, SCALAR included, which no run on this CPU dispatches to (benchmarks
// and tests force them): make regress's (label unit-slow-regress), not make test's.
TEST(VectorExp, EqualsTheScalarModelOnAllInputsOnEveryOtherTarget) {
  std::vector<std::size_t> others(kernels().size() > 1 ? kernels().size() - 1 : 0);
  std::iota(others.begin(), others.end(), std::size_t{1});
  if (others.empty()) GTEST_SKIP() << "the dispatched target is the only runnable one";
  expect_exp_equals_the_scalar_model_on_all_inputs(others);
}

// The inputs where the classes change, each beside its neighbours, in every lane position.
TEST(VectorExp, EqualsTheScalarModelOnSpecialInputsInEveryLane) {
  const std::vector<std::uint32_t> centres = {
      0x00000000u, 0x80000000u, 0x00000001u, 0x807FFFFFu, 0x00800000u,  // zeros, subnormals
      0x7F800000u, 0xFF800000u, 0x7F800001u, 0xFFC00000u, 0x7FFFFFFFu,  // inf, NaNs
      0x42B17217u, 0xC2CFF1B5u, 0xC2AEAC50u,  // last finite result, underflow to 0, first subnormal
                                              // result
      0x32800000u, 0xB2800000u, 0x3F800000u, 0xBF800000u,  // |x| = 2^-26, +-1
      0x42000000u, 0xC2000000u, 0x43000000u, 0xC3160000u,  // the tanh clamp, 128, -150
      0x7F7FFFFFu, 0xFF7FFFFFu};
  std::vector<std::uint32_t> inputs;
  for (const std::uint32_t c : centres) {
    for (std::uint32_t d = 0; d < 5; ++d) {
      inputs.push_back(c + d);
      inputs.push_back(c - d);
    }
  }
  for (const VectorKernel& k : kernels()) {
    // Every rotation puts every input in every lane, and the counts cover every tail length.
    for (std::size_t rotation = 0; rotation < k.float_lanes; ++rotation) {
      std::vector<std::uint32_t> in = inputs;
      std::rotate(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(rotation), in.end());
      for (std::size_t count = in.size() - k.float_lanes; count <= in.size(); ++count) {
        std::vector<std::uint32_t> out(count + 1, 0xDEADBEEFu);
        k.exp(in.data(), out.data(), count);
        for (std::size_t i = 0; i < count; ++i) {
          ASSERT_EQ(hex(out[i]), hex(golden::fp_exp(in[i])))
              << k.name << ": exp(" << hex(in[i]) << ")";
        }
        ASSERT_EQ(out[count], 0xDEADBEEFu) << k.name << " wrote past the end";
      }
    }
  }
}

// ---- contributions and emotions ----------------------------------------------------------------

constexpr std::uint32_t Nan = 0x7FC00000u, NegativeNan = 0xFFC00000u, SignallingNan = 0x7F800001u;
constexpr std::uint32_t Inf = 0x7F800000u, NegativeInf = 0xFF800000u;
constexpr std::uint32_t Subnormal = 0x00000001u, LargestSubnormal = 0x807FFFFFu;

// Every parameter of a few base contributions replaced in turn by each special value, and the
// appraisals that saturate tanh or sit at the threshold.
std::vector<Contribution> edge_case_contributions() {
  const std::vector<Contribution> bases = {
      {bits_of(0.5f), bits_of(0.5f), bits_of(3.0f), bits_of(-1.0f), bits_of(0.5f), bits_of(0.3f)},
      {bits_of(0.9f), bits_of(0.1f), bits_of(17.5f), bits_of(1.0f), bits_of(1.0f), bits_of(2.0f)},
      {bits_of(0.25f), bits_of(0.75f), bits_of(-8.0f), bits_of(0.5f), bits_of(2.0f),
       bits_of(-0.125f)},
  };
  const std::vector<std::uint32_t> specials = {Nan,
                                               NegativeNan,
                                               SignallingNan,
                                               0x7FFFFFFFu,
                                               Inf,
                                               NegativeInf,
                                               0x00000000u,
                                               0x80000000u,
                                               Subnormal,
                                               LargestSubnormal,
                                               bits_of(1e30f),
                                               bits_of(-1e30f),
                                               bits_of(3.4028235e38f),
                                               bits_of(1e-38f),
                                               bits_of(17.4f),
                                               bits_of(-17.4f),
                                               bits_of(16.0f),
                                               bits_of(1e-20f)};
  std::vector<Contribution> out = bases;
  for (const Contribution& base : bases) {
    for (std::uint32_t Contribution::*field : ContributionWords) {
      for (const std::uint32_t s : specials) {
        Contribution c = base;
        c.*field = s;
        out.push_back(c);
      }
    }
    Contribution zero_dx = base;  // th*(a) = -y0 dy exactly
    zero_dx.dx = 0;
    out.push_back(zero_dx);
    for (const float dx : {1e38f, -1e38f, 40.0f, -40.0f, 1e6f}) {  // saturating appraisals
      Contribution c = base;
      c.dx = bits_of(dx);
      out.push_back(c);
    }
    Contribution subnormal_result = base;  // a tiny w makes a subnormal contribution
    subnormal_result.w = bits_of(1e-40f);
    out.push_back(subnormal_result);
  }
  // The committed hand-made case: a - x0 overflows to inf, then inf * dx.
  out.push_back({bits_of(3.4028235e38f), bits_of(-3.4028235e38f), bits_of(1.0f), 0, bits_of(1.0f),
                 bits_of(1.0f)});
  return out;
}

std::string describe(const Contribution& c) {
  return "(a " + hex(c.a) + ", x0 " + hex(c.x0) + ", dx " + hex(c.dx) + ", y0 " + hex(c.y0) +
         ", dy " + hex(c.dy) + ", w " + hex(c.w) + ")";
}

TEST(VectorKernel, ContributionValuesEqualTheScalarModelOnEdgeCasesInEveryLaneAndTail) {
  const std::vector<Contribution> cases = edge_case_contributions();
  for (const VectorKernel& k : kernels()) {
    for (std::size_t rotation = 0; rotation < k.float_lanes; ++rotation) {
      std::vector<Contribution> in = cases;
      std::rotate(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(rotation), in.end());
      for (std::size_t count = in.size() - k.float_lanes; count <= in.size(); ++count) {
        std::vector<std::uint32_t> out(count + 1, 0xDEADBEEFu);
        k.contribution_values(in.data(), count, out.data());
        for (std::size_t i = 0; i < count; ++i) {
          ASSERT_EQ(hex(out[i]), hex(golden::contribution_value(in[i])))
              << k.name << ": " << describe(in[i]);
        }
        ASSERT_EQ(out[count], 0xDEADBEEFu) << k.name << " wrote past the end";
      }
    }
  }
}

// A character's typical parameters and appraisal, or (one in eight) any bit pattern at all.
Contribution random_contribution(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), signed_unit(-1.0f, 1.0f);
  if (rng() % 8 == 0) {
    const auto word = [&] { return static_cast<std::uint32_t>(rng()); };
    return {word(), word(), word(), word(), word(), word()};
  }
  return {bits_of(unit(rng)),        bits_of(unit(rng)),        bits_of(20.0f * signed_unit(rng)),
          bits_of(signed_unit(rng)), bits_of(2.0f * unit(rng)), bits_of(2.0f * signed_unit(rng))};
}

// Emotions of 1 to 6 contributions, drawn from the edge cases and from random ones.
AttentionCycle edge_case_cycle(std::mt19937_64& rng, std::size_t emotions) {
  const std::vector<Contribution> cases = edge_case_contributions();
  std::uniform_int_distribution<std::size_t> size(1, MaxContributionsPerEmotion),
      pick(0, cases.size() - 1);
  std::bernoulli_distribution from_cases(0.5);
  AttentionCycle cycle;
  std::vector<Contribution> e;
  for (std::size_t id = 0; id < emotions; ++id) {
    e.resize(size(rng));
    for (Contribution& c : e) c = from_cases(rng) ? cases[pick(rng)] : random_contribution(rng);
    cycle.add_emotion(id, e);
  }
  return cycle;
}

golden::ContributionBatch batch_of(const AttentionCycle& cycle) {
  golden::ContributionBatch batch;
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
    batch.add_emotion(cycle.contributions_of(e), cycle.contribution_count(e));
  }
  return batch;
}

// The three ways in (a whole cycle, listed emotions, columns) against golden_results.
void expect_every_path_equals_golden(const AttentionCycle& cycle, const VectorKernel& k,
                                     const std::string& what) {
  const std::vector<std::uint32_t> golden = golden::golden_results(cycle);
  const auto report = [&](const std::vector<std::uint32_t>& got, const char* path) {
    ASSERT_EQ(got.size(), golden.size());
    int shown = 0;
    for (std::size_t e = 0; e < golden.size(); ++e) {
      if (got[e] != golden[e] && ++shown <= 5) {
        ADD_FAILURE() << k.name << ", " << path << ", " << what << ": emotion " << e << " gives "
                      << hex(got[e]) << ", golden_results " << hex(golden[e]);
      }
    }
  };
  report(golden::cycle_emotion_values(cycle, k), "whole cycle");
  report(golden::batch_emotion_values(batch_of(cycle), k), "columns");
  // Listed in reverse, as a core's Worst Fit list is not the cycle's order.
  std::vector<std::uint32_t> order(cycle.emotion_count());
  std::iota(order.rbegin(), order.rend(), 0u);
  std::vector<std::uint32_t> listed(order.size()), expected(order.size());
  golden::listed_emotion_values(cycle, order.data(), order.size(), listed.data(), k);
  for (std::size_t i = 0; i < order.size(); ++i) expected[i] = golden[order[i]];
  std::vector<std::uint32_t> back(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) back[order[i]] = listed[i];
  report(back, "listed emotions");
}

TEST(VectorKernel, EmotionStatesEqualTheScalarModelOnEdgeCasesForEverySizeAroundTheVectorWidth) {
  std::mt19937_64 rng(test::test_seed("vector kernel edge-case emotions"));
  for (const VectorKernel& k : kernels()) {
    // Batches of 0 to 3 vector widths and one more emotion, so every tail length comes up.
    for (std::size_t emotions = 0; emotions <= 3 * k.float_lanes + 1; ++emotions) {
      expect_every_path_equals_golden(edge_case_cycle(rng, emotions), k,
                                      std::to_string(emotions) + " emotions");
    }
    // One large cycle: many blocks of the batch path.
    expect_every_path_equals_golden(edge_case_cycle(rng, 20000), k, "20000 emotions");
  }
}

TEST(VectorKernel, OneContributionEmotionsAreTheirContributionAndEmptyOnesTheAccumulatorStart) {
  const std::vector<Contribution> cases = edge_case_contributions();
  AttentionCycle cycle;
  for (std::size_t i = 0; i < cases.size(); ++i) cycle.add_emotion(i, &cases[i], 1);
  cycle.add_emotion(cases.size(), nullptr, 0);
  for (const VectorKernel& k : kernels()) {
    const std::vector<std::uint32_t> s = golden::cycle_emotion_values(cycle, k);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      ASSERT_EQ(hex(s[i]), hex(golden::contribution_value(cases[i])))
          << k.name << ": " << describe(cases[i]);
    }
    EXPECT_EQ(hex(s.back()), hex(golden::AccumulatorStart)) << k.name;
  }
}

TEST(VectorKernel, AnEmotionLongerThanABlockIsSummedInOrder) {
  std::mt19937_64 rng(test::test_seed("vector kernel long emotion"));
  std::vector<Contribution> e(5000);
  for (Contribution& c : e) c = random_contribution(rng);
  AttentionCycle cycle;
  cycle.add_emotion(0, e);
  cycle.add_emotion(1, e.data(), 3);
  for (const VectorKernel& k : kernels())
    expect_every_path_equals_golden(cycle, k, "a 5000-contribution emotion");
}

// ---- the compact region: appraisals and a parameter table ------------------------------------

// A compact form of contributions: the table of their distinct tuples in first-appearance order
// (found here with a std::map, apart from the blackboard's own indexer) and each one's index.
struct CompactForm {
  std::unique_ptr<golden::CompactParameterTable> table =
      std::make_unique<golden::CompactParameterTable>();
  std::vector<std::uint32_t> a;
  std::vector<std::uint8_t> index;
  std::vector<std::uint32_t> begins{0};
  golden::CompactRegion region() const {
    return {a.data(), index.data(), begins.data(), begins.size() - 1, table.get()};
  }
};

using Tuple = std::array<std::uint32_t, 5>;
Tuple tuple_of(const Contribution& c) { return {c.x0, c.dx, c.y0, c.dy, c.w}; }

// nullopt when the contributions have more than CompactTableEntries distinct tuples.
std::optional<CompactForm> compact_form(const AttentionCycle& cycle) {
  CompactForm form;
  std::map<Tuple, std::uint8_t> seen;
  for (std::size_t e = 0; e < cycle.emotion_count(); ++e) {
    for (std::size_t i = 0; i < cycle.contribution_count(e); ++i) {
      const Contribution& c = cycle.contributions_of(e)[i];
      auto found = seen.find(tuple_of(c));
      if (found == seen.end()) {
        golden::CompactParameterTable& t = *form.table;
        if (t.size == golden::CompactTableEntries) return std::nullopt;
        t.x0[t.size] = c.x0;
        t.dx[t.size] = c.dx;
        t.y0[t.size] = c.y0;
        t.dy[t.size] = c.dy;
        t.w[t.size] = c.w;
        found = seen.emplace(tuple_of(c), static_cast<std::uint8_t>(t.size++)).first;
      }
      form.a.push_back(c.a);
      form.index.push_back(found->second);
    }
    form.begins.push_back(static_cast<std::uint32_t>(form.a.size()));
  }
  return form;
}

// The edge cases' distinct tuples, then random ones, at least CompactTableEntries in all.
std::vector<Tuple> tuple_pool(std::mt19937_64& rng) {
  std::vector<Tuple> pool;
  std::set<Tuple> seen;
  for (const Contribution& c : edge_case_contributions()) {
    if (seen.insert(tuple_of(c)).second) pool.push_back(tuple_of(c));
  }
  while (pool.size() < golden::CompactTableEntries) {
    const Tuple t = tuple_of(random_contribution(rng));
    if (seen.insert(t).second) pool.push_back(t);
  }
  return pool;
}

// Appraisals that are special values, saturate tanh, or are typical.
std::vector<std::uint32_t> edge_case_appraisals() {
  return {bits_of(0.5f),
          bits_of(0.9f),
          bits_of(0.1f),
          Nan,
          NegativeNan,
          SignallingNan,
          Inf,
          NegativeInf,
          0u,
          0x80000000u,
          Subnormal,
          LargestSubnormal,
          bits_of(1e30f),
          bits_of(-1e30f),
          bits_of(3.4028235e38f),
          bits_of(17.4f)};
}

// Contributions over exactly `entries` tuples of the pool (the later pool entries, every special
// value among them, are taken from the end when the table is small), each tuple with several
// appraisals, shuffled so that every entry comes up in every lane.
std::vector<Contribution> contributions_over(const std::vector<Tuple>& pool, std::size_t entries,
                                             std::mt19937_64& rng) {
  const std::vector<std::uint32_t> appraisals = edge_case_appraisals();
  std::vector<Contribution> out;
  for (std::size_t t = 0; t < entries; ++t) {
    const Tuple& p = pool[(t * 7919) % pool.size()];
    for (std::size_t k = 0; k < 3; ++k) {
      out.push_back({appraisals[(t * 3 + k) % appraisals.size()], p[0], p[1], p[2], p[3], p[4]});
    }
  }
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

// The table sizes that reach each way of reading it: one entry, one vector, just over, the
// largest looked up in registers (4 vectors), just over (gathered), the whole table.
std::vector<std::size_t> table_sizes(const VectorKernel& k) {
  std::set<std::size_t> sizes = {1,
                                 2,
                                 k.float_lanes,
                                 k.float_lanes + 1,
                                 2 * k.float_lanes + 1,
                                 4 * k.float_lanes,
                                 4 * k.float_lanes + 1,
                                 19,
                                 255,
                                 golden::CompactTableEntries};
  return {sizes.begin(), sizes.end()};
}

TEST(CompactKernel, ContributionValuesEqualTheScalarModelOnEdgeCasesForEveryTableSizeLaneAndTail) {
  std::mt19937_64 rng(test::test_seed("compact kernel contributions"));
  const std::vector<Tuple> pool = tuple_pool(rng);
  for (const VectorKernel& k : kernels()) {
    ASSERT_NE(k.compact_contribution_values, nullptr) << k.name;
    for (const std::size_t entries : table_sizes(k)) {
      AttentionCycle cycle;
      const std::vector<Contribution> in = contributions_over(pool, entries, rng);
      cycle.add_emotion(0, in);
      const std::optional<CompactForm> form = compact_form(cycle);
      ASSERT_TRUE(form.has_value());
      ASSERT_EQ(form->table->size, entries);
      // Every start within a vector and every tail length.
      for (std::size_t start = 0; start < k.float_lanes && start < in.size(); ++start) {
        for (std::size_t count = in.size() - start - std::min(in.size() - start, k.float_lanes);
             count <= in.size() - start; ++count) {
          std::vector<std::uint32_t> out(count + 1, 0xDEADBEEFu);
          k.compact_contribution_values(form->a.data() + start, form->index.data() + start, count,
                                        *form->table, out.data());
          for (std::size_t i = 0; i < count; ++i) {
            ASSERT_EQ(hex(out[i]), hex(golden::contribution_value(in[start + i])))
                << k.name << ", a table of " << entries << ": " << describe(in[start + i]);
          }
          ASSERT_EQ(out[count], 0xDEADBEEFu) << k.name << " wrote past the end";
        }
      }
    }
  }
}

// Emotions of 0 to 8 contributions (more than the RTL's six, and none, as the model allows) over
// a table of `entries` tuples.
AttentionCycle compact_edge_case_cycle(const std::vector<Tuple>& pool, std::size_t entries,
                                       std::size_t emotions, std::mt19937_64& rng) {
  const std::vector<Contribution> cases = contributions_over(pool, entries, rng);
  std::uniform_int_distribution<std::size_t> size(0, MaxContributionsPerEmotion + 2),
      pick(0, cases.size() - 1);
  AttentionCycle cycle;
  std::vector<Contribution> e;
  for (std::size_t id = 0; id < emotions; ++id) {
    // Mostly one to six, as an agent's; sometimes none or more than six.
    e.resize(rng() % 4 == 0 ? size(rng) : 1 + rng() % MaxContributionsPerEmotion);
    for (Contribution& c : e) c = cases[pick(rng)];
    cycle.add_emotion(id, e);
  }
  return cycle;
}

void expect_compact_equals_golden(const AttentionCycle& cycle, const VectorKernel& k,
                                  const std::string& what) {
  const std::optional<CompactForm> form = compact_form(cycle);
  ASSERT_TRUE(form.has_value()) << what;
  const std::vector<std::uint32_t> golden = golden::golden_results(cycle);
  std::vector<std::uint32_t> out(golden.size() + 1, 0xDEADBEEFu);
  k.compact_emotion_values(form->region(), out.data());
  int shown = 0;
  for (std::size_t e = 0; e < golden.size(); ++e) {
    if (out[e] != golden[e] && ++shown <= 5) {
      ADD_FAILURE() << k.name << ", compact, " << what << ": emotion " << e << " gives "
                    << hex(out[e]) << ", golden_results " << hex(golden[e]);
    }
  }
  EXPECT_EQ(out.back(), 0xDEADBEEFu) << k.name << " wrote past the end, " << what;
  // The same emotions but the first, as a region whose begins do not start at 0.
  if (golden.size() > 1) {
    golden::CompactRegion tail = form->region();
    ++tail.begins;
    --tail.emotion_count;
    std::vector<std::uint32_t> rest(tail.emotion_count);
    k.compact_emotion_values(tail, rest.data());
    EXPECT_TRUE(std::equal(rest.begin(), rest.end(), golden.begin() + 1))
        << k.name << ", from emotion 1, " << what;
  }
}

TEST(CompactKernel,
     EmotionStatesEqualTheScalarModelForEveryTableSizeAndEverySizeAroundTheVectorWidth) {
  std::mt19937_64 rng(test::test_seed("compact kernel emotions"));
  const std::vector<Tuple> pool = tuple_pool(rng);
  for (const VectorKernel& k : kernels()) {
    ASSERT_NE(k.compact_emotion_values, nullptr) << k.name;
    for (const std::size_t entries : table_sizes(k)) {
      const std::string table = ", a table of " + std::to_string(entries);
      for (std::size_t emotions = 0; emotions <= 3 * k.float_lanes + 1; ++emotions) {
        expect_compact_equals_golden(compact_edge_case_cycle(pool, entries, emotions, rng), k,
                                     std::to_string(emotions) + " emotions" + table);
      }
      // Many blocks.
      expect_compact_equals_golden(compact_edge_case_cycle(pool, entries, 3000, rng), k,
                                   "3000 emotions" + table);
    }
  }
}

TEST(CompactKernel, OneContributionEmotionsDxZeroAndAnEmotionLongerThanABlock) {
  std::mt19937_64 rng(test::test_seed("compact kernel long emotion"));
  const std::vector<Tuple> pool = tuple_pool(rng);
  const std::vector<Contribution> cases = contributions_over(pool, 200, rng);
  AttentionCycle cycle;
  for (std::size_t i = 0; i < cases.size(); ++i) cycle.add_emotion(i, &cases[i], 1);
  // dx = 0: th*(a) = -y0 dy whatever the appraisal.
  Contribution zero_dx = {Nan, bits_of(0.5f), 0u, bits_of(-1.0f), bits_of(0.5f), bits_of(0.3f)};
  cycle.add_emotion(cycle.emotion_count(), &zero_dx, 1);
  zero_dx.a = Inf;
  cycle.add_emotion(cycle.emotion_count(), &zero_dx, 1);
  // Long emotions of moderate values (a NaN or an infinity would hide a term lost from the sum).
  std::vector<Contribution> finite;
  for (const Contribution& c : cases) {
    if (std::fabs(golden::float_of(golden::contribution_value(c))) < 1e6f) finite.push_back(c);
  }
  ASSERT_GE(finite.size(), 50u);
  std::vector<Contribution> long_emotion(5000);
  for (Contribution& c : long_emotion) c = finite[rng() % finite.size()];
  cycle.add_emotion(cycle.emotion_count(), long_emotion);
  cycle.add_emotion(cycle.emotion_count(), long_emotion.data(), 3);
  cycle.add_emotion(cycle.emotion_count(), long_emotion.data(), 1030);  // just over a block
  cycle.add_emotion(cycle.emotion_count(), nullptr, 0);
  EXPECT_TRUE(std::isfinite(golden::float_of(golden::emotion_value(long_emotion))));
  for (const VectorKernel& k : kernels()) {
    expect_compact_equals_golden(cycle, k, "single, dx = 0 and long emotions");
    const std::optional<CompactForm> form = compact_form(cycle);
    std::vector<std::uint32_t> s(cycle.emotion_count());
    k.compact_emotion_values(form->region(), s.data());
    for (std::size_t i = 0; i < cases.size(); ++i) {
      ASSERT_EQ(hex(s[i]), hex(golden::contribution_value(cases[i])))
          << k.name << ": " << describe(cases[i]);
    }
    EXPECT_EQ(hex(s.back()), hex(golden::AccumulatorStart)) << k.name;
  }
}

// ---- the committed traces ----------------------------------------------------------------------

const std::string Traces = std::string(EMOCOSIM_SOURCE_DIR) + "/workload/traces/";

TEST(VectorKernel, EveryCommittedTraceGivesTheGoldenResultsAndTheCommittedDigestOnEveryTarget) {
  const std::vector<test::CommittedTrace> traces = test::committed_traces(Traces);
  ASSERT_GE(traces.size(), 4u);
  for (const test::CommittedTrace& t : traces) {
    const std::string path = Traces + t.file;
    const std::vector<AttentionCycle> cycles =
        workload::is_csv_path(path) ? std::vector<AttentionCycle>{workload::read_csv_trace(path)}
                                    : workload::read_binary_trace(path);
    ASSERT_EQ(cycles.size(), t.cycles) << t.file;
    for (const VectorKernel& k : kernels()) {
      ResultsDigest digest;
      for (std::size_t c = 0; c < cycles.size(); ++c) {
        expect_every_path_equals_golden(cycles[c], k, t.file + " cycle " + std::to_string(c));
        digest.add(golden::cycle_emotion_values(cycles[c], k));
      }
      char text[20];
      std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest.value()));
      EXPECT_EQ(text, t.digest) << k.name << ", " << t.file;
    }
  }
}

// Every committed trace's cycles that fit the table (the agent's: 19 tuples), in compact form.
TEST(CompactKernel, EveryCommittedTraceGivesTheGoldenResultsOnEveryTarget) {
  const std::vector<test::CommittedTrace> traces = test::committed_traces(Traces);
  std::size_t compact_cycles = 0;
  for (const test::CommittedTrace& t : traces) {
    const std::string path = Traces + t.file;
    const std::vector<AttentionCycle> cycles =
        workload::is_csv_path(path) ? std::vector<AttentionCycle>{workload::read_csv_trace(path)}
                                    : workload::read_binary_trace(path);
    for (std::size_t c = 0; c < cycles.size(); ++c) {
      if (!compact_form(cycles[c])) continue;
      ++compact_cycles;
      for (const VectorKernel& k : kernels()) {
        expect_compact_equals_golden(cycles[c], k, t.file + " cycle " + std::to_string(c));
      }
    }
  }
  std::printf("%zu committed cycles fit a table of %zu\n", compact_cycles,
              golden::CompactTableEntries);
  EXPECT_GE(compact_cycles, 3u);
}

}  // namespace
}  // namespace emo
