// SPDX-License-Identifier: Apache-2.0
// The CC's memory as the FPGA sees it across the link: where the result engine writes result
// records. Remembers when the last byte arrived, which ends an attention cycle's t_e.
#pragma once

#include <tlm_utils/simple_target_socket.h>
#include <cstdint>
#include <systemc>
#include <tlm>
#include <vector>

namespace emo::cosim {

class HostMemory : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<HostMemory> port;

  HostMemory(sc_core::sc_module_name name, std::uint64_t base);

  // Prepares `bytes` bytes at the base for the next results and forgets earlier arrivals.
  void expect(std::size_t bytes);
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::uint64_t bytes_written() const { return written_; }
  const sc_core::sc_time& last_arrival() const { return last_arrival_; }
  std::uint64_t base() const { return base_; }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);

  std::uint64_t base_;
  std::vector<std::uint8_t> bytes_;
  std::uint64_t written_ = 0;
  sc_core::sc_time last_arrival_ = sc_core::SC_ZERO_TIME;
};

}  // namespace emo::cosim
