#include "sim_status.hpp"

#include "bridge/conversions.hpp"

namespace swarm::sim {

swarmmsg::sim_status_t simStatus(const simulation::SimCore& core, int64_t k, double t_s, const SimFigures& f) {
  swarmmsg::sim_status_t s{};
  s.utime = bridge::toUtime(t_s);
  s.wall_utime = f.wall_utime;
  s.tick = k;
  s.physical_drones = core.fleet().size();
  s.drones_in_failsafe = core.fleet().dronesInFailsafe();
  s.realtime_factor = f.wall_s > 0 ? static_cast<float>(t_s / f.wall_s) : 0.f;
  s.tick_cost_mean_us = static_cast<float>(f.tick_cost_us.mean());
  s.tick_cost_max_us = static_cast<float>(f.tick_cost_us.max());
  s.commands_applied = core.commandsApplied();
  s.commands_rejected = core.commandsRejected();
  s.barrier_timeouts = core.barrierTimeouts();
  const SequenceCounts cmds = core.commandCounts();
  s.commands_lost = cmds.lost;
  s.commands_late = cmds.late;
  s.commands_duplicate = cmds.duplicate;
  s.msgs_rejected = f.bus.rejectedTotal();
  s.msgs_sent = f.bus.sent + 1;  // this status message included
  s.msgs_publish_failed = f.bus.publish_failed;
  s.tick_cost_p99_us = static_cast<float>(f.tick_cost_us.percentile(0.99));
  s.tick_late_p50_us = static_cast<float>(f.clock.tickLateUs().percentile(0.5));
  s.tick_late_p99_us = static_cast<float>(f.clock.tickLateUs().percentile(0.99));
  s.tick_late_max_us = static_cast<float>(f.clock.tickLateUs().max());
  s.ticks_overrun = f.clock.ticksOverrun();
  const Histogram& lat = f.latency.latency_us();
  s.cmd_latency_p50_us = static_cast<float>(lat.percentile(0.5));
  s.cmd_latency_p99_us = static_cast<float>(lat.percentile(0.99));
  s.cmd_latency_max_us = static_cast<float>(lat.max());
  s.cmd_latency_samples = lat.count();
  s.realtime = f.realtime;
  return s;
}

}  // namespace swarm::sim
