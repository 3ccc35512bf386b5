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

/// The counters AgentCounters holds: each an int64_t field named as in
/// agent_status_t. One list, so that adding a counter declares it, sums it
/// (operator+=) and reads it from the message (countersOf) at once.
#define SWARM_AGENT_COUNTERS(X) \
  X(ticks)                      \
  X(deadline_misses)            \
  X(msgs_received)              \
  X(msgs_sent)                  \
  X(msgs_rejected)              \
  X(msgs_lost)                  \
  X(msgs_late)                  \
  X(msgs_duplicate)             \
  X(msgs_publish_failed)        \
  X(deadlines_skipped)          \
  X(barrier_timeouts)

struct AgentCounters {
#define SWARM_AGENT_COUNTER_FIELD(name) int64_t name = 0;
  SWARM_AGENT_COUNTERS(SWARM_AGENT_COUNTER_FIELD)
#undef SWARM_AGENT_COUNTER_FIELD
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
