// SPDX-License-Identifier: Apache-2.0
#include "cosim/link.hpp"

#include <algorithm>
#include <vector>

namespace emo::cosim {

using sc_core::SC_PS;
using sc_core::sc_time;

namespace {
constexpr std::size_t MaxTrackedPackets = 1u << 16;
}  // namespace

Link::Link(sc_core::sc_module_name name, const paper::LinkPreset& preset)
    : sc_module(name),
      from_host("from_host"),
      to_fpga("to_fpga"),
      from_fpga("from_fpga"),
      to_host("to_host"),
      preset_(preset),
      latency_(preset.latency_ns * 1000.0, SC_PS),
      ps_per_byte_(8.0 * 1e12 / preset.bit_rate_bps) {
  from_host.register_b_transport(this, &Link::host_transport);
  from_host.register_transport_dbg(this, &Link::host_dbg);
  from_fpga.register_b_transport(this, &Link::fpga_transport);
}

sc_time Link::serialization(std::uint64_t bytes) const {
  const std::uint64_t packets = std::max<std::uint64_t>(
      1, (bytes + preset_.max_payload_bytes - 1) / preset_.max_payload_bytes);
  const double wire =
      static_cast<double>(bytes + packets * static_cast<std::uint64_t>(preset_.overhead_bytes));
  return sc_time(wire * ps_per_byte_, SC_PS);
}

Link::Activity Link::downstream_activity(const sc_time& t) {
  while (!down_packets_.empty() && down_packets_.front().arrival <= t) down_packets_.pop_front();
  Activity a;
  for (const Packet& p : down_packets_) {
    if (p.wire_start > t) break;
    a.in_flight_bytes += p.bytes;
    if (t < p.wire_end) a.busy = true;
  }
  return a;
}

void Link::carry(Direction& dir, tlm_utils::simple_initiator_socket<Link>& out,
                 tlm::tlm_generic_payload& trans, sc_time& delay) {
  const sc_time start = sc_core::sc_time_stamp() + delay;
  const std::uint64_t length = trans.get_data_length();
  const std::uint64_t max_payload = static_cast<std::uint64_t>(preset_.max_payload_bytes);
  sc_time completion = start;
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  // A read sends a request header and gets its data back in a completion.
  const std::uint64_t outbound = trans.is_write() ? length : 0;
  for (std::uint64_t offset = 0; offset < std::max<std::uint64_t>(outbound, 1);
       offset += max_payload) {
    const std::uint64_t chunk = trans.is_write() ? std::min(max_payload, length - offset) : length;
    const sc_time wire_start = std::max(start, dir.wire_free);
    const std::uint64_t wire_bytes =
        (trans.is_write() ? chunk : 0) + static_cast<std::uint64_t>(preset_.overhead_bytes);
    dir.wire_free = wire_start + sc_time(static_cast<double>(wire_bytes) * ps_per_byte_, SC_PS);
    dir.stats.busy += dir.wire_free - wire_start;
    dir.stats.wire_bytes += wire_bytes;
    dir.stats.payload_bytes += trans.is_write() ? chunk : 0;
    ++dir.stats.packets;
    const sc_time arrival = dir.wire_free + latency_;
    if (&dir == &down_) {
      down_packets_.push_back({wire_start, dir.wire_free, arrival, wire_bytes});
      // Keep what a waveform could still ask about: packets younger than a few latencies.
      while (down_packets_.size() > MaxTrackedPackets) down_packets_.pop_front();
    }

    tlm::tlm_generic_payload packet;
    packet.set_command(trans.get_command());
    packet.set_address(trans.get_address() + offset);
    packet.set_data_ptr(trans.get_data_ptr() + offset);
    packet.set_data_length(static_cast<unsigned int>(chunk));
    packet.set_streaming_width(static_cast<unsigned int>(chunk));
    packet.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    const sc_time now = sc_core::sc_time_stamp();
    sc_time annotated = arrival > now ? arrival - now : sc_core::SC_ZERO_TIME;
    out->b_transport(packet, annotated);
    // If the far side held the packet back (flow control: the call returned later in
    // simulated time), the wire could not go on before it took the packet.
    if (sc_core::sc_time_stamp() > now)
      dir.wire_free = std::max(dir.wire_free, sc_core::sc_time_stamp());
    const sc_time delivered = sc_core::sc_time_stamp() + annotated;
    dir.stats.last_arrival = std::max(dir.stats.last_arrival, delivered);
    completion = trans.is_write() ? dir.wire_free
                                  : delivered + latency_ +
                                        sc_time(static_cast<double>(length) * ps_per_byte_, SC_PS);
    if (packet.get_response_status() != tlm::TLM_OK_RESPONSE) {
      trans.set_response_status(packet.get_response_status());
      break;
    }
  }
  const sc_time now = sc_core::sc_time_stamp();
  delay = completion > now ? completion - now : sc_core::SC_ZERO_TIME;
}

void Link::host_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
  carry(down_, to_fpga, trans, delay);
}

void Link::fpga_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
  carry(up_, to_host, trans, delay);
}

unsigned int Link::host_dbg(tlm::tlm_generic_payload& trans) {
  return to_fpga->transport_dbg(trans);
}

}  // namespace emo::cosim
