// SPDX-License-Identifier: Apache-2.0
#include "cosim/platform.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <systemc>

#include "core/emo_regs.h"
#include "core/result_record.hpp"
#include "cosim/avalon_interconnect.hpp"
#include "cosim/host_cc.hpp"
#include "cosim/host_memory.hpp"
#include "cosim/latency_check.hpp"
#include "cosim/link.hpp"
#include "cosim/mailbox.hpp"
#include "cosim/nios_cpu.hpp"
#include "cosim/onchip_ram.hpp"
#include "cosim/platform_probe.hpp"
#include "cosim/processor_model.hpp"
#include "cosim/report.hpp"
#include "cosim/result_engine.hpp"
#include "cosim/stream_engine.hpp"
#include "cosim/sys_regs.hpp"
#include "paper/platform_presets.hpp"
#include "tb/result_checker.hpp"

namespace emo::cosim {

using sc_core::SC_PS;
using sc_core::sc_time;

namespace {

static_assert(probe_index(PlatformProbe::Count) == verilated::ProbeWords,
              "every probe word of the processor's dump has a meaning on the platform");

constexpr std::uint64_t RegisterBlockSize = 0x100;
constexpr std::uint64_t MailboxSize = 0x20;
constexpr double AvalonCyclesPerAccess = 2;  // address and data phase of a simple slave
constexpr std::uint64_t ProgressEveryCycles = 1u << 16;

class Platform : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(Platform);
  Platform(sc_core::sc_module_name name, const PlatformConfig& config,
           const std::vector<AttentionCycle>& cycles)
      : sc_module(name),
        config_(config),
        nios_period_(1e6 / config.nios_mhz, SC_PS),
        link("link", paper::find_link(config.link)),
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
        host("cc", config, cycles, link, memory, response_irq_, stream, sys) {
    host.link_port.bind(link.from_host);
    link.to_fpga.bind(bus.masters);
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

    const FaultInjection& f = config.faults;
    if (f.keep_stream_bytes)
      link.inject_truncation(RxWindowBase, RxWindowSize, *f.keep_stream_bytes);
    if (f.flip_stream_byte) link.inject_bit_flip(RxWindowBase, RxWindowSize, *f.flip_stream_byte);
    if (f.keep_table_bytes)
      link.inject_truncation(TableAddress, TableRegionBytes, *f.keep_table_bytes);
    if (f.flip_table_byte) link.inject_bit_flip(TableAddress, TableRegionBytes, *f.flip_table_byte);
    if (f.nios_hang_after_commands != 0)
      nios.inject_hang_after_commands(f.nios_hang_after_commands);
    if (f.processor_hang_after_cycles != 0)
      processor.inject_hang_after(f.processor_hang_after_cycles);
    if (f.systemc_report != FaultInjection::SystemcReport::None) SC_THREAD(issue_injected_report);
    processor.skip_idle_rounds(config.skip_idle_rounds);

    std::uint64_t total = 0;
    for (const auto& c : cycles) total += c.contribution_count();
    if (config.progress) {
      processor.on_progress(
          [this, total](std::uint64_t done) { config_.progress(done_before_ + done, total); },
          ProgressEveryCycles);
    }
    if (config.wave.enabled() && !processor.driver().wave_open()) {
      processor.driver().open_wave(config.wave,
                                   static_cast<std::uint64_t>(clock_period(config).value()));
    }
    processor.probe_platform([this](const sc_time& t) {
      verilated::ProbeVector p{};
      auto set = [&p](PlatformProbe word, std::uint64_t value) {
        p[probe_index(word)] = static_cast<std::uint32_t>(value);
      };
      const Link::Activity a = link.downstream_activity(t);
      set(PlatformProbe::AttentionCycle, host.current_cycle());
      set(PlatformProbe::CycleActive, host.cycle_active());
      set(PlatformProbe::LinkBusy, a.busy);
      set(PlatformProbe::LinkInFlight, a.in_flight_bytes);
      set(PlatformProbe::RxLevel, stream.rx_level());
      set(PlatformProbe::BeatsDelivered, stream.beats_delivered());
      set(PlatformProbe::ResultsWritten, results.results_written());
      set(PlatformProbe::MboxCmdStatus, command_mailbox.status());
      set(PlatformProbe::MboxCmdCommand, command_mailbox.command());
      set(PlatformProbe::MboxRespStatus, response_mailbox.status());
      set(PlatformProbe::MboxRespCommand, response_mailbox.command());
      set(PlatformProbe::FwState, sys.firmware_state());
      set(PlatformProbe::FwCommand, sys.firmware_command());
      return p;
    });
    host.on_cycle_done([this](const AttentionCycle& cycle, CycleRecord& record) {
      tb::ResultChecker checker(cycle, std::move(record.plan.results));
      const std::size_t records =
          std::min<std::size_t>(memory.bytes_written() / ResultRecordBytes, cycle.emotion_count());
      checker.check_records(memory.bytes().data(), records);
      const ProcessorStats& s = processor.stats();
      reports.push_back(account_cycle(cycle, record, checker, s, config_.replicas, config_.budget_s,
                                      config_.required_mops));
      done_before_ += s.slots_used;
      processor.reset_stats();
    });
  }

  // Mid-run, from inside a process: where a report of SystemC's own would come from.
  void issue_injected_report() {
    wait(sc_time(1, sc_core::SC_NS));
    constexpr const char* Type = "/emocosim/inject-fault";
    switch (config_.faults.systemc_report) {
      case FaultInjection::SystemcReport::Info:
        SC_REPORT_INFO(Type, "an injected info report");
        break;
      case FaultInjection::SystemcReport::Warning:
        SC_REPORT_WARNING(Type, "an injected warning");
        break;
      case FaultInjection::SystemcReport::Error:
        SC_REPORT_ERROR(Type, "an injected error");
        break;
      case FaultInjection::SystemcReport::Fatal:
        SC_REPORT_FATAL(Type, "an injected fatal error");
        break;
      case FaultInjection::SystemcReport::None:
        break;
    }
  }

  static sc_time clock_period(const PlatformConfig& config) {
    return sc_time(1e6 / paper::fmax_for(paper::find_device(config.device), config.replicas).mhz,
                   SC_PS);
  }

 private:
  const PlatformConfig& config_;
  sc_time nios_period_;
  IrqLine command_irq_, response_irq_, stream_irq_, result_irq_;
  std::uint64_t done_before_ = 0;

 public:
  Link link;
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
  std::vector<CycleReport> reports;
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
  report.latencies = measure_latencies(config.replicas);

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
  report.cycles = std::move(platform->reports);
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
  report.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return report;
}

}  // namespace emo::cosim
