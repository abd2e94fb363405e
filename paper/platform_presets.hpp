// SPDX-License-Identifier: Apache-2.0
// The devices, links and platforms a run can choose (docs/design.md §4, §6), with the figures
// behind them.
#pragma once

#include <string>
#include <vector>

namespace emo::paper {

struct FmaxPoint {
  int replicas;
  double mhz;
};

struct DevicePreset {
  std::string name;
  std::string description;
  std::vector<FmaxPoint> fmax;  // paper Tables 7/8, measured points in ascending replicas
  int max_replicas;             // what fits the device (DSP elements, paper Table 6)
};

struct FmaxEstimate {
  double mhz;
  bool extrapolated;  // beyond the device's measured points or its capacity
};

// Fmax for `replicas`: the measured point, linear interpolation between measured points, and
// beyond the last one the last segment's slope (marked extrapolated), floored at 10 % of the
// single-replica figure.
FmaxEstimate fmax_for(const DevicePreset& device, int replicas);

struct LinkPreset {
  std::string name;
  std::string description;  // how the figures were chosen
  double bit_rate_bps;      // the rate payload and overhead bytes cross the wire at
  int max_payload_bytes;    // per packet (TLP, datagram)
  int overhead_bytes;       // per packet: headers, framing, CRC, inter-frame gap
  double latency_ns;        // one way, first bit in to last bit out, beyond serialization
};

struct PlatformPreset {
  std::string name;
  std::string description;
  std::string device;
  std::string link;
};

const std::vector<DevicePreset>& device_presets();
const std::vector<LinkPreset>& link_presets();
const std::vector<PlatformPreset>& platform_presets();

// Throw std::invalid_argument naming the unknown name and the known ones.
const DevicePreset& find_device(const std::string& name);
const LinkPreset& find_link(const std::string& name);
const PlatformPreset& find_platform(const std::string& name);

// Contributions per second a link carries when each contribution costs `bytes_per_contribution`
// on the wire before packet overhead (24 B in the paper).
double link_contribution_rate(const LinkPreset& link, double bytes_per_contribution);

}  // namespace emo::paper
