// SPDX-License-Identifier: Apache-2.0
// The tests' faults, as a component of their own: between the link and the FPGA's interconnect it
// corrupts what the host writes into a window (the stream's receive window, the parameter table's
// region) the way a bad wire would, and it arms the faults that live inside other components (a
// hung Nios II, a hung processor) and the injected SystemC report. With no fault configured it
// forwards every transaction untouched (docs/design.md §6).
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <optional>
#include <systemc>
#include <tlm>
#include <vector>

#include "cosim/platform_config.hpp"

namespace emo::cosim {

class NiosCpu;
class ProcessorModel;
class ResultEngine;

// An address window [base, base + size) and what to do to the host's writes into it, counting
// bytes across writes: lose every byte after the first `keep_bytes`, and/or flip bit 0 of the
// byte at `flip_offset`.
struct WriteFault {
  std::uint64_t base = 0, size = 0;
  std::optional<std::uint64_t> keep_bytes;
  std::optional<std::uint64_t> flip_offset;
  std::uint64_t written = 0;  // bytes written into the window so far
};

class FaultInjector : public sc_core::sc_module {
 public:
  // Packets from the link (host -> FPGA) in, forwarded to the interconnect.
  tlm_utils::simple_target_socket<FaultInjector> from_link;
  tlm_utils::simple_initiator_socket<FaultInjector> to_fpga;

  SC_HAS_PROCESS(FaultInjector);
  // The windows the stream's and the table's faults of `faults` apply to.
  FaultInjector(sc_core::sc_module_name name, const FaultInjection& faults,
                std::uint64_t stream_base, std::uint64_t stream_size, std::uint64_t table_base,
                std::uint64_t table_size);

  // The faults that the components keep themselves: a Nios II that stops answering, a
  // processor that stops taking beats.
  void arm(NiosCpu& nios, ProcessorModel& processor, ResultEngine& results) const;

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned int transport_dbg(tlm::tlm_generic_payload& trans);
  void issue_injected_report();

  FaultInjection faults_;
  std::vector<WriteFault> write_faults_;
  std::vector<std::uint8_t> copy_;  // the corrupted copy of a packet's bytes
};

}  // namespace emo::cosim
