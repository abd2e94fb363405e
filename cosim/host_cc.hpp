// SPDX-License-Identifier: Apache-2.0
// The robot's control computer (CC) on the host side of the link, reduced to its protocol: for each
// attention cycle it takes the host's plan (host/cycle_plan: schedule, stream, CRC-32, result
// map), writes the command descriptor and posts RUN1 through the command mailbox, streams the
// data, and waits for the firmware's answer on the response mailbox. What came back is checked
// and accounted by whoever receives the cycle's record (the platform).
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "core/attention_cycle.hpp"
#include "core/parameter_table.hpp"
#include "cosim/host_memory.hpp"
#include "cosim/irq_line.hpp"
#include "cosim/link.hpp"
#include "cosim/platform_config.hpp"
#include "cosim/stream_engine.hpp"
#include "cosim/sys_regs.hpp"
#include "host/cycle_plan.hpp"

namespace emo::cosim {

// Where the CC puts things in the FPGA's address space and in its own.
inline constexpr std::uint64_t DescriptorAddress = 0x00000100u;
inline constexpr std::uint64_t TableDescriptorAddress = 0x00000200u;
// A parameter table load's entries, in on-chip RAM, room for the largest table.
inline constexpr std::uint64_t TableAddress = 0x00001000u;
inline constexpr std::uint64_t TableRegionBytes = MaxTableDepth * ParameterEntryBytes;
static_assert(TableAddress + TableRegionBytes <= EMO_ONCHIP_RAM_BASE + EMO_ONCHIP_RAM_SIZE,
              "the largest table fits in on-chip RAM");
inline constexpr std::uint64_t RxWindowBase = 0x10000000u;
inline constexpr std::uint64_t RxWindowSize = 0x10000000u;
inline constexpr std::uint64_t HostResultBase = 0x80000000u;

// What the CC saw of one attention cycle.
struct CycleRecord {
  std::size_t index = 0;
  host::CyclePlan plan;
  // t_e runs from `start` to `end`: the cycle's first stream byte, or, when the host's
  // preparation is counted (PlatformConfig::host_prep_s), the moment its trace was available.
  sc_core::sc_time start, first_byte, end;  // end: its last result in host memory
  double host_prep_wall_s = 0;  // the CC's schedule + pack + CRC, in this machine's wall time
  sc_core::sc_time link_busy;   // the downstream wire's busy time in between
  std::string error;            // the firmware's answer or a timeout; empty when OK
  std::uint64_t table_load_bytes =
      0;  // a parameter table load before the run: entries and descriptor
  sc_core::sc_time table_load_time;  // from the cycle's first byte to the firmware's answer to TBL1
};

class HostCc : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<HostCc> link_port;

  HostCc(sc_core::sc_module_name name, const PlatformConfig& config,
         const std::vector<AttentionCycle>& cycles, Link& link, HostMemory& memory,
         const IrqLine& response_irq, const StreamEngine& stream_view, const SysRegs& sys_view);

  // Called at the end of each cycle, while host memory still holds its results.
  void on_cycle_done(std::function<void(const AttentionCycle&, CycleRecord&)> done) {
    done_ = std::move(done);
  }
  const std::string& fatal_error() const { return fatal_; }
  bool finished() const { return finished_; }
  // The attention cycle in flight (for waveforms): its index, and whether it is between its
  // first byte and its answer.
  std::uint32_t current_cycle() const { return current_cycle_; }
  bool cycle_active() const { return cycle_active_; }

 private:
  struct Response {
    bool arrived = false;
    std::uint32_t command = 0, detail = 0;
  };

  void run();
  CycleRecord run_cycle(std::size_t index, const AttentionCycle& cycle);
  // TBL1: the plan's table into on-chip RAM, then the command; "" or what went wrong.
  std::string load_table(const host::CyclePlan& plan, std::size_t index);
  // RUN1: the descriptor, the command and the stream, then the firmware's answer; "" or what went
  // wrong.
  std::string run_stream(const host::CyclePlan& plan, std::size_t emotions, std::size_t index);
  void post(std::uint32_t command, std::uint32_t pointer);
  Response wait_response(const sc_core::sc_time& timeout);
  Response command(std::uint32_t command, std::uint32_t pointer, const sc_core::sc_time& timeout);
  void write(std::uint64_t address, const std::uint8_t* data, std::size_t length);
  void write32(std::uint64_t address, std::uint32_t value);
  // Words as the Nios II reads them (little-endian), in one write.
  template <std::size_t N>
  void write_words(std::uint64_t address, const std::array<std::uint32_t, N>& words);
  std::uint32_t read32(std::uint64_t address);
  std::string describe_response(const Response& r) const;
  std::string firmware_situation();

  const PlatformConfig& config_;
  const std::vector<AttentionCycle>& cycles_;
  Link& link_;
  HostMemory& memory_;
  const IrqLine& response_irq_;
  const StreamEngine& stream_view_;  // read only for fault reports, as a JTAG probe would
  const SysRegs& sys_view_;
  std::string fatal_;
  bool finished_ = false;
  std::uint32_t sequence_ = 0;
  std::optional<ParameterTable>
      loaded_table_;  // what the processor's table holds, as far as the CC knows
  std::uint32_t current_cycle_ = 0;
  bool cycle_active_ = false;
  std::function<void(const AttentionCycle&, CycleRecord&)> done_;
};

}  // namespace emo::cosim
