#include "status_totals.hpp"

namespace swarm::logio {

AgentCounters& AgentCounters::operator+=(const AgentCounters& o) {
#define SWARM_ADD_COUNTER(name) name += o.name;
  SWARM_AGENT_COUNTERS(SWARM_ADD_COUNTER)
#undef SWARM_ADD_COUNTER
  return *this;
}

AgentCounters countersOf(const swarmmsg::agent_status_t& m) {
  AgentCounters c;
#define SWARM_READ_COUNTER(name) c.name = m.name;
  SWARM_AGENT_COUNTERS(SWARM_READ_COUNTER)
#undef SWARM_READ_COUNTER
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
