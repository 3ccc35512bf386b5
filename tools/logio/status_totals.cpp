#include "status_totals.hpp"

namespace swarm::logio {

AgentCounters& AgentCounters::operator+=(const AgentCounters& o) {
  ticks += o.ticks;
  deadline_misses += o.deadline_misses;
  msgs_received += o.msgs_received;
  msgs_sent += o.msgs_sent;
  msgs_rejected += o.msgs_rejected;
  msgs_lost += o.msgs_lost;
  msgs_late += o.msgs_late;
  msgs_duplicate += o.msgs_duplicate;
  msgs_publish_failed += o.msgs_publish_failed;
  deadlines_skipped += o.deadlines_skipped;
  barrier_timeouts += o.barrier_timeouts;
  return *this;
}

AgentCounters countersOf(const swarmmsg::agent_status_t& m) {
  AgentCounters c;
  c.ticks = m.ticks;
  c.deadline_misses = m.deadline_misses;
  c.msgs_received = m.msgs_received;
  c.msgs_sent = m.msgs_sent;
  c.msgs_rejected = m.msgs_rejected;
  c.msgs_lost = m.msgs_lost;
  c.msgs_late = m.msgs_late;
  c.msgs_duplicate = m.msgs_duplicate;
  c.msgs_publish_failed = m.msgs_publish_failed;
  c.deadlines_skipped = m.deadlines_skipped;
  c.barrier_timeouts = m.barrier_timeouts;
  return c;
}

void StatusTotals::add(int agent_id, int32_t pid, int64_t utime, const AgentCounters& counters) {
  const auto key = std::make_pair(agent_id, pid);
  auto it = last_.find(key);
  if (it == last_.end())
    last_.emplace(key, Last{utime, counters});
  else if (utime >= it->second.utime)
    it->second = Last{utime, counters};
}

AgentCounters StatusTotals::agent(int agent_id) const {
  AgentCounters sum;
  for (auto it = last_.lower_bound({agent_id, INT32_MIN}); it != last_.end() && it->first.first == agent_id; ++it)
    sum += it->second.counters;
  return sum;
}

int StatusTotals::processes(int agent_id) const {
  int n = 0;
  for (auto it = last_.lower_bound({agent_id, INT32_MIN}); it != last_.end() && it->first.first == agent_id; ++it) ++n;
  return n;
}

AgentCounters StatusTotals::total() const {
  AgentCounters sum;
  for (const auto& [key, last] : last_) sum += last.counters;
  return sum;
}

}  // namespace swarm::logio
