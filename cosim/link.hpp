// SPDX-License-Identifier: Apache-2.0
// A full-duplex serial link (PCIe or Ethernet) as a TLM-2.0 loosely-timed model.
//
// Timing comes from the preset: a write is cut into packets of at most max_payload bytes; each
// packet occupies its direction's wire for (payload + overhead) x 8 / bit_rate and arrives
// `latency` after it left the wire. Packets are forwarded one by one, each annotated with its
// own arrival time, so the far side sees data arrive at the link's rate. A write returns when
// its last packet has left the wire (writes are posted); a read returns when its completion has
// come back. If the far side cannot take a packet yet (flow control), the wire waits.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <deque>
#include <systemc>
#include <tlm>

#include "paper/platform_presets.hpp"

namespace emo::cosim {

struct LinkDirectionStats {
  std::uint64_t payload_bytes = 0;
  std::uint64_t wire_bytes = 0;
  std::uint64_t packets = 0;
  sc_core::sc_time busy = sc_core::SC_ZERO_TIME;  // time the wire carried bits
  sc_core::sc_time last_arrival = sc_core::SC_ZERO_TIME;
};

class Link : public sc_core::sc_module {
 public:
  // Host -> FPGA: the CC's accesses in, forwarded to the FPGA's interconnect.
  tlm_utils::simple_target_socket<Link> from_host;
  tlm_utils::simple_initiator_socket<Link> to_fpga;
  // FPGA -> host: the result engine's writes in, forwarded to host memory.
  tlm_utils::simple_target_socket<Link> from_fpga;
  tlm_utils::simple_initiator_socket<Link> to_host;

  Link(sc_core::sc_module_name name, const paper::LinkPreset& preset);

  const paper::LinkPreset& preset() const { return preset_; }
  const LinkDirectionStats& downstream() const { return down_.stats; }  // host -> FPGA
  const LinkDirectionStats& upstream() const { return up_.stats; }      // FPGA -> host
  sc_core::sc_time latency() const { return latency_; }
  // Wire time of `bytes` of payload in one direction, packet overhead included.
  sc_core::sc_time serialization(std::uint64_t bytes) const;

  // What a waveform shows of the downstream direction at time t (t never decreasing).
  struct Activity {
    bool busy = false;
    std::uint64_t in_flight_bytes = 0;  // on the wire or travelling, not yet arrived
  };
  Activity downstream_activity(const sc_core::sc_time& t);

 private:
  struct Direction {
    sc_core::sc_time wire_free = sc_core::SC_ZERO_TIME;
    LinkDirectionStats stats;
  };
  struct Packet {
    sc_core::sc_time wire_start, wire_end, arrival;
    std::uint64_t bytes;
  };

  void host_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  void fpga_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned int host_dbg(tlm::tlm_generic_payload& trans);
  void carry(Direction& dir, tlm_utils::simple_initiator_socket<Link>& out,
             tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);

  paper::LinkPreset preset_;
  sc_core::sc_time latency_;
  double ps_per_byte_;
  Direction down_, up_;
  std::deque<Packet> down_packets_;  // recent downstream packets, for downstream_activity()
};

}  // namespace emo::cosim
