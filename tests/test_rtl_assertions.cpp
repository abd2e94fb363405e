// SPDX-License-Identifier: Apache-2.0
// The RTL's SystemVerilog assertions fire, and only when they should. emo_fifo's handshake
// assertions (no push into a full FIFO without a pop, no pop from an empty one) cannot be
// violated through its ports, since ready_o and valid_o already follow the level; so the build
// also verilates a copy of emo_fifo whose ready_o and valid_o ignore the level
// (Vemo_fifo_unguarded, hdl/CMakeLists.txt), and it is that FIFO which is overfilled here.
//
// On a failed assertion a Verilated model prints "Assertion failed in <scope>.<label>" and, by
// default, aborts the process: the death tests run each violation in a child process and expect
// SIGABRT with that message. With VerilatedContext::fatalOnError(false) the run goes on and
// gotError() says that an assertion failed, which the other tests use to name the exact edge.
#include <gtest/gtest.h>
#include <unistd.h>
#include <verilated.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <random>

#include "Vemo_fifo.h"
#include "Vemo_fifo_unguarded.h"
#include "tests/test_seed.hpp"
#include "verilated/model_instance.hpp"

namespace {

// emo_fifo's default parameters, which both models are built with.
constexpr unsigned FifoDepth = 4;

// A FIFO model out of reset; `step` drives one cycle: inputs while the clock is low, then the
// rising edge. push()/pop() tell whether the handshake happened at that edge.
template <class Model>
class FifoHarness {
 public:
  explicit FifoHarness(bool fatal_on_error = true)
      : instance_("emo_fifo", {false, fatal_on_error}, [](Model& m) {
          m.clk_i = 0;
          m.en_i = 1;
          m.valid_i = 0;
          m.ready_i = 0;
          m.data_i = 0;
        }) {}

  FifoHarness(const FifoHarness&) = delete;
  FifoHarness& operator=(const FifoHarness&) = delete;

  struct Handshakes {
    bool push = false, pop = false;
    std::uint32_t popped = 0;
  };

  Handshakes step(bool en, bool valid, std::uint32_t data, bool ready) {
    Model& m = instance_.model();
    m.en_i = en;
    m.valid_i = valid;
    m.data_i = data;
    m.ready_i = ready;
    m.eval();
    Handshakes h{valid && m.ready_o, m.valid_o && ready, m.data_o};
    instance_.context().timeInc(1);
    m.clk_i = 1;
    m.eval();
    instance_.context().timeInc(1);
    m.clk_i = 0;
    m.eval();
    ++edges_;
    return h;
  }

  Model& model() { return instance_.model(); }
  bool failed() const { return instance_.context().gotError(); }
  std::uint64_t edges() const { return edges_; }

 private:
  emo::verilated::ModelInstance<Model> instance_;
  std::uint64_t edges_ = 0;
};

// Random traffic through a FIFO: offers while it is full and reads while it is empty included
// (legal ready/valid: no handshake happens). When `respect_level` the source offers only below
// Depth and the sink reads only above zero, as the unguarded FIFO needs. Checks that the data
// come out in order and that no assertion fired.
template <class Model>
void run_legal_traffic(bool respect_level, const char* what) {
  FifoHarness<Model> h(false);
  std::mt19937_64 rng(emo::test::test_seed(what));
  std::bernoulli_distribution offer(0.6), take(0.5), enable(0.9);
  std::deque<std::uint32_t> expected;
  std::uint32_t next = 1;
  std::uint64_t full_offers = 0, empty_reads = 0;
  for (int cycle = 0; cycle < 100'000; ++cycle) {
    const bool en = enable(rng);
    const unsigned level = h.model().level_o;
    bool valid = offer(rng);
    bool ready = take(rng);
    if (respect_level) {
      valid = valid && level < FifoDepth;
      ready = ready && level > 0;
    }
    if (en && valid && level == FifoDepth) ++full_offers;
    if (en && ready && level == 0) ++empty_reads;
    const auto hs = h.step(en, valid, next, ready);
    if (hs.pop) {
      ASSERT_FALSE(expected.empty()) << what << ": popped from an empty FIFO at edge " << h.edges();
      ASSERT_EQ(hs.popped, expected.front()) << what << ": edge " << h.edges();
      expected.pop_front();
    }
    if (hs.push) expected.push_back(next++);
    ASSERT_EQ(h.model().level_o, expected.size()) << what << ": edge " << h.edges();
    ASSERT_FALSE(h.failed()) << what << ": an assertion fired at edge " << h.edges();
  }
  if (!respect_level) {
    EXPECT_GT(full_offers, 0u) << what << ": the traffic offered to a full FIFO";
    EXPECT_GT(empty_reads, 0u) << what << ": the traffic read an empty FIFO";
  }
}

TEST(EmoFifoAssertions, LegalTrafficFiresNone) {
  run_legal_traffic<Vemo_fifo>(false, "fifo legal traffic");
}

// The unguarded copy is a correct FIFO as long as its users never overfill or overdrain it.
TEST(EmoFifoAssertions, UnguardedFifoWithinItsLevelFiresNone) {
  run_legal_traffic<Vemo_fifo_unguarded>(true, "unguarded fifo within its level");
}

// The real FIFO refuses a full FIFO's push; the same offer overflows the unguarded copy, and the
// assertion fires at exactly that edge.
TEST(EmoFifoAssertions, PushIntoAFullFifoFailsTheRunAtThatEdge) {
  FifoHarness<Vemo_fifo> guarded(false);
  FifoHarness<Vemo_fifo_unguarded> unguarded(false);
  for (unsigned i = 0; i < FifoDepth; ++i) {
    EXPECT_TRUE(guarded.step(true, true, i, false).push);
    EXPECT_TRUE(unguarded.step(true, true, i, false).push);
  }
  EXPECT_FALSE(unguarded.failed()) << "filling it is legal";
  EXPECT_FALSE(guarded.step(true, true, 99, false).push) << "the real FIFO is full";
  EXPECT_TRUE(unguarded.step(true, true, 99, false).push) << "the copy takes it";
  EXPECT_FALSE(guarded.failed());
  EXPECT_TRUE(unguarded.failed()) << "the assertion fired at the overflowing edge";
}

TEST(EmoFifoAssertions, PopFromAnEmptyFifoFailsTheRun) {
  FifoHarness<Vemo_fifo> guarded(false);
  FifoHarness<Vemo_fifo_unguarded> unguarded(false);
  EXPECT_FALSE(guarded.step(true, false, 0, true).pop) << "the real FIFO is empty";
  EXPECT_TRUE(unguarded.step(true, false, 0, true).pop) << "the copy pops";
  EXPECT_FALSE(guarded.failed());
  EXPECT_TRUE(unguarded.failed());
}

// Verilator's default: a failed assertion aborts the process, naming the assertion. The model
// prints to stdout; the child sends stdout to stderr, where EXPECT_EXIT reads.
void overfill_unguarded_fifo() {
  dup2(STDERR_FILENO, STDOUT_FILENO);
  FifoHarness<Vemo_fifo_unguarded> h;
  for (unsigned i = 0; i <= FifoDepth; ++i) h.step(true, true, i, false);
  std::fprintf(stderr, "no assertion fired\n");
  std::exit(0);
}

void overdrain_unguarded_fifo() {
  dup2(STDERR_FILENO, STDOUT_FILENO);
  FifoHarness<Vemo_fifo_unguarded> h;
  h.step(true, false, 0, true);
  std::fprintf(stderr, "no assertion fired\n");
  std::exit(0);
}

TEST(EmoFifoAssertionsDeathTest, PushIntoAFullFifoAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(overfill_unguarded_fifo(), testing::KilledBySignal(SIGABRT),
              "Assertion failed in [^ ]*emo_fifo\\.PushNotFull");
}

TEST(EmoFifoAssertionsDeathTest, PopFromAnEmptyFifoAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(overdrain_unguarded_fifo(), testing::KilledBySignal(SIGABRT),
              "Assertion failed in [^ ]*emo_fifo\\.PopNotEmpty");
}

}  // namespace
