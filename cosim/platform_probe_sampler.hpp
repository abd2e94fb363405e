// SPDX-License-Identifier: Apache-2.0
// The platform's side of the processor's waveform dump: its components read into the probe words
// (cosim/platform_probe.hpp) at each sample the dump takes.
#pragma once

#include <systemc>

#include "cosim/platform_probe.hpp"

namespace emo::cosim {

class Link;
class HostCc;
class StreamEngine;
class ResultEngine;
class Mailbox;
class SysRegs;

// Reads the platform's components into the probe words at a time of the processor's clock
// (times never decreasing, as the link's activity needs).
class PlatformProbeSampler {
 public:
  PlatformProbeSampler(Link& link, const HostCc& host, const StreamEngine& stream,
                       const ResultEngine& results, const Mailbox& command_mailbox,
                       const Mailbox& response_mailbox, const SysRegs& sys)
      : link_(link),
        host_(host),
        stream_(stream),
        results_(results),
        command_mailbox_(command_mailbox),
        response_mailbox_(response_mailbox),
        sys_(sys) {}

  verilated::ProbeVector operator()(const sc_core::sc_time& t) const;

 private:
  Link& link_;
  const HostCc& host_;
  const StreamEngine& stream_;
  const ResultEngine& results_;
  const Mailbox& command_mailbox_;
  const Mailbox& response_mailbox_;
  const SysRegs& sys_;
};

}  // namespace emo::cosim
