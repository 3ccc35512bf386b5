#include "recorder_barrier.hpp"

#include <algorithm>

namespace swarm::sim {

void RecorderBarrier::onAck(const swarmmsg::recorder_ack_t& m) {
  heard_ = true;
  sim_tick_ = std::max(sim_tick_, m.sim_tick);
  const size_t n = std::min(m.agent_id.size(), m.answered_tick.size());
  for (size_t i = 0; i < n; ++i) {
    int64_t& newest = answered_[m.agent_id[i]];
    newest = std::max(newest, m.answered_tick[i]);
  }
  misses_ = 0;
}

bool RecorderBarrier::holds(int64_t k, const simulation::SimCore& core) const {
  if (!live_) return true;
  if (sim_tick_ < k) return false;
  for (const auto& [id, a] : core.agents()) {
    if (a.cmd_tick < k) continue;  // not answered here either (timed out or lost)
    const auto it = answered_.find(id);
    if (it == answered_.end() || it->second < k) return false;
  }
  return true;
}

bool RecorderBarrier::timedOut() {
  ++timeouts_;
  if (++misses_ < dead_after_) return false;
  live_ = false;
  return true;
}

}  // namespace swarm::sim
