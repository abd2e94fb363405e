// SPDX-License-Identifier: Apache-2.0
// The Nios II firmware (firmware/emo_firmware.c) run against a fake register file.
//
// The fake is the platform as the firmware sees it: on-chip RAM holding descriptors, the two
// mailboxes with Avalon-mailbox semantics (one message deep, PENDING/FULL, reading COMMAND frees
// the command mailbox, writing COMMAND posts a response), the stream and result engines
// (W1C status, START/ABORT/IRQ_ENABLE, an interrupt line asserted while DONE or ERROR with the
// interrupt enabled) and the system registers. Time passes only in wait_irq, in "ticks": each
// call is at least one tick, in which scripted engines count down and the next scripted command
// arrives, and a call sleeps on, tick by tick, while an engine on its lines is due to finish (a
// scripted engine always finishes within the timeout; one that never does makes the wait time
// out). So the firmware runs on the test's own thread and every run is deterministic.
//
// Every access is logged, so the tests can check the order of accesses, not only their effect.
// Anything the firmware should never do (touch an unmapped address, write a response over an
// unread one, sleep with nothing left to wake it) is counted, and checked after every run.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "core/crc32.hpp"
#include "core/emo_regs.h"
#include "firmware/emo_firmware.h"
#include "firmware/emo_hal.h"
#include "tests/hex_text.hpp"

namespace {

constexpr std::uint32_t kCmdLine = 1u << EMO_IRQ_MBOX_CMD;
constexpr std::uint32_t kStreamLine = 1u << EMO_IRQ_STREAM;
constexpr std::uint32_t kResultLine = 1u << EMO_IRQ_RESULT;
constexpr std::uint32_t kWordBytes = 4;
constexpr std::uint32_t kDescriptorBytes = EMO_DESC_WORDS * kWordBytes;
// A firmware that needs more accesses than this for a test's few commands is looping.
constexpr std::size_t kRunawayAccesses = 100000;

enum class Op { Read, Write, Wait };

struct Access {
  Op op;
  std::uint32_t address = 0;  // Read, Write
  std::uint32_t value = 0;    // what was read or written; what wait_irq returned
  std::uint32_t mask = 0;     // Wait
  std::uint32_t timeout = 0;  // Wait
};

struct Message {
  std::uint32_t command;
  std::uint32_t pointer;
  bool operator==(const Message& o) const { return command == o.command && pointer == o.pointer; }
};

using emo::test::hex;

std::ostream& operator<<(std::ostream& os, const Message& m) {
  return os << "{" << hex(m.command) << ", " << hex(m.pointer) << "}";
}

// What an engine does once started.
enum class Outcome { Done, Error, Never };

struct EngineScript {
  Outcome outcome = Outcome::Done;
  int ticks = 1;                 // wait_irq calls after START until the outcome; 0: at START
  std::uint32_t error_code = 0;  // Error: STATUS[15:8]
  bool stuck_line = false;       // the interrupt line is asserted even while busy
  bool count_done_set = false;   // result engine: report count_done instead of COUNT
  std::uint32_t count_done = 0;
  bool error_with_done = false;  // Error: DONE is set beside ERROR
};

// A stream or result engine: CONTROL, W1C STATUS, configuration registers.
struct Engine {
  std::uint32_t status = 0;
  std::uint32_t control = 0;
  std::map<std::uint32_t, std::uint32_t> config;    // configuration registers by offset
  std::map<std::uint32_t, std::uint32_t> at_start;  // their values at the START write
  std::uint32_t count_done = 0;                     // result engine's COUNT_DONE
  std::deque<EngineScript> scripts;                 // one per START; the default once empty
  EngineScript running;
  int ticks_left = 0;
  int starts = 0;
  int aborts = 0;
  long start_index = -1;   // access index of the last START write
  long finish_index = -1;  // access index at which it last became DONE or ERROR
  std::vector<long> abort_indices;

  bool busy() const { return (status & EMO_STATUS_BUSY) != 0; }
  bool line() const {
    if ((control & EMO_CONTROL_IRQ_ENABLE) == 0) return false;
    if ((status & (EMO_STATUS_DONE | EMO_STATUS_ERROR)) != 0) return true;
    return busy() && running.stuck_line;
  }
  void finish(long now, std::uint32_t count_offset) {
    switch (running.outcome) {
      case Outcome::Done:
        status = (status & ~EMO_STATUS_BUSY) | EMO_STATUS_DONE;
        count_done = running.count_done_set ? running.count_done : config[count_offset];
        finish_index = now;
        break;
      case Outcome::Error:
        status = (status & ~EMO_STATUS_BUSY) | EMO_STATUS_ERROR | (running.error_code << 8) |
                 (running.error_with_done ? EMO_STATUS_DONE : 0u);
        finish_index = now;
        break;
      case Outcome::Never:
        break;
    }
  }
};

class FakePlatform {
 public:
  FakePlatform() : ram_(EMO_ONCHIP_RAM_SIZE / kWordBytes, 0) {}

  // ---- scripting ----
  void send(std::uint32_t command, std::uint32_t pointer = 0) {
    queue_.push_back({command, pointer});
  }
  // The first queued command is already in the mailbox when the firmware boots.
  void deliver_now() { deliver_next(); }
  void put_descriptor(std::uint32_t pointer, const std::vector<std::uint32_t>& words) {
    for (std::size_t i = 0; i < words.size(); ++i)
      ram_.at((pointer - EMO_ONCHIP_RAM_BASE) / kWordBytes + i) = words[i];
  }
  Engine stream;
  Engine result;
  // The parameter table port: the words it took since the last clear.
  struct TablePort {
    std::uint32_t depth = 256;
    std::vector<std::uint32_t> words;
    int clears = 0;
    bool refuse = false;                // STATUS says a word was refused
    std::size_t keep_words = SIZE_MAX;  // words beyond this many are lost (a short load)
    std::uint32_t crc() const {
      std::vector<std::uint8_t> bytes;
      for (std::uint32_t w : words)
        for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<std::uint8_t>(w >> (8 * b)));
      return emo::crc32(bytes.data(), bytes.size());
    }
  } table;
  std::uint32_t sys_replicas = 8;
  int resp_full_ticks = 0;     // the response mailbox is full for this many more ticks
  int resp_hold_ticks = 0;     // after each response the CC takes this many ticks to read it
  int idle_false_wakeups = 0;  // waits on the command line that return with no message pending

  // ---- observations ----
  std::vector<Access> log;
  std::vector<std::uint32_t> states;       // EMO_SYS_FW_STATE writes
  std::vector<std::uint32_t> fw_commands;  // EMO_SYS_FW_COMMAND writes
  std::vector<Message> responses;          // {code, detail} as posted
  std::vector<std::uint32_t> state_at_response;
  std::vector<std::uint32_t> bad_addresses;  // unmapped, misaligned or forbidden accesses
  int ram_reads = 0;
  int overwrites = 0;           // writes to the response mailbox while it was full
  int empty_command_reads = 0;  // COMMAND read with no message pending
  int hangs = 0;                // wait_irq with nothing that could ever wake the firmware
  bool runaway = false;
  std::uint32_t cmd_intmask = 0;
  std::size_t commands_left() const { return queue_.size() + (cmd_pending_ ? 1 : 0); }

  int run() {
    const emo_hal_t hal{this, &read_cb, &write_cb, &wait_cb};
    return emo_firmware_run(&hal);
  }

  long index_of_write(std::uint32_t address, std::uint32_t value) const {
    for (std::size_t i = 0; i < log.size(); ++i)
      if (log[i].op == Op::Write && log[i].address == address && log[i].value == value)
        return static_cast<long>(i);
    return -1;
  }
  std::vector<Access> waits_on(std::uint32_t mask) const {
    std::vector<Access> out;
    for (const Access& a : log)
      if (a.op == Op::Wait && a.mask == mask) out.push_back(a);
    return out;
  }
  int writes_to_engines() const {
    int n = 0;
    for (const Access& a : log)
      if (a.op == Op::Write && (in(a.address, EMO_STREAM_BASE) || in(a.address, EMO_RESULT_BASE)))
        ++n;
    return n;
  }

 private:
  static bool in(std::uint32_t address, std::uint32_t base) {
    return address >= base && address < base + 0x100u;
  }
  long now() const { return static_cast<long>(log.size()); }

  void deliver_next() {
    if (queue_.empty() || cmd_pending_) return;
    cmd_pointer_ = queue_.front().pointer;
    cmd_command_ = queue_.front().command;
    queue_.pop_front();
    cmd_pending_ = true;
  }

  // Past the runaway limit, everything says SHUTDOWN and DONE so that a looping firmware ends.
  // One that still does not return (it ignores SHUTDOWN) cannot be stopped from here: end the
  // test program with a message rather than hang until CTest's timeout.
  void guard() {
    if (log.size() > 2 * kRunawayAccesses) {
      std::fprintf(stderr, "FATAL: the firmware did not return after SHUTDOWN (%s.%s)\n",
                   ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name(),
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
      std::abort();
    }
    if (log.size() > kRunawayAccesses && !runaway) {
      runaway = true;
      queue_.clear();
      queue_.push_back({EMO_CMD_SHUTDOWN, 0});
      deliver_next();
      stream.running.outcome = result.running.outcome = Outcome::Done;
      stream.finish(now(), EMO_STREAM_BEATS);
      result.finish(now(), EMO_RESULT_COUNT);
      resp_full_ticks = resp_hold_ticks = 0;
    }
  }

  void tick() {
    for (Engine* e : {&stream, &result}) {
      if (e->busy() && e->ticks_left > 0 && --e->ticks_left == 0)
        e->finish(now(), e == &stream ? EMO_STREAM_BEATS : EMO_RESULT_COUNT);
    }
    if (resp_full_ticks > 0) --resp_full_ticks;
  }

  // Whether an engine on one of these lines is counting down to DONE or ERROR.
  bool finishing(std::uint32_t mask) const {
    const auto due = [](const Engine& e) {
      return e.busy() && e.ticks_left > 0 && e.running.outcome != Outcome::Never &&
             (e.control & EMO_CONTROL_IRQ_ENABLE) != 0;
    };
    return ((mask & kStreamLine) != 0 && due(stream)) || ((mask & kResultLine) != 0 && due(result));
  }

  std::uint32_t lines() const {
    std::uint32_t l = 0;
    if (cmd_pending_ && (cmd_intmask & EMO_MBOX_INT_MESSAGE) != 0) l |= kCmdLine;
    if (stream.line()) l |= kStreamLine;
    if (result.line()) l |= kResultLine;
    return l;
  }

  std::uint32_t read_engine(Engine& e, std::uint32_t offset, std::uint32_t address,
                            std::uint32_t read_only_offset) {
    if (offset == EMO_STREAM_CONTROL) return e.control;
    if (offset == EMO_STREAM_STATUS) return e.status;
    if (offset == read_only_offset) return e.count_done;
    auto it = e.config.find(offset);
    if (it != e.config.end()) return it->second;
    bad_addresses.push_back(address);
    return 0;
  }

  void write_engine(Engine& e, std::uint32_t offset, std::uint32_t value, std::uint32_t address,
                    std::uint32_t first_config, std::uint32_t last_config,
                    std::uint32_t count_offset) {
    if (offset == EMO_STREAM_CONTROL) {
      e.control = value;
      if ((value & EMO_CONTROL_ABORT) != 0) {
        ++e.aborts;
        e.abort_indices.push_back(now());
        e.status &= ~EMO_STATUS_BUSY;
      } else if ((value & EMO_CONTROL_START) != 0) {
        ++e.starts;
        e.start_index = now();
        e.at_start = e.config;
        e.running = EngineScript{};
        if (!e.scripts.empty()) {
          e.running = e.scripts.front();
          e.scripts.pop_front();
        }
        e.status |= EMO_STATUS_BUSY;
        e.ticks_left = e.running.ticks;
        if (e.ticks_left == 0) e.finish(now(), count_offset);
      }
    } else if (offset == EMO_STREAM_STATUS) {
      e.status &= ~(value & (EMO_STATUS_DONE | EMO_STATUS_ERROR));  // write 1s to clear
    } else if (offset >= first_config && offset <= last_config && offset % kWordBytes == 0) {
      e.config[offset] = value;
    } else {
      bad_addresses.push_back(address);
    }
  }

  std::uint32_t read32(std::uint32_t address) {
    guard();
    const std::uint32_t value = decode_read(address);
    log.push_back({Op::Read, address, value});
    return value;
  }

  std::uint32_t decode_read(std::uint32_t address) {
    if (address % kWordBytes != 0) {
      bad_addresses.push_back(address);
      return 0;
    }
    if (address - EMO_ONCHIP_RAM_BASE < EMO_ONCHIP_RAM_SIZE) {
      ++ram_reads;
      return ram_[(address - EMO_ONCHIP_RAM_BASE) / kWordBytes];
    }
    switch (address) {
      case EMO_MBOX_CMD_BASE + EMO_MBOX_STATUS:
        return cmd_pending_ ? (EMO_MBOX_STATUS_PENDING | EMO_MBOX_STATUS_FULL) : 0u;
      case EMO_MBOX_CMD_BASE + EMO_MBOX_POINTER:
        return cmd_pointer_;
      case EMO_MBOX_CMD_BASE + EMO_MBOX_COMMAND:
        if (!cmd_pending_) ++empty_command_reads;
        cmd_pending_ = false;  // reading COMMAND frees the mailbox
        return cmd_command_;
      case EMO_MBOX_CMD_BASE + EMO_MBOX_INTMASK:
        return cmd_intmask;
      case EMO_MBOX_RESP_BASE + EMO_MBOX_STATUS:
        return resp_full_ticks > 0 ? (EMO_MBOX_STATUS_PENDING | EMO_MBOX_STATUS_FULL) : 0u;
      case EMO_SYS_BASE + EMO_SYS_REPLICAS:
        return sys_replicas;
      default:
        break;
    }
    if (in(address, EMO_TABLE_BASE)) {
      switch (address - EMO_TABLE_BASE) {
        case EMO_TABLE_ENTRIES:
          return static_cast<std::uint32_t>(table.words.size() / EMO_TABLE_ENTRY_WORDS);
        case EMO_TABLE_CRC:
          return table.crc();
        case EMO_TABLE_DEPTH:
          return table.depth;
        case EMO_TABLE_STATUS:
          return table.refuse ? EMO_STATUS_ERROR : 0u;
        default:
          break;
      }
    }
    if (in(address, EMO_STREAM_BASE))
      return read_engine(stream, address - EMO_STREAM_BASE, address, EMO_STREAM_BEATS_DONE);
    if (in(address, EMO_RESULT_BASE))
      return read_engine(result, address - EMO_RESULT_BASE, address, EMO_RESULT_COUNT_DONE);
    bad_addresses.push_back(address);
    return 0;
  }

  void write32(std::uint32_t address, std::uint32_t value) {
    guard();
    decode_write(address, value);
    log.push_back({Op::Write, address, value});
  }

  void decode_write(std::uint32_t address, std::uint32_t value) {
    switch (address) {
      case EMO_MBOX_CMD_BASE + EMO_MBOX_INTMASK:
        cmd_intmask = value;
        return;
      case EMO_MBOX_RESP_BASE + EMO_MBOX_POINTER:
        if (resp_full_ticks > 0) ++overwrites;
        resp_pointer_ = value;
        return;
      case EMO_MBOX_RESP_BASE + EMO_MBOX_COMMAND:
        if (resp_full_ticks > 0) ++overwrites;
        responses.push_back({value, resp_pointer_});
        state_at_response.push_back(states.empty() ? ~0u : states.back());
        resp_full_ticks = resp_hold_ticks;  // 0: the CC reads it at once
        return;
      case EMO_SYS_BASE + EMO_SYS_FW_STATE:
        states.push_back(value);
        return;
      case EMO_SYS_BASE + EMO_SYS_FW_COMMAND:
        fw_commands.push_back(value);
        return;
      default:
        break;
    }
    if (address == EMO_TABLE_BASE + EMO_TABLE_CONTROL && value == EMO_TABLE_CONTROL_CLEAR) {
      table.words.clear();
      ++table.clears;
      return;
    }
    if (address == EMO_TABLE_BASE + EMO_TABLE_DATA) {
      if (table.words.size() < table.keep_words) table.words.push_back(value);
      return;
    }
    if (in(address, EMO_STREAM_BASE)) {
      write_engine(stream, address - EMO_STREAM_BASE, value, address, EMO_STREAM_REPLICAS,
                   EMO_STREAM_FORM, EMO_STREAM_BEATS);
      return;
    }
    if (in(address, EMO_RESULT_BASE)) {
      write_engine(result, address - EMO_RESULT_BASE, value, address, EMO_RESULT_HOST_LO,
                   EMO_RESULT_COUNT, EMO_RESULT_COUNT);
      return;
    }
    bad_addresses.push_back(address);  // RAM, mailbox data registers, read-only registers
  }

  std::uint32_t wait_irq(std::uint32_t mask, std::uint32_t timeout) {
    guard();
    tick();
    if ((mask & kCmdLine) != 0 && !cmd_pending_ && idle_false_wakeups > 0) {
      --idle_false_wakeups;
      log.push_back({Op::Wait, 0, kCmdLine, mask, timeout});
      return kCmdLine;
    }
    if ((mask & kCmdLine) != 0) deliver_next();
    std::uint32_t asserted = lines() & mask;
    // A scripted engine finishes within any timeout: sleep on until it does.
    while (asserted == 0 && finishing(mask)) {
      tick();
      asserted = lines() & mask;
    }
    if (asserted == 0 && timeout == 0) {
      // On hardware the firmware would sleep forever. Count it, then end the run with a
      // SHUTDOWN so the test can report it instead of hanging.
      ++hangs;
      queue_.push_front({EMO_CMD_SHUTDOWN, 0});
      deliver_next();
      asserted = mask;
    }
    log.push_back({Op::Wait, 0, asserted, mask, timeout});
    return asserted;
  }

  static std::uint32_t read_cb(void* c, std::uint32_t a) {
    return static_cast<FakePlatform*>(c)->read32(a);
  }
  static void write_cb(void* c, std::uint32_t a, std::uint32_t v) {
    static_cast<FakePlatform*>(c)->write32(a, v);
  }
  static std::uint32_t wait_cb(void* c, std::uint32_t m, std::uint32_t t) {
    return static_cast<FakePlatform*>(c)->wait_irq(m, t);
  }

  std::vector<std::uint32_t> ram_;
  std::deque<Message> queue_;
  bool cmd_pending_ = false;
  std::uint32_t cmd_pointer_ = 0;
  std::uint32_t cmd_command_ = 0;
  std::uint32_t resp_pointer_ = 0;
};

// A valid descriptor whose every word is distinct, so a value in the wrong register shows.
struct Descriptor {
  std::uint32_t sequence = 0x5EC00042u;
  std::uint32_t replicas = 7;
  std::uint32_t beats = 1234;
  std::uint32_t bytes = 123456;
  std::uint32_t crc = 0xDEADBEEFu;
  std::uint32_t results = 4321;
  std::uint32_t host_lo = 0x89ABCDEFu;
  std::uint32_t host_hi = 0x00000017u;
  std::uint32_t form = EMO_STREAM_FORM_COMPACT;
  std::vector<std::uint32_t> words() const {
    std::vector<std::uint32_t> w(EMO_DESC_WORDS);
    w[EMO_DESC_SEQUENCE] = sequence;
    w[EMO_DESC_REPLICAS] = replicas;
    w[EMO_DESC_BEATS] = beats;
    w[EMO_DESC_BYTES] = bytes;
    w[EMO_DESC_CRC] = crc;
    w[EMO_DESC_RESULTS] = results;
    w[EMO_DESC_HOST_LO] = host_lo;
    w[EMO_DESC_HOST_HI] = host_hi;
    w[EMO_DESC_FORM] = form;
    return w;
  }
};

constexpr std::uint32_t kDescAt = EMO_ONCHIP_RAM_BASE + 0x100u;

class Firmware : public ::testing::Test {
 protected:
  // Runs the firmware to its return and checks what must hold in every run.
  void run() {
    ASSERT_EQ(fake.run(), 0);
    EXPECT_FALSE(fake.runaway) << "the firmware kept accessing registers without end";
    EXPECT_EQ(fake.hangs, 0) << "the firmware slept with nothing left to wake it";
    EXPECT_EQ(fake.overwrites, 0) << "a response was written over an unread one";
    EXPECT_EQ(fake.empty_command_reads, 0) << "COMMAND read with no message pending";
    EXPECT_TRUE(fake.bad_addresses.empty())
        << fake.bad_addresses.size() << " bad accesses, the first at "
        << hex(fake.bad_addresses.at(0));
    ASSERT_FALSE(fake.states.empty());
    EXPECT_EQ(fake.states.back(), EMO_FW_STATE_HALTED);
  }
  void send_run(const Descriptor& d, std::uint32_t at = kDescAt) {
    fake.put_descriptor(at, d.words());
    fake.send(EMO_CMD_RUN_CYCLE, at);
  }
  static Message ok(std::uint32_t detail) { return {EMO_RESP_OK, detail}; }

  FakePlatform fake;
};

// ---- boot, idle and the simple commands -------------------------------------------------------

TEST(FirmwareTimeout, StageTimeoutIsBasePlusTwoCyclesPerByteAndSaturates) {
  EXPECT_EQ(emo_fw_stage_timeout(0), 1000000u);
  EXPECT_EQ(emo_fw_stage_timeout(1), 1000002u);
  EXPECT_EQ(emo_fw_stage_timeout(123456), 1000000u + 2u * 123456u);
  const std::uint32_t largest = (UINT32_MAX - 1000000u) / 2u;
  EXPECT_EQ(emo_fw_stage_timeout(largest), 1000000u + 2u * largest);
  EXPECT_EQ(emo_fw_stage_timeout(largest + 1), UINT32_MAX);
  // Where a wrapping sum would be exactly 0, i.e. "no timeout" to wait_irq.
  EXPECT_EQ(emo_fw_stage_timeout((0x100000000ull - 1000000u) / 2u), UINT32_MAX);
  EXPECT_EQ(emo_fw_stage_timeout(UINT32_MAX), UINT32_MAX);
}

TEST_F(Firmware, BootsWithTheMessageInterruptEnabledBeforeWaiting) {
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  ASSERT_FALSE(fake.log.empty());
  EXPECT_EQ(fake.log[0].op, Op::Write);
  EXPECT_EQ(fake.log[0].address, EMO_SYS_BASE + EMO_SYS_FW_STATE);
  EXPECT_EQ(fake.log[0].value, EMO_FW_STATE_BOOT);
  const long enable =
      fake.index_of_write(EMO_MBOX_CMD_BASE + EMO_MBOX_INTMASK, EMO_MBOX_INT_MESSAGE);
  ASSERT_GE(enable, 0);
  for (long i = 0; i < enable; ++i) EXPECT_NE(fake.log[static_cast<std::size_t>(i)].op, Op::Wait);
  ASSERT_GE(fake.states.size(), 2u);
  EXPECT_EQ(fake.states[1], EMO_FW_STATE_IDLE);
}

TEST_F(Firmware, IdleSleepsOnTheCommandLineWithoutTimeoutUntilAMessageIsPending) {
  fake.send(EMO_CMD_PING, 1);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  // Two commands, each arriving while the firmware sleeps: two waits, both on the command line
  // alone and without timeout, and no COMMAND read before the message was there.
  const auto waits = fake.waits_on(kCmdLine);
  EXPECT_EQ(waits.size(), 2u);
  for (const Access& w : waits) EXPECT_EQ(w.timeout, 0u);
  for (const Access& a : fake.log)
    if (a.op == Op::Wait) {
      EXPECT_EQ(a.mask, kCmdLine);
    }
}

TEST_F(Firmware, AMessageAlreadyPendingAtBootIsServedWithoutWaiting) {
  fake.send(EMO_CMD_SHUTDOWN);
  fake.deliver_now();
  run();
  for (const Access& a : fake.log) EXPECT_NE(a.op, Op::Wait);
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(0)}));
}

// The line says a message may be there, STATUS says it is: a wake-up without one (a glitch, an
// interrupt another handler took) must send the firmware back to sleep, not to read COMMAND.
TEST_F(Firmware, AnIdleWakeUpWithNoMessagePendingIsSleptThrough) {
  fake.idle_false_wakeups = 2;
  fake.send(EMO_CMD_PING, 7);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(7), ok(0)}));
  EXPECT_EQ(fake.waits_on(kCmdLine).size(), 4u);
}

TEST_F(Firmware, PingIsAnsweredOkWithThePointerEchoed) {
  fake.send(EMO_CMD_PING, 0xCAFEF00Du);
  fake.send(EMO_CMD_SHUTDOWN, 0x1234u);
  run();
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(0xCAFEF00Du), ok(0)}));
  EXPECT_EQ(fake.stream.starts + fake.result.starts, 0);
}

TEST_F(Firmware, ShutdownIsAnsweredOkThenTheFirmwareStopsAndReturnsZero) {
  fake.send(EMO_CMD_SHUTDOWN, 0x55u);
  fake.send(EMO_CMD_PING, 9);  // never served: nobody is listening any more
  run();
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(0)}));
  EXPECT_EQ(fake.commands_left(), 1u);
  EXPECT_EQ(fake.states,
            (std::vector<std::uint32_t>{EMO_FW_STATE_BOOT, EMO_FW_STATE_IDLE, EMO_FW_STATE_DECODE,
                                        EMO_FW_STATE_REPORT, EMO_FW_STATE_HALTED}));
  EXPECT_EQ(fake.cmd_intmask, 0u);
  // Halted is the very last thing it does.
  EXPECT_EQ(fake.log.back().op, Op::Write);
  EXPECT_EQ(fake.log.back().address, EMO_SYS_BASE + EMO_SYS_FW_STATE);
}

TEST_F(Firmware, UnknownCommandGetsAnErrorWithTheCommandAndServingGoesOn) {
  fake.send(0x12345678u, 0xAAAAu);
  fake.send(EMO_CMD_PING, 7);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_UNKNOWN_CMD, 0x12345678u}, ok(7), ok(0)}));
  EXPECT_EQ(fake.writes_to_engines(), 0);
  EXPECT_EQ(fake.ram_reads, 0);
}

TEST_F(Firmware, EachCommandServedIsShownInTheCommandRegisterBeforeDecoding) {
  fake.send(EMO_CMD_PING, 1);
  fake.send(0xBADC0DEu, 2);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.fw_commands,
            (std::vector<std::uint32_t>{EMO_CMD_PING, 0xBADC0DEu, EMO_CMD_SHUTDOWN}));
  const long shown = fake.index_of_write(EMO_SYS_BASE + EMO_SYS_FW_COMMAND, 0xBADC0DEu);
  ASSERT_GE(shown, 0);
  EXPECT_EQ(fake.log.at(static_cast<std::size_t>(shown) + 1).address,
            EMO_SYS_BASE + EMO_SYS_FW_STATE);
  EXPECT_EQ(fake.log.at(static_cast<std::size_t>(shown) + 1).value, EMO_FW_STATE_DECODE);
}

TEST_F(Firmware, MailboxesAreAccessedPointerThenCommand) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_PING, 3);
  fake.send(0x0u, 4);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  // The data registers of each mailbox, in the order the firmware touched them.
  std::string cmd, resp;
  for (const Access& a : fake.log) {
    if (a.op == Op::Read && a.address == EMO_MBOX_CMD_BASE + EMO_MBOX_POINTER) cmd += 'P';
    if (a.op == Op::Read && a.address == EMO_MBOX_CMD_BASE + EMO_MBOX_COMMAND) cmd += 'C';
    if (a.op == Op::Write && a.address == EMO_MBOX_RESP_BASE + EMO_MBOX_POINTER) resp += 'P';
    if (a.op == Op::Write && a.address == EMO_MBOX_RESP_BASE + EMO_MBOX_COMMAND) resp += 'C';
  }
  EXPECT_EQ(cmd, "PCPCPCPC");
  EXPECT_EQ(resp, "PCPCPCPC");
  EXPECT_EQ(fake.responses.size(), 4u);
}

// ---- a run --------------------------------------------------------------------------------------

TEST_F(Firmware, RunProgramsExactlyTheDescriptorAndStartsTheResultEngineFirst) {
  const Descriptor d;
  send_run(d);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  ASSERT_EQ(fake.stream.starts, 1);
  ASSERT_EQ(fake.result.starts, 1);
  // What the engines held when they were started.
  EXPECT_EQ(fake.stream.at_start,
            (std::map<std::uint32_t, std::uint32_t>{{EMO_STREAM_REPLICAS, d.replicas},
                                                    {EMO_STREAM_BEATS, d.beats},
                                                    {EMO_STREAM_BYTES, d.bytes},
                                                    {EMO_STREAM_CRC, d.crc},
                                                    {EMO_STREAM_SEQUENCE, d.sequence},
                                                    {EMO_STREAM_FORM, d.form}}));
  EXPECT_EQ(fake.result.at_start,
            (std::map<std::uint32_t, std::uint32_t>{{EMO_RESULT_HOST_LO, d.host_lo},
                                                    {EMO_RESULT_HOST_HI, d.host_hi},
                                                    {EMO_RESULT_COUNT, d.results}}));
  // Nothing reprogrammed after the start.
  EXPECT_EQ(fake.stream.config, fake.stream.at_start);
  EXPECT_EQ(fake.result.config, fake.result.at_start);
  // Both started with their interrupt enabled, the result engine first.
  const std::uint32_t start = EMO_CONTROL_START | EMO_CONTROL_IRQ_ENABLE;
  EXPECT_EQ(fake.result.start_index,
            fake.index_of_write(EMO_RESULT_BASE + EMO_RESULT_CONTROL, start));
  EXPECT_EQ(fake.stream.start_index,
            fake.index_of_write(EMO_STREAM_BASE + EMO_STREAM_CONTROL, start));
  EXPECT_LT(fake.result.start_index, fake.stream.start_index);
  // Both engines' DONE and ERROR cleared before either is started.
  const std::uint32_t clear = EMO_STATUS_DONE | EMO_STATUS_ERROR;
  const long clear_stream = fake.index_of_write(EMO_STREAM_BASE + EMO_STREAM_STATUS, clear);
  const long clear_result = fake.index_of_write(EMO_RESULT_BASE + EMO_RESULT_STATUS, clear);
  ASSERT_GE(clear_stream, 0);
  ASSERT_GE(clear_result, 0);
  EXPECT_LT(clear_stream, fake.result.start_index);
  EXPECT_LT(clear_result, fake.result.start_index);
  EXPECT_EQ(fake.stream.aborts + fake.result.aborts, 0);
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(d.results), ok(0)}));
}

TEST_F(Firmware, RunWaitsForTheStreamThenTheResultsThenAnswersWithCountDone) {
  Descriptor d;
  d.bytes = 7777;
  send_run(d);
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts.push_back({Outcome::Done, 2});
  // The result engine finishes three ticks after the stream and reports a count of its own:
  // the answer's detail must be read from COUNT_DONE, not echoed from the descriptor.
  EngineScript late;
  late.ticks = 5;
  late.count_done_set = true;
  late.count_done = 4000;
  fake.result.scripts.push_back(late);
  run();
  const auto stream_waits = fake.waits_on(kStreamLine);
  const auto result_waits = fake.waits_on(kResultLine);
  EXPECT_EQ(stream_waits.size(), 1u);  // each engine's line wakes the firmware once
  EXPECT_EQ(result_waits.size(), 1u);
  for (const auto* waits : {&stream_waits, &result_waits})
    for (const Access& w : *waits) EXPECT_EQ(w.timeout, emo_fw_stage_timeout(d.bytes));
  // Every stream wait comes before every result wait, and the answer after the results are in.
  long last_stream_wait = -1, first_result_wait = -1, answer = -1;
  for (std::size_t i = 0; i < fake.log.size(); ++i) {
    const Access& a = fake.log[i];
    if (a.op == Op::Wait && a.mask == kStreamLine) last_stream_wait = static_cast<long>(i);
    if (a.op == Op::Wait && a.mask == kResultLine && first_result_wait < 0)
      first_result_wait = static_cast<long>(i);
    if (a.op == Op::Write && a.address == EMO_MBOX_RESP_BASE + EMO_MBOX_COMMAND && answer < 0)
      answer = static_cast<long>(i);
  }
  EXPECT_LT(last_stream_wait, first_result_wait);
  EXPECT_GT(answer, fake.result.finish_index);
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(4000), ok(0)}));
}

TEST_F(Firmware, EnginesAlreadyDoneAreSeenInStatusWithoutAnInterrupt) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts.push_back({Outcome::Done, 0});
  fake.result.scripts.push_back({Outcome::Done, 0});
  run();
  EXPECT_TRUE(fake.waits_on(kStreamLine).empty());
  EXPECT_TRUE(fake.waits_on(kResultLine).empty());
  EXPECT_EQ(fake.responses.at(0), ok(Descriptor{}.results));
}

TEST_F(Firmware, StatesOfARunAreIdleDecodeProgramWaitStreamWaitResultsReport) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.states,
            (std::vector<std::uint32_t>{
                EMO_FW_STATE_BOOT, EMO_FW_STATE_IDLE, EMO_FW_STATE_DECODE, EMO_FW_STATE_PROGRAM,
                EMO_FW_STATE_WAIT_STREAM, EMO_FW_STATE_WAIT_RESULTS, EMO_FW_STATE_REPORT,
                EMO_FW_STATE_IDLE, EMO_FW_STATE_DECODE, EMO_FW_STATE_REPORT, EMO_FW_STATE_HALTED}));
  // Each response is posted in REPORT; the engines are programmed in PROGRAM.
  for (std::uint32_t s : fake.state_at_response) EXPECT_EQ(s, EMO_FW_STATE_REPORT);
  const long program = fake.index_of_write(EMO_SYS_BASE + EMO_SYS_FW_STATE, EMO_FW_STATE_PROGRAM);
  const long wait_stream =
      fake.index_of_write(EMO_SYS_BASE + EMO_SYS_FW_STATE, EMO_FW_STATE_WAIT_STREAM);
  EXPECT_LT(program, fake.result.start_index);
  EXPECT_LT(fake.stream.start_index, wait_stream);
}

// ---- faults -------------------------------------------------------------------------------------

TEST_F(Firmware, StreamErrorAbortsBothEnginesAndReportsTheStreamStatus) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts.push_back({Outcome::Error, 1, EMO_STREAM_ERR_CRC});
  fake.result.scripts.push_back({Outcome::Never, 1});
  run();
  const std::uint32_t status = EMO_STATUS_ERROR | (EMO_STREAM_ERR_CRC << 8);
  EXPECT_EQ(fake.responses, (std::vector<Message>{{EMO_RESP_ERR_STREAM, status}, ok(0)}));
  EXPECT_EQ(fake.stream.aborts, 1);
  EXPECT_EQ(fake.result.aborts, 1);
  EXPECT_GT(fake.stream.abort_indices.at(0), fake.stream.finish_index);
  // The stream first, so the processor is no longer fed when its reader goes.
  EXPECT_LT(fake.stream.abort_indices.at(0), fake.result.abort_indices.at(0));
  EXPECT_TRUE(fake.waits_on(kResultLine).empty());
  for (std::uint32_t s : fake.states) EXPECT_NE(s, EMO_FW_STATE_WAIT_RESULTS);
}

TEST_F(Firmware, ResultErrorAbortsBothEnginesAndReportsTheResultStatus) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts.push_back({Outcome::Done, 1});
  fake.result.scripts.push_back({Outcome::Error, 3, 0x5Au});
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_RESULT, EMO_STATUS_ERROR | (0x5Au << 8)}, ok(0)}));
  EXPECT_EQ(fake.stream.aborts, 1);
  EXPECT_EQ(fake.result.aborts, 1);
}

// ERROR is read before DONE: an engine that reports both has failed, and the run with it.
TEST_F(Firmware, AnErrorBesideDoneEndsTheRunAsAnError) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts.push_back({Outcome::Done, 1});
  EngineScript failed{Outcome::Error, 2, 0x21u};
  failed.error_with_done = true;
  fake.result.scripts.push_back(failed);
  run();
  const std::uint32_t status = EMO_STATUS_ERROR | EMO_STATUS_DONE | (0x21u << 8);
  EXPECT_EQ(fake.responses, (std::vector<Message>{{EMO_RESP_ERR_RESULT, status}, ok(0)}));
  EXPECT_EQ(fake.stream.aborts, 1);
  EXPECT_EQ(fake.result.aborts, 1);
  EXPECT_LT(fake.stream.abort_indices.at(0), fake.result.abort_indices.at(0));
}

TEST_F(Firmware, AStreamThatNeverFinishesTimesOutNamingWaitStream) {
  Descriptor d;
  d.bytes = 1000;
  send_run(d);
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts.push_back({Outcome::Never, 1});
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_TIMEOUT, EMO_FW_STATE_WAIT_STREAM}, ok(0)}));
  const auto waits = fake.waits_on(kStreamLine);
  ASSERT_EQ(waits.size(), 1u);  // one timed-out wait ends the stage
  EXPECT_EQ(waits[0].timeout, emo_fw_stage_timeout(d.bytes));
  EXPECT_EQ(waits[0].value, 0u);
  EXPECT_EQ(fake.stream.aborts, 1);
  EXPECT_EQ(fake.result.aborts, 1);
}

TEST_F(Firmware, ResultsThatNeverFinishTimeOutNamingWaitResults) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.result.scripts.push_back({Outcome::Never, 1});
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_TIMEOUT, EMO_FW_STATE_WAIT_RESULTS}, ok(0)}));
  EXPECT_EQ(fake.waits_on(kResultLine).size(), 1u);
  EXPECT_EQ(fake.stream.aborts, 1);
  EXPECT_EQ(fake.result.aborts, 1);
}

TEST_F(Firmware, AStaleDoneFromAnEarlierRunIsNotTakenForThisRunsCompletion) {
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.status = fake.result.status = EMO_STATUS_DONE;
  fake.stream.scripts.push_back({Outcome::Never, 1});
  fake.result.scripts.push_back({Outcome::Never, 1});
  run();
  EXPECT_EQ(fake.responses.at(0), (Message{EMO_RESP_ERR_TIMEOUT, EMO_FW_STATE_WAIT_STREAM}));
}

TEST_F(Firmware, SpuriousWakeupsAreToleratedAndAStuckLineEndsInATimeout) {
  EngineScript noisy;  // the line is up while busy; DONE comes on the fourth tick
  noisy.ticks = 4;
  noisy.stuck_line = true;
  EngineScript stuck;  // the line is up and the engine never finishes
  stuck.outcome = Outcome::Never;
  stuck.stuck_line = true;
  send_run(Descriptor{});
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts = {noisy, stuck};
  run();
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(Descriptor{}.results),
                                                  {EMO_RESP_ERR_TIMEOUT, EMO_FW_STATE_WAIT_STREAM},
                                                  ok(0)}));
  EXPECT_EQ(fake.waits_on(kStreamLine).size(), 4u + EMO_FW_MAX_SPURIOUS_WAKEUPS);
}

// ---- descriptor validation ----------------------------------------------------------------------

struct BadDescriptor {
  const char* name;
  std::uint32_t word;
  std::uint32_t value;
  std::uint32_t processor_replicas;
  std::uint32_t expected_index;
  std::uint32_t also_zero = EMO_DESC_WORDS;  // a second invalid word, or none
};

void PrintTo(const BadDescriptor& p, std::ostream* os) { *os << p.name; }

class FirmwareDescriptor : public Firmware, public ::testing::WithParamInterface<BadDescriptor> {};

TEST_P(FirmwareDescriptor, IsRejectedWithTheWordIndexAndNothingProgrammed) {
  const BadDescriptor& p = GetParam();
  std::vector<std::uint32_t> words = Descriptor{}.words();
  words.at(p.word) = p.value;
  if (p.also_zero != EMO_DESC_WORDS) words.at(p.also_zero) = 0;
  fake.sys_replicas = p.processor_replicas;
  fake.put_descriptor(kDescAt, words);
  fake.send(EMO_CMD_RUN_CYCLE, kDescAt);
  fake.send(EMO_CMD_PING, 5);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_DESCRIPTOR, p.expected_index}, ok(5), ok(0)}));
  EXPECT_EQ(fake.writes_to_engines(), 0);
  for (std::uint32_t s : fake.states) EXPECT_NE(s, EMO_FW_STATE_PROGRAM);
}

INSTANTIATE_TEST_SUITE_P(
    Words, FirmwareDescriptor,
    ::testing::Values(BadDescriptor{"ReplicasZero", EMO_DESC_REPLICAS, 0, 8, EMO_DESC_REPLICAS},
                      // The processor claims 32: only the firmware's own limit of 16 can reject 17.
                      BadDescriptor{"ReplicasSeventeen", EMO_DESC_REPLICAS, 17, 32,
                                    EMO_DESC_REPLICAS},
                      BadDescriptor{"ReplicasMoreThanTheProcessorHas", EMO_DESC_REPLICAS, 5, 4,
                                    EMO_DESC_REPLICAS},
                      BadDescriptor{"BeatsZero", EMO_DESC_BEATS, 0, 8, EMO_DESC_BEATS},
                      BadDescriptor{"BytesZero", EMO_DESC_BYTES, 0, 8, EMO_DESC_BYTES},
                      BadDescriptor{"ResultsZero", EMO_DESC_RESULTS, 0, 8, EMO_DESC_RESULTS},
                      BadDescriptor{"FormUnknown", EMO_DESC_FORM, 2, 8, EMO_DESC_FORM},
                      // Two invalid words: the first is named.
                      BadDescriptor{"BeatsAndResultsZero", EMO_DESC_BEATS, 0, 8, EMO_DESC_BEATS,
                                    EMO_DESC_RESULTS}),
    [](const ::testing::TestParamInfo<BadDescriptor>& info) {
      return std::string(info.param.name);
    });

class FirmwarePointer : public Firmware, public ::testing::WithParamInterface<std::uint32_t> {};

TEST_P(FirmwarePointer, OutsideRamOrUnalignedIsRejectedWithoutReadingIt) {
  fake.send(EMO_CMD_RUN_CYCLE, GetParam());
  fake.send(EMO_CMD_PING, 6);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(
      fake.responses,
      (std::vector<Message>{{EMO_RESP_ERR_DESCRIPTOR, EMO_FW_DETAIL_BAD_POINTER}, ok(6), ok(0)}));
  EXPECT_EQ(fake.ram_reads, 0);
  EXPECT_EQ(fake.writes_to_engines(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Pointers, FirmwarePointer,
    ::testing::Values(EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE - kDescriptorBytes +
                          4,  // 7 words of room:
                              // the 8th is the command mailbox
                      EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE, EMO_STREAM_BASE,
                      0xFFFFFFFCu,  // pointer + 32 wraps to inside the RAM
                      EMO_ONCHIP_RAM_BASE + 0x102u),
    [](const ::testing::TestParamInfo<std::uint32_t>& info) { return "At" + hex(info.param); });

struct GoodDescriptor {
  const char* name;
  std::uint32_t replicas;
  std::uint32_t processor_replicas;
  std::uint32_t at;
};

void PrintTo(const GoodDescriptor& p, std::ostream* os) { *os << p.name; }

class FirmwareAccepts : public Firmware, public ::testing::WithParamInterface<GoodDescriptor> {};

TEST_P(FirmwareAccepts, TheEdgesOfTheValidRange) {
  const GoodDescriptor& p = GetParam();
  Descriptor d;
  d.replicas = p.replicas;
  fake.sys_replicas = p.processor_replicas;
  send_run(d, p.at);
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(d.results), ok(0)}));
  EXPECT_EQ(fake.stream.at_start.at(EMO_STREAM_REPLICAS), p.replicas);
}

INSTANTIATE_TEST_SUITE_P(
    Edges, FirmwareAccepts,
    ::testing::Values(GoodDescriptor{"OneReplica", 1, 1, kDescAt},
                      GoodDescriptor{"SixteenReplicas", 16, 16, kDescAt},
                      GoodDescriptor{"AsManyAsTheProcessor", 8, 8, kDescAt},
                      GoodDescriptor{"AtTheStartOfRam", 7, 8, EMO_ONCHIP_RAM_BASE},
                      GoodDescriptor{"AtTheEndOfRam", 7, 8,
                                     EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE - kDescriptorBytes}),
    [](const ::testing::TestParamInfo<GoodDescriptor>& info) {
      return std::string(info.param.name);
    });

// ---- several commands and the response mailbox --------------------------------------------------

TEST_F(Firmware, SeveralCommandsInARowAreEachAnsweredOnceInOrder) {
  Descriptor a, b;
  b.results = 99;
  Descriptor bad;
  bad.bytes = 0;
  send_run(a, 0x100);
  fake.send(EMO_CMD_PING, 1);
  fake.send(0xFFFFFFFFu, 2);
  send_run(b, 0x200);  // its stream fails (CRC)
  send_run(bad, 0x300);
  send_run(b, 0x400);  // after the failed run: the engines work again
  fake.send(EMO_CMD_PING, 3);
  fake.send(EMO_CMD_SHUTDOWN);
  fake.stream.scripts = {
      {Outcome::Done, 1}, {Outcome::Error, 2, EMO_STREAM_ERR_SEQUENCE}, {Outcome::Done, 3}};
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{
                ok(a.results),
                ok(1),
                {EMO_RESP_ERR_UNKNOWN_CMD, 0xFFFFFFFFu},
                {EMO_RESP_ERR_STREAM, EMO_STATUS_ERROR | (EMO_STREAM_ERR_SEQUENCE << 8)},
                {EMO_RESP_ERR_DESCRIPTOR, EMO_DESC_BYTES},
                ok(b.results),
                ok(3),
                ok(0)}));
  EXPECT_EQ(fake.commands_left(), 0u);
  EXPECT_EQ(fake.stream.starts, 3);
  EXPECT_EQ(fake.result.starts, 3);
}

TEST_F(Firmware, AFullResponseMailboxIsWaitedOutAndNeverOverwritten) {
  fake.resp_full_ticks = 6;  // the CC has not read an earlier response yet
  fake.resp_hold_ticks = 4;  // and takes a while to read each of ours
  fake.send(EMO_CMD_PING, 1);
  fake.send(EMO_CMD_PING, 2);
  send_run(Descriptor{});
  fake.send(EMO_CMD_SHUTDOWN);
  run();  // checks that nothing was written into the full mailbox
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(1), ok(2), ok(Descriptor{}.results), ok(0)}));
  // The waiting is polling: sleeps on no line, each a short bounded delay, in REPORT.
  const auto polls = fake.waits_on(0u);
  EXPECT_GE(polls.size(), 4u);
  for (const Access& w : polls) EXPECT_EQ(w.timeout, EMO_FW_RESPONSE_POLL_CYCLES);
}

}  // namespace

// ---- the parameter table ------------------------------------------------------------------------

constexpr std::uint32_t kTableDescAt = EMO_ONCHIP_RAM_BASE + 0x200u;
constexpr std::uint32_t kTableAt = EMO_ONCHIP_RAM_BASE + 0x1000u;

class FirmwareTable : public Firmware {
 protected:
  // Three entries whose every word is distinct, in on-chip RAM, and their descriptor.
  void SetUp() override {
    for (std::uint32_t i = 0; i < 3 * EMO_TABLE_ENTRY_WORDS; ++i)
      entries.push_back(0x3F000000u + 17u * i);
    fake.put_descriptor(kTableAt, entries);
    std::vector<std::uint8_t> bytes;
    for (std::uint32_t w : entries)
      for (int b = 0; b < 4; ++b) bytes.push_back(static_cast<std::uint8_t>(w >> (8 * b)));
    descriptor = {3, kTableAt, emo::crc32(bytes.data(), bytes.size())};
  }
  void send_load() {
    fake.put_descriptor(kTableDescAt, descriptor);
    fake.send(EMO_CMD_LOAD_TABLE, kTableDescAt);
    fake.send(EMO_CMD_SHUTDOWN);
  }
  std::vector<std::uint32_t> entries;
  std::vector<std::uint32_t> descriptor;
};

TEST_F(FirmwareTable, CopiesEveryWordInOrderAndAnswersWithTheEntries) {
  send_load();
  run();
  EXPECT_EQ(fake.responses, (std::vector<Message>{ok(3), ok(0)}));
  EXPECT_EQ(fake.table.words, entries);
  EXPECT_EQ(fake.table.clears, 1);  // once, before the first word
  EXPECT_NE(std::find(fake.states.begin(), fake.states.end(), EMO_FW_STATE_LOAD_TABLE),
            fake.states.end());
  EXPECT_EQ(fake.writes_to_engines(), 0);
}

TEST_F(FirmwareTable, ACorruptedTableIsReportedAndLeftEmpty) {
  descriptor[EMO_TDESC_CRC] ^= 1u;  // as if one bit of the entries had flipped on the link
  send_load();
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_TABLE, EMO_TABLE_FAULT_CRC}, ok(0)}));
  EXPECT_TRUE(fake.table.words.empty());
  EXPECT_EQ(fake.table.clears, 2);
}

TEST_F(FirmwareTable, AShortLoadIsReportedAndLeftEmpty) {
  fake.table.keep_words = 2 * EMO_TABLE_ENTRY_WORDS + 3;  // the third entry never arrives whole
  send_load();
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_TABLE, EMO_TABLE_FAULT_SHORT}, ok(0)}));
  EXPECT_TRUE(fake.table.words.empty());
}

TEST_F(FirmwareTable, ARefusedWordIsReported) {
  fake.table.refuse = true;
  send_load();
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_TABLE, EMO_TABLE_FAULT_REFUSED}, ok(0)}));
  EXPECT_TRUE(fake.table.words.empty());
}

struct BadTableDescriptor {
  const char* name;
  std::uint32_t entries, address, depth;
  std::uint32_t expected_detail;
};

void PrintTo(const BadTableDescriptor& p, std::ostream* os) { *os << p.name; }

class FirmwareTableDescriptor : public FirmwareTable,
                                public ::testing::WithParamInterface<BadTableDescriptor> {};

TEST_P(FirmwareTableDescriptor, IsRejectedWithoutTouchingTheTable) {
  const BadTableDescriptor& p = GetParam();
  descriptor[EMO_TDESC_ENTRIES] = p.entries;
  descriptor[EMO_TDESC_ADDRESS] = p.address;
  fake.table.depth = p.depth;
  send_load();
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_DESCRIPTOR, p.expected_detail}, ok(0)}));
  EXPECT_EQ(fake.table.clears, 0);
  EXPECT_TRUE(fake.table.words.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Words, FirmwareTableDescriptor,
    ::testing::Values(
        BadTableDescriptor{"NoEntries", 0, kTableAt, 256, EMO_TDESC_ENTRIES},
        BadTableDescriptor{"MoreEntriesThanTheTableHolds", 5, kTableAt, 4, EMO_TDESC_ENTRIES},
        BadTableDescriptor{"UnalignedEntries", 3, kTableAt + 2, 256, EMO_TDESC_ADDRESS},
        // The last entry would end 4 bytes past the RAM.
        BadTableDescriptor{
            "EntriesRunPastTheRam", 3,
            EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE - 3 * 4 * EMO_TABLE_ENTRY_WORDS + 4, 256,
            EMO_TDESC_ADDRESS},
        BadTableDescriptor{"EntriesOutsideTheRam", 3, EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE,
                           256, EMO_TDESC_ADDRESS}),
    [](const ::testing::TestParamInfo<BadTableDescriptor>& info) {
      return std::string(info.param.name);
    });

TEST_F(FirmwareTable, ADescriptorPointerOutsideTheRamIsRejected) {
  fake.send(EMO_CMD_LOAD_TABLE,
            EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE - 8);  // 12 bytes do not fit
  fake.send(EMO_CMD_SHUTDOWN);
  run();
  EXPECT_EQ(fake.responses,
            (std::vector<Message>{{EMO_RESP_ERR_DESCRIPTOR, EMO_FW_DETAIL_BAD_POINTER}, ok(0)}));
  EXPECT_EQ(fake.table.clears, 0);
}
