// Per-agent health counters from agent_status_t. The counters are cumulative
// per process, so the latest status of each process is what counts; a process
// restarted by the launcher (new pid) starts from zero, so the totals of an
// agent are summed over its processes.
#pragma once

#include <cstdint>
#include <map>
#include <utility>

#include "swarmmsg/agent_status_t.hpp"

namespace swarm::logio {

struct AgentCounters {
  int64_t ticks = 0;
  int64_t deadline_misses = 0;
  int64_t msgs_received = 0;
  int64_t msgs_sent = 0;
  int64_t msgs_rejected = 0;
  int64_t msgs_lost = 0;
  int64_t msgs_late = 0;
  int64_t msgs_duplicate = 0;
  int64_t msgs_publish_failed = 0;
  int64_t deadlines_skipped = 0;
  int64_t barrier_timeouts = 0;
  AgentCounters& operator+=(const AgentCounters& o);
};

/// The counters of one agent_status_t.
AgentCounters countersOf(const swarmmsg::agent_status_t& m);

class StatusTotals {
 public:
  /// Records one status of process `pid` of agent `agent_id` at simulation
  /// time `utime` [us]; the one with the latest time (then the latest added) wins.
  void add(int agent_id, int32_t pid, int64_t utime, const AgentCounters& counters);
  /// Sum over the agent's processes (zeros for an agent never heard from).
  AgentCounters agent(int agent_id) const;
  /// Number of processes seen for the agent (> 1 means it was restarted).
  int processes(int agent_id) const;
  /// Sum over all agents.
  AgentCounters total() const;
  bool empty() const { return last_.empty(); }

 private:
  struct Last {
    int64_t utime = 0;
    AgentCounters counters;
  };
  std::map<std::pair<int, int32_t>, Last> last_;  // (agent, pid) -> latest
};

}  // namespace swarm::logio
