// SPDX-License-Identifier: Apache-2.0
#include "cosim/platform.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <systemc>

#include "core/emo_regs.h"
#include "core/result_record.hpp"
#include "cosim/avalon_interconnect.hpp"
#include "cosim/cycle_checker.hpp"
#include "cosim/fault_injector.hpp"
#include "cosim/host_cc.hpp"
#include "cosim/host_memory.hpp"
#include "cosim/latency_check.hpp"
#include "cosim/link.hpp"
#include "cosim/mailbox.hpp"
#include "cosim/nios_cpu.hpp"
#include "cosim/onchip_ram.hpp"
#include "cosim/platform_probe_sampler.hpp"
#include "cosim/processor_model.hpp"
#include "cosim/report.hpp"
#include "cosim/result_engine.hpp"
#include "cosim/stream_engine.hpp"
#include "cosim/sys_regs.hpp"
#include "paper/platform_presets.hpp"

namespace emo::cosim {

using sc_core::SC_PS;
using sc_core::sc_time;

namespace {

constexpr std::uint64_t RegisterBlockSize = 0x100;
constexpr std::uint64_t MailboxSize = 0x20;
constexpr double AvalonCyclesPerAccess = 2;  // address and data phase of a simple slave
constexpr std::uint64_t ProgressEveryCycles = 1u << 16;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

sc_time clock_period(const PlatformConfig& config) {
  return sc_time(1e6 / paper::fmax_for(paper::find_device(config.device), config.replicas).mhz,
                 SC_PS);
}

std::uint64_t contributions_in(const std::vector<AttentionCycle>& cycles) {
  std::uint64_t total = 0;
  for (const auto& c : cycles) total += c.contribution_count();
  return total;
}

// The platform's top: it creates the components and binds them (sockets, the address map,
// interrupt lines, the callbacks between them); what each does is the component's own.
class Platform : public sc_core::sc_module {
 public:
  Platform(sc_core::sc_module_name name, const PlatformConfig& config,
           const std::vector<AttentionCycle>& cycles)
      : sc_module(name),
        nios_period_(1e6 / config.nios_mhz, SC_PS),
        link("link", paper::find_link(config.link)),
        faults("fault_injector", config.faults, RxWindowBase, RxWindowSize, TableAddress,
               TableRegionBytes),
        bus("avalon", nios_period_ * AvalonCyclesPerAccess),
        ram("onchip_ram", EMO_ONCHIP_RAM_BASE, EMO_ONCHIP_RAM_SIZE),
        command_mailbox("mailbox_cmd", command_irq_),
        response_mailbox("mailbox_resp", response_irq_),
        table("table_port", static_cast<std::uint32_t>(MaxTableDepth)),
        stream("stream_engine", stream_irq_, config.replicas, config.rx_buffer_bytes, table),
        results("result_engine", result_irq_, config.result_burst_records),
        sys("sys_regs", config.replicas),
        processor("processor", verilated::make_processor(config.replicas, config.stage_gating),
                  clock_period(config), link.latency(), stream, table, results),
        nios("nios", nios_period_, {&command_irq_, &stream_irq_, &result_irq_}),
        memory("host_memory", HostResultBase),
        host("cc", config, cycles, link, memory, response_irq_, stream, sys),
        checker(memory, config.replicas, config.budget_s, config.required_mops,
                clock_period(config), config.diagnose_count) {
    host.link_port.bind(link.from_host);
    link.to_fpga.bind(faults.from_link);
    faults.to_fpga.bind(bus.masters);
    nios.data_master.bind(bus.masters);
    bus.map("onchip_ram", EMO_ONCHIP_RAM_BASE, EMO_ONCHIP_RAM_SIZE, ram.port);
    bus.map("mailbox_cmd", EMO_MBOX_CMD_BASE, MailboxSize, command_mailbox.regs);
    bus.map("mailbox_resp", EMO_MBOX_RESP_BASE, MailboxSize, response_mailbox.regs);
    bus.map("stream_engine", EMO_STREAM_BASE, RegisterBlockSize, stream.regs);
    bus.map("result_engine", EMO_RESULT_BASE, RegisterBlockSize, results.regs);
    bus.map("sys_regs", EMO_SYS_BASE, RegisterBlockSize, sys.regs);
    bus.map("table_port", EMO_TABLE_BASE, RegisterBlockSize, table.regs);
    bus.map("rx_window", RxWindowBase, RxWindowSize, stream.rx_window);
    results.to_host.bind(link.from_fpga);
    link.to_host.bind(memory.port);
    faults.arm(nios, processor, results);

    processor.skip_idle_rounds(config.skip_idle_rounds);
    if (config.progress) {
      processor.on_progress(
          [this, progress = config.progress, total = contributions_in(cycles)](std::uint64_t done) {
            progress(checker.slots_closed() + done, total);
          },
          ProgressEveryCycles);
    }
    if (config.wave.enabled() && !processor.driver().wave_open()) {
      processor.driver().open_wave(config.wave,
                                   static_cast<std::uint64_t>(clock_period(config).value()));
    }
    processor.probe_platform(
        PlatformProbeSampler(link, host, stream, results, command_mailbox, response_mailbox, sys));
    processor.time_evaluation(config.time_parts);
    host.on_cycle_done(
        [this, timed = config.time_parts](const AttentionCycle& cycle, CycleRecord& record) {
          const auto start = std::chrono::steady_clock::now();
          checker.close_cycle(cycle, record, processor.stats());
          if (timed) check_wall += std::chrono::steady_clock::now() - start;
          processor.reset_stats();
        });
  }

 private:
  sc_time nios_period_;
  IrqLine command_irq_, response_irq_, stream_irq_, result_irq_;

 public:
  Link link;
  FaultInjector faults;
  AvalonInterconnect bus;
  OnchipRam ram;
  Mailbox command_mailbox, response_mailbox;
  TablePort table;
  StreamEngine stream;
  ResultEngine results;
  SysRegs sys;
  ProcessorModel processor;
  NiosCpu nios;
  HostMemory memory;
  HostCc host;
  CycleChecker checker;
  std::chrono::steady_clock::duration check_wall{};  // in checker.close_cycle, when timed
};

}  // namespace

bool PlatformReport::ok() const {
  if (!firmware_error.empty() || cycles.empty() || systemc_errors > 0) return false;
  for (const auto& l : latencies) {
    if (!l.ok()) return false;
  }
  for (const auto& c : cycles) {
    if (!c.error.empty() || c.mismatched || c.missing || c.unexpected) return false;
  }
  return true;
}

PlatformReport run_platform(const PlatformConfig& config,
                            const std::vector<AttentionCycle>& cycles) {
  const auto wall_start = std::chrono::steady_clock::now();
  PlatformReport report;
  report.device = config.device;
  report.link = config.link;
  report.replicas = config.replicas;
  const paper::FmaxEstimate fmax =
      paper::fmax_for(paper::find_device(config.device), config.replicas);
  report.fmax_mhz = fmax.mhz;
  report.fmax_extrapolated = fmax.extrapolated;
  report.link_contribution_rate =
      paper::link_contribution_rate(paper::find_link(config.link), ContributionBytes);
  report.stream = config.stream;
  report.compact_link_contribution_rate = paper::link_contribution_rate(
      paper::find_link(config.link), link_bytes_per_contribution(StreamForm::Compact));
  const auto latency_start = std::chrono::steady_clock::now();
  report.latencies = measure_latencies(config.replicas);
  const double latency_s = seconds_since(latency_start);

  sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO,
                                          sc_core::SC_DO_NOTHING);  // "stopped by user"
  const auto errors = [] {
    return sc_core::sc_report_handler::get_count(sc_core::SC_ERROR) +
           sc_core::sc_report_handler::get_count(sc_core::SC_FATAL);
  };
  const int warnings_before = sc_core::sc_report_handler::get_count(sc_core::SC_WARNING);
  const int errors_before = errors();
  auto platform = std::make_unique<Platform>("platform", config, cycles);
  std::string systemc_error;
  try {
    sc_core::sc_start();
  } catch (const sc_core::sc_report& e) {
    // The kernel hands on what a process threw; the cycles reported so far still stand.
    systemc_error = systemc_report_line(e);
  }
  report.systemc_warnings =
      sc_core::sc_report_handler::get_count(sc_core::SC_WARNING) - warnings_before;
  report.systemc_errors = errors() - errors_before;
  report.cycles = platform->checker.take_reports();
  report.firmware_error = !systemc_error.empty() ? systemc_error : platform->host.fatal_error();
  if (report.firmware_error.empty() && !platform->host.finished()) {
    report.firmware_error = "the simulation stopped before the CC finished (deadlock)";
  }
  if (platform->processor.driver().wave_open()) {
    try {
      platform->processor.driver().close_wave();
      report.wave_path = config.wave.path;
    } catch (const std::exception& e) {
      report.firmware_error += (report.firmware_error.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  report.wall_s = seconds_since(wall_start);
  if (config.time_parts) {
    report.parts.latency_s = latency_s;
    report.parts.rtl_s = platform->processor.rtl_wall_s();
    report.parts.check_s = std::chrono::duration<double>(platform->check_wall).count();
  }
  return report;
}

}  // namespace emo::cosim
