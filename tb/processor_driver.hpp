// A cycle-level handle on a Verilated emo_processor, chosen by replica count at run time.
//
// Each cycle: present the inputs (a beat or none, out_ready, en), settle(), read in_ready /
// out_valid / the output beat to decide the handshakes, then tick() for the rising edge. A
// handshake seen high before tick() happens at that edge.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "beat.hpp"

namespace emo::tb {

struct ResultSlot {
  bool valid = false;
  std::uint16_t tag = 0;
  std::uint32_t es = 0;
};

struct ResultBeat {
  std::array<ResultSlot, MaxReplicas> slots;
};

struct ProcessorObservation {
  bool stall = false;        // the replicas held this cycle: FIFO-out full
  unsigned in_level = 0;     // beats in FIFO-in
  unsigned out_level = 0;    // beats in FIFO-out
  unsigned phase = 0;        // the lane the replicas take next
};

class ProcessorDriver {
 public:
  virtual ~ProcessorDriver() = default;
  virtual int replicas() const = 0;
  virtual void present(const Beat* beat) = 0;   // nullptr: in_valid low
  virtual void set_out_ready(bool ready) = 0;
  virtual void set_enable(bool enable) = 0;
  virtual void settle() = 0;                    // evaluate combinational outputs
  virtual bool in_ready() const = 0;
  virtual bool out_valid() const = 0;
  virtual void read_results(ResultBeat& beat) const = 0;
  virtual ProcessorObservation observe() const = 0;
  virtual void tick() = 0;                      // one rising edge, clock low again after
};

// The replica counts this build has models for (CMake's EMO_PROCESSOR_REPLICAS).
const std::vector<int>& built_replica_counts();

// A processor with `replicas` replicas, out of reset. Throws std::invalid_argument naming the
// built counts when there is no model for it.
std::unique_ptr<ProcessorDriver> make_processor(int replicas);

}  // namespace emo::tb
