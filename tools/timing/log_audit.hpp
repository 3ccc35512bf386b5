// "Nothing lost": compares, per publisher, the messages the stock lcm-logger
// wrote with the number the process itself reports having published
// (agent_status_t.msgs_sent of each agent process's last status,
// sim_status_t.msgs_sent of the simulator's last, both counting every publish
// up to and including that status), and adds the kernel's count of datagrams
// dropped for a full receive buffer. A process that did not end cleanly (no
// final status) has a count that is only a lower bound: it is flagged, not
// compared.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "run_log.hpp"
#include "udp_counters.hpp"

namespace swarm::timing {

struct PublisherAudit {
  std::string name;          // "sim", "agent 12"
  int64_t reported = 0;      // messages it says it published
  int64_t logged = 0;        // messages of it in the log
  int64_t publish_failed = 0;  // publishes it says LCM refused (never sent, so never logged)
  int64_t seq_gaps = 0;      // holes in its sequences seen in the log (never logged)
  int64_t seq_late = 0;      // logged after a later one of the same sequence (not missing)
  int64_t seq_duplicate = 0; // logged twice
  bool exact = false;        // every process of it reported its final count
  int64_t missing() const { return exact ? reported - logged : 0; }
};

struct LogAudit {
  std::vector<PublisherAudit> publishers;
  int64_t reported = 0, logged = 0, missing = 0, publish_failed = 0, seq_gaps = 0, seq_late = 0, seq_duplicate = 0;
  int inexact_publishers = 0;  // processes that died or were killed: not compared
  UdpCounters kernel;          // UDP counter differences over the run (this namespace)
  /// True when every exact publisher is complete in the log, no publish
  /// failed, no sequence has a hole and the kernel dropped nothing.
  bool complete() const {
    return missing == 0 && publish_failed == 0 && seq_gaps == 0 &&
           (!kernel.valid || (kernel.rcvbuf_errors == 0 && kernel.in_errors == 0));
  }
};

/// `agent_ids`: every agent of the scenario (an agent never heard from is a
/// publisher with nothing reported: inexact).
LogAudit auditLog(const RunLog& log, const std::vector<int>& agent_ids, const UdpCounters& kernel_delta);

}  // namespace swarm::timing
