// SPDX-License-Identifier: Apache-2.0
#include "paper/platform_presets.hpp"

#include <algorithm>
#include <stdexcept>

namespace emo::paper {

FmaxEstimate fmax_for(const DevicePreset& device, int replicas) {
  const auto& p = device.fmax;
  if (replicas <= p.front().replicas) return {p.front().mhz, replicas < p.front().replicas};
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (replicas <= p[i].replicas) {
      const double t = static_cast<double>(replicas - p[i - 1].replicas) /
                       static_cast<double>(p[i].replicas - p[i - 1].replicas);
      return {p[i - 1].mhz + t * (p[i].mhz - p[i - 1].mhz), replicas > device.max_replicas};
    }
  }
  const auto& a = p[p.size() - 2];
  const auto& b = p.back();
  const double slope = (b.mhz - a.mhz) / static_cast<double>(b.replicas - a.replicas);
  const double mhz = b.mhz + slope * static_cast<double>(replicas - b.replicas);
  return {std::max(mhz, 0.1 * p.front().mhz), true};
}

const std::vector<DevicePreset>& device_presets() {
  static const std::vector<DevicePreset> devices = {
      {"stratix3",
       "Altera Stratix III, paper Table 7 (384 DSP elements, 51 per operator)",
       {{1, 265.67}, {4, 253.42}, {7, 209.64}},
       7},
      {"stratix4",
       "Altera Stratix IV, paper Table 8 (1288 DSP elements, 51 per operator)",
       {{1, 311.53}, {4, 269.54}, {8, 230.47}},
       8},
  };
  return devices;
}

const std::vector<LinkPreset>& link_presets() {
  // PCIe TLP overhead for the realistic presets: 12 B 3-DW header, 2 B sequence number, 4 B LCRC,
  // 2 B framing (STP/END), and 4 B for the share of ACK and flow-control DLLPs: 24 B per 256 B
  // payload, 91.4 % efficient (docs/design.md §6: "about 92 %").
  constexpr int TlpPayload = 256;
  constexpr int TlpOverhead = 24;
  constexpr double PcieLatencyNs = 1000.0;  // root complex to endpoint, posted write, typical
  static const std::vector<LinkPreset> links = {
      {"pcie-paper",
       "the paper's PCIe figure: 40 Gb/s taken as payload rate (Table 9: 40e9 / 192 b = 208 M "
       "contributions/s); 256 B packets with no further overhead",
       40e9, TlpPayload, 0, PcieLatencyNs},
      {"ethernet-10g",
       "10 Gb/s Ethernet, UDP datagrams of 216 B (9 contributions) paying 66 B each: 8 preamble, "
       "14 Ethernet header, 20 IPv4, 8 UDP, 4 FCS, 12 inter-frame gap (docs/design.md §6: 39.9 "
       "M/s)",
       10e9, 216, 66, 5000.0},
      {"ethernet-10g-jumbo",
       "10 Gb/s Ethernet with jumbo frames: a 9000 B MTU leaves 8972 B of UDP payload per "
       "datagram, paying "
       "the same 66 B (docs/design.md §6: the compact stream makes the per-datagram overhead "
       "matter)",
       10e9, 8972, 66, 5000.0},
      {"pcie-gen2-x8", "PCIe 2.0 x8: 8 lanes x 5 GT/s x 8b/10b = 32 Gb/s, 256 B TLPs + 24 B",
       8 * 5e9 * 8.0 / 10.0, TlpPayload, TlpOverhead, PcieLatencyNs},
      {"pcie-gen3-x8", "PCIe 3.0 x8: 8 lanes x 8 GT/s x 128b/130b = 63 Gb/s, 256 B TLPs + 24 B",
       8 * 8e9 * 128.0 / 130.0, TlpPayload, TlpOverhead, PcieLatencyNs},
      {"pcie-gen4-x16",
       "PCIe 4.0 x16: 16 lanes x 16 GT/s x 128b/130b = 252 Gb/s, 256 B TLPs + 24 B",
       16 * 16e9 * 128.0 / 130.0, TlpPayload, TlpOverhead, PcieLatencyNs},
  };
  return links;
}

const std::vector<PlatformPreset>& platform_presets() {
  static const std::vector<PlatformPreset> platforms = {
      {"stratix4-pcie", "the paper's Stratix IV over PCIe (208 MOPS)", "stratix4", "pcie-paper"},
      {"stratix3-ethernet", "the paper's Stratix III over 10 Gb/s Ethernet (40 MOPS)", "stratix3",
       "ethernet-10g"},
      {"stratix4-ethernet", "Stratix IV over 10 Gb/s Ethernet", "stratix4", "ethernet-10g"},
      {"stratix3-ethernet-jumbo", "Stratix III over 10 Gb/s Ethernet with 9000 B jumbo frames",
       "stratix3", "ethernet-10g-jumbo"},
      {"stratix3-pcie", "Stratix III over the paper's PCIe figure", "stratix3", "pcie-paper"},
      {"stratix4-pcie-gen2-x8", "Stratix IV GX over PCIe 2.0 x8 (its hard IP's widest)", "stratix4",
       "pcie-gen2-x8"},
      {"stratix4-pcie-gen3-x8", "what-if: the Stratix IV operators behind PCIe 3.0 x8", "stratix4",
       "pcie-gen3-x8"},
      {"stratix4-pcie-gen4-x16", "what-if: the Stratix IV operators behind PCIe 4.0 x16",
       "stratix4", "pcie-gen4-x16"},
  };
  return platforms;
}

namespace {
template <class T>
const T& find_named(const std::vector<T>& all, const std::string& name, const char* what) {
  for (const auto& p : all) {
    if (p.name == name) return p;
  }
  std::string known;
  for (const auto& p : all) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("unknown " + std::string(what) + " '" + name + "' (known: " + known +
                              ")");
}
}  // namespace

const DevicePreset& find_device(const std::string& name) {
  return find_named(device_presets(), name, "device");
}
const LinkPreset& find_link(const std::string& name) {
  return find_named(link_presets(), name, "link");
}
const PlatformPreset& find_platform(const std::string& name) {
  return find_named(platform_presets(), name, "platform");
}

double link_contribution_rate(const LinkPreset& link, double bytes_per_contribution) {
  const double efficiency = static_cast<double>(link.max_payload_bytes) /
                            static_cast<double>(link.max_payload_bytes + link.overhead_bytes);
  return link.bit_rate_bps * efficiency / (8.0 * bytes_per_contribution);
}

}  // namespace emo::paper
