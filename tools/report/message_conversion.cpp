#include "message_conversion.hpp"

#include <algorithm>

namespace swarm::report {
namespace {

Eigen::Vector3d vec3(const double v[3]) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

RunDescription describeRun(const swarmmsg::run_info_t& m) {
  RunDescription d;
  d.scenario_name = m.scenario_name;
  d.scenario_path = m.scenario_path;
  d.world_path = m.world_path;
  d.dimension = m.dimension == 3 ? 3 : 2;
  const size_t n = std::min({static_cast<size_t>(std::max(m.num_agents, 0)), m.agent_id.size(), m.role.size(),
                             m.nominal.size(), m.body_radius_m.size()});
  for (size_t i = 0; i < n; ++i) {
    AgentInfo a;
    a.id = m.agent_id[i];
    a.role = m.role[i];
    if (m.nominal[i].size() == 3) a.nominal_r = Eigen::Vector3d(m.nominal[i][0], m.nominal[i][1], m.nominal[i][2]);
    if (d.dimension == 2) a.nominal_r.z() = 0.0;
    a.body_radius_m = m.body_radius_m[i];
    d.agents[a.id] = a;
  }
  for (const auto& e : m.edge)
    if (e.size() == 2) d.edges.emplace_back(e[0], e[1]);
  d.dt_control_s = m.dt_control_s;
  d.planned_duration_s = m.duration_s;
  d.tolerance_m = m.tolerance_m;
  d.altitude_m = m.altitude_m;
  d.lockstep = m.lockstep != 0;
  d.seed = m.seed;
  d.metrics_hold_s = metricsHoldOf(m);
  return d;
}

DroneSample droneSampleOf(const swarmmsg::drone_state_t& m) {
  DroneSample s;
  s.p_W = vec3(m.p_W);
  s.v_W = vec3(m.v_W);
  s.clearance_m = m.clearance_m;
  s.mode = m.mode;
  s.collided = m.collided != 0;
  return s;
}

PoseSample poseSampleOf(const swarmmsg::agent_pose_t& m) {
  PoseSample s;
  s.role = m.role;
  s.flags = m.flags;
  s.p_W = vec3(m.p_W);
  s.v_W = vec3(m.v_W);
  s.a_W = vec3(m.a_W);
  return s;
}

RangeSample rangeSampleOf(const swarmmsg::range_scan_t& m) {
  RangeSample s;
  const size_t n = std::min(m.status.size(), m.range_m.size());
  for (size_t i = 0; i < n; ++i) {
    if (m.status[i] != swarmmsg::range_scan_t::STATUS_HIT) continue;
    ++s.hits;
    if (!(m.range_m[i] >= s.min_range_m)) s.min_range_m = m.range_m[i];
  }
  return s;
}

SimCounters simCountersOf(const swarmmsg::sim_status_t& m) {
  SimCounters s;
  s.seen = true;
  s.tick = m.tick;
  s.physical_drones = m.physical_drones;
  s.drones_in_failsafe = m.drones_in_failsafe;
  s.realtime_factor = m.realtime_factor;
  s.tick_cost_mean_us = m.tick_cost_mean_us;
  s.tick_cost_max_us = m.tick_cost_max_us;
  s.commands_applied = m.commands_applied;
  s.commands_rejected = m.commands_rejected;
  s.barrier_timeouts = m.barrier_timeouts;
  s.commands_lost = m.commands_lost;
  s.commands_late = m.commands_late;
  s.commands_duplicate = m.commands_duplicate;
  s.msgs_rejected = m.msgs_rejected;
  s.msgs_sent = m.msgs_sent;
  s.msgs_publish_failed = m.msgs_publish_failed;
  return s;
}

}  // namespace swarm::report
