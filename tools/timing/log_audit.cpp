#include "log_audit.hpp"

namespace swarm::timing {

LogAudit auditLog(const RunLog& log, const std::vector<int>& agent_ids, const UdpCounters& kernel_delta) {
  LogAudit a;
  a.kernel = kernel_delta;
  auto add = [&](PublisherAudit p) {
    if (p.exact) {
      a.reported += p.reported;
      a.logged += p.logged;
      a.missing += p.missing();
    } else {
      ++a.inexact_publishers;
    }
    a.publish_failed += p.publish_failed;
    a.seq_gaps += p.seq_gaps;
    a.seq_late += p.seq_late;
    a.seq_duplicate += p.seq_duplicate;
    a.publishers.push_back(std::move(p));
  };

  PublisherAudit sim{"sim"};
  sim.logged = log.sim.logged;
  sim.seq_gaps = log.sim.seq_gaps;
  sim.seq_late = log.sim.seq_late;
  sim.seq_duplicate = log.sim.seq_duplicate;
  if (log.sim_last) {
    sim.reported = log.sim_last->msgs_sent;
    sim.publish_failed = log.sim_last->msgs_publish_failed;
    // The simulator's very last message is its final status (sim_node.cpp):
    // without the end-of-run tick the status seen last is not the final one.
    sim.exact = log.running_ticks > 0 && log.sim_last->tick >= log.running_ticks;
  }
  add(sim);

  for (int id : agent_ids) {
    PublisherAudit p{"agent " + std::to_string(id)};
    auto it = log.agent_publishers.find(id);
    if (it != log.agent_publishers.end()) {
      p.logged = it->second.logged;
      p.seq_gaps = it->second.seq_gaps;
      p.seq_late = it->second.seq_late;
      p.seq_duplicate = it->second.seq_duplicate;
    }
    bool any = false, all_done = true;
    for (auto pit = log.agents.lower_bound({id, INT32_MIN}); pit != log.agents.end() && pit->first.first == id; ++pit) {
      any = true;
      all_done &= pit->second.done();
      if (pit->second.last) {
        p.reported += pit->second.last->msgs_sent;
        p.publish_failed += pit->second.last->msgs_publish_failed;
      }
    }
    p.exact = any && all_done;
    add(p);
  }
  return a;
}

}  // namespace swarm::timing
