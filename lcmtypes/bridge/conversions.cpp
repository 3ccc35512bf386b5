#include "bridge/conversions.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::bridge {
namespace {

// The core enums are cast to and from the LCM constants below: tie their values.
template <typename E>
constexpr int value(E e) { return static_cast<int>(e); }
using simulation::CommandMode;
using simulation::DroneMode;
using Kind = simulation::FleetEvent::Kind;
using swarmmsg::command_t;
using swarmmsg::drone_state_t;
using swarmmsg::range_scan_t;
using swarmmsg::sim_event_t;
static_assert(value(DroneMode::Grounded) == drone_state_t::MODE_GROUNDED);
static_assert(value(DroneMode::Flying) == drone_state_t::MODE_FLYING);
static_assert(value(DroneMode::FailsafeHover) == drone_state_t::MODE_FAILSAFE_HOVER);
static_assert(value(DroneMode::FailsafeLand) == drone_state_t::MODE_FAILSAFE_LAND);
static_assert(value(DroneMode::Landed) == drone_state_t::MODE_LANDED);
static_assert(value(CommandMode::Fly) == command_t::MODE_FLY);
static_assert(value(CommandMode::Land) == command_t::MODE_LAND);
static_assert(value(CommandMode::Idle) == command_t::MODE_IDLE);
static_assert(value(Kind::CollisionObstacle) == sim_event_t::KIND_COLLISION_OBSTACLE);
static_assert(value(Kind::CollisionDrone) == sim_event_t::KIND_COLLISION_DRONE);
static_assert(value(Kind::FailsafeHover) == sim_event_t::KIND_FAILSAFE_HOVER);
static_assert(value(Kind::FailsafeLand) == sim_event_t::KIND_FAILSAFE_LAND);
static_assert(value(Kind::CommandResumed) == sim_event_t::KIND_COMMAND_RESUMED);
static_assert(world::beam_status::kNoReturn == range_scan_t::STATUS_NO_RETURN);
static_assert(world::beam_status::kHit == range_scan_t::STATUS_HIT);
static_assert(world::beam_status::kDropout == range_scan_t::STATUS_DROPOUT);
// run_info_t.role holds agent_pose_t.ROLE_* too.
using swarmmsg::agent_pose_t;
static_assert(value(scenario::Role::Pilot) == agent_pose_t::ROLE_PILOT);
static_assert(value(scenario::Role::Virtual) == agent_pose_t::ROLE_VIRTUAL);
static_assert(value(scenario::Role::Leader) == agent_pose_t::ROLE_LEADER);
static_assert(value(scenario::Role::Follower) == agent_pose_t::ROLE_FOLLOWER);
static_assert(autonomy::kPoseAirborne == agent_pose_t::FLAG_AIRBORNE);
static_assert(autonomy::kPoseAvoiding == agent_pose_t::FLAG_AVOIDING);
static_assert(autonomy::kPoseDegraded == agent_pose_t::FLAG_DEGRADED);
static_assert(autonomy::kPoseReconfiguring == agent_pose_t::FLAG_RECONFIGURING);

Eigen::Vector3d vec(const double (&a)[3]) { return Eigen::Vector3d(a[0], a[1], a[2]); }
void put(double (&a)[3], const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}
// LCM arrays are row-major: a[row][col].
Eigen::Matrix3d mat(const double (&a)[3][3]) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = a[r][c];
  return M;
}
void put(double (&a)[3][3], const Eigen::Matrix3d& M) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r][c] = M(r, c);
}

// The stamp every sequenced message (pose, affine) carries the same way in
// its core struct and on the wire.
template <typename To, typename From>
void copyStamp(To& to, const From& from) {
  to.utime = from.utime;
  to.tick = from.tick;
  to.seq = from.seq;
}

}  // namespace

void toSenseMsg(const simulation::DroneSense& d, swarmmsg::drone_sense_t& out) {
  const int64_t utime = toUtime(d.t_s);
  out.utime = utime;
  out.tick = d.tick;
  out.drone_id = d.drone_id;
  swarmmsg::drone_state_t& m = out.state;
  m = swarmmsg::drone_state_t{};
  m.utime = utime;
  m.tick = d.tick;
  m.drone_id = d.drone_id;
  for (int i = 0; i < 3; ++i) {
    m.p_W[i] = d.p_W[i];
    m.v_W[i] = d.v_W[i];
    m.a_W[i] = d.a_W[i];
    m.omega_B[i] = d.omega_B[i];
  }
  for (int i = 0; i < 4; ++i) m.q_WB[i] = d.q_WB[static_cast<size_t>(i)];
  for (int i = 0; i < 4; ++i) m.motor_rad_s[i] = d.motor_rad_s[static_cast<size_t>(i)];
  m.clearance_m = d.clearance_m;
  m.mode = static_cast<int8_t>(d.mode);
  m.collided = d.collided ? 1 : 0;
  m.last_cmd_seq = d.last_cmd_seq;
  m.last_cmd_tick = d.last_cmd_tick;

  swarmmsg::range_scan_t& r = out.scan;
  const std::vector<world::BeamReading>& beams = d.beams;
  r.utime = utime;
  r.tick = d.tick;
  r.drone_id = d.drone_id;
  for (int i = 0; i < 3; ++i) r.origin_W[i] = d.origin_W[i];
  r.max_range_m = d.max_range_m;
  r.num_beams = static_cast<int16_t>(beams.size());
  r.dir_W.resize(beams.size());
  r.range_m.resize(beams.size());
  r.status.resize(beams.size());
  r.hit_W.resize(beams.size());
  for (size_t b = 0; b < beams.size(); ++b) {
    r.dir_W[b] = {beams[b].dir_W.x(), beams[b].dir_W.y(), beams[b].dir_W.z()};
    r.range_m[b] = beams[b].range_m;
    r.status[b] = static_cast<int8_t>(beams[b].status);
    r.hit_W[b] = {beams[b].hit_W.x(), beams[b].hit_W.y(), beams[b].hit_W.z()};
  }
  r.detect_range_m = d.detect_range_m;
  r.num_nearby = static_cast<int16_t>(d.nearby.size());
  r.nearby_id.resize(d.nearby.size());
  r.nearby_p_W.resize(d.nearby.size());
  r.nearby_v_W.resize(d.nearby.size());
  for (size_t j = 0; j < d.nearby.size(); ++j) {
    const simulation::NearbySense& n = d.nearby[j];
    r.nearby_id[j] = n.id;
    r.nearby_p_W[j] = {n.p_W.x(), n.p_W.y(), n.p_W.z()};
    r.nearby_v_W[j] = {n.v_W.x(), n.v_W.y(), n.v_W.z()};
  }
}

simulation::Command fromCommandMsg(const swarmmsg::command_t& m) {
  simulation::Command c;
  c.seq = m.seq;
  c.tick = m.tick;
  c.mode = m.mode;
  c.setpoint.thrust_N = m.thrust_N;
  // No normalisation here: a non-unit quaternion must reach the vehicle's check.
  c.setpoint.q_sp_WB = Eigen::Quaterniond(m.q_sp_WB[0], m.q_sp_WB[1], m.q_sp_WB[2], m.q_sp_WB[3]);
  c.setpoint.yaw_rate_sp_rad_s = m.yaw_rate_sp;
  c.a_des_W = Eigen::Vector3d(m.a_des_W[0], m.a_des_W[1], m.a_des_W[2]);
  c.v_des_W = Eigen::Vector3d(m.v_des_W[0], m.v_des_W[1], m.v_des_W[2]);
  return c;
}

swarmmsg::sim_event_t toEventMsg(const simulation::FleetEvent& e, int64_t tick, double t_s) {
  swarmmsg::sim_event_t m{};
  m.utime = toUtime(t_s);
  m.tick = tick;
  m.kind = static_cast<int8_t>(e.kind);
  m.drone_id = e.drone_id;
  m.other_id = e.other_id;
  for (int i = 0; i < 3; ++i) m.p_W[i] = e.p_W[i];
  m.value = e.value;
  m.detail = e.detail;
  return m;
}

swarmmsg::sim_tick_t toTickMsg(int64_t tick, double t_s, int64_t wall_utime, double dt_control_s, bool lockstep,
                               bool running) {
  swarmmsg::sim_tick_t m{};
  m.utime = toUtime(t_s);
  m.tick = tick;
  m.wall_utime = wall_utime;
  m.dt_control_us = static_cast<int32_t>(std::lround(dt_control_s * 1e6));
  m.lockstep = lockstep ? 1 : 0;
  m.running = running ? 1 : 0;
  return m;
}

swarmmsg::sim_event_t toAgentLostEvent(const simulation::SimCore::LostAgent& a, int64_t tick, double t_s,
                                       double lockstep_timeout_s) {
  swarmmsg::sim_event_t m{};
  m.utime = toUtime(t_s);
  m.tick = tick;
  m.kind = swarmmsg::sim_event_t::KIND_AGENT_LOST;
  m.drone_id = a.id;
  m.value = a.misses * lockstep_timeout_s;
  m.detail = std::string(a.physical ? "no command" : "no pose") + " for " + std::to_string(a.misses) +
             " ticks: no longer waiting for it";
  return m;
}

swarmmsg::sim_event_t toAgentRejoinedEvent(int id, int64_t tick, double t_s) {
  simulation::FleetEvent e{simulation::FleetEvent::Kind::CommandResumed, id};
  e.detail = "agent rejoined the lockstep barrier";
  swarmmsg::sim_event_t m = toEventMsg(e, tick, t_s);
  m.kind = swarmmsg::sim_event_t::KIND_AGENT_REJOINED;
  return m;
}

swarmmsg::sim_event_t toRunEndEvent(int64_t tick, double t_s, bool interrupted) {
  swarmmsg::sim_event_t m{};
  m.utime = toUtime(t_s);
  m.tick = tick;
  m.kind = swarmmsg::sim_event_t::KIND_RUN_END;
  m.detail = interrupted ? "stopped by signal" : "duration reached";
  return m;
}

bool fromSenseMsg(const swarmmsg::drone_sense_t& m, simulation::DroneSense& out) {
  const swarmmsg::drone_state_t& st = m.state;
  const swarmmsg::range_scan_t& sc = m.scan;
  if (st.drone_id != m.drone_id || sc.drone_id != m.drone_id || st.tick != m.tick || sc.tick != m.tick) return false;
  out.tick = m.tick;
  out.t_s = m.utime * 1e-6;
  out.drone_id = m.drone_id;
  out.p_W = vec(st.p_W);
  out.v_W = vec(st.v_W);
  out.a_W = vec(st.a_W);
  for (int i = 0; i < 4; ++i) out.q_WB[static_cast<size_t>(i)] = st.q_WB[i];
  out.omega_B = vec(st.omega_B);
  for (int i = 0; i < 4; ++i) out.motor_rad_s[static_cast<size_t>(i)] = st.motor_rad_s[i];
  out.clearance_m = st.clearance_m;
  out.mode = st.mode;
  out.collided = st.collided != 0;
  out.last_cmd_seq = st.last_cmd_seq;
  out.last_cmd_tick = st.last_cmd_tick;
  out.origin_W = vec(sc.origin_W);
  out.max_range_m = sc.max_range_m;
  const size_t nb = static_cast<size_t>(std::max<int16_t>(0, sc.num_beams));
  out.beams.resize(nb);
  for (size_t b = 0; b < nb; ++b) {
    world::BeamReading& r = out.beams[b];
    r.dir_W = Eigen::Vector3f(sc.dir_W[b][0], sc.dir_W[b][1], sc.dir_W[b][2]);
    r.range_m = sc.range_m[b];
    r.status = static_cast<uint8_t>(sc.status[b]);
    r.hit_W = Eigen::Vector3f(sc.hit_W[b][0], sc.hit_W[b][1], sc.hit_W[b][2]);
  }
  out.detect_range_m = sc.detect_range_m;
  const size_t nn = static_cast<size_t>(std::max<int16_t>(0, sc.num_nearby));
  out.nearby.resize(nn);
  for (size_t j = 0; j < nn; ++j) {
    const auto& p = sc.nearby_p_W[j];
    const auto& v = sc.nearby_v_W[j];
    out.nearby[j] = simulation::NearbySense{sc.nearby_id[j], Eigen::Vector3f(p[0], p[1], p[2]), Eigen::Vector3f(v[0], v[1], v[2])};
  }
  return true;
}

swarmmsg::command_t toCommandMsg(const simulation::Command& cmd, int drone_id, int64_t utime) {
  swarmmsg::command_t c{};
  c.utime = utime;
  c.tick = cmd.tick;
  c.seq = cmd.seq;
  c.drone_id = drone_id;
  c.mode = static_cast<int8_t>(cmd.mode);
  c.thrust_N = cmd.setpoint.thrust_N;
  c.q_sp_WB[0] = cmd.setpoint.q_sp_WB.w();
  c.q_sp_WB[1] = cmd.setpoint.q_sp_WB.x();
  c.q_sp_WB[2] = cmd.setpoint.q_sp_WB.y();
  c.q_sp_WB[3] = cmd.setpoint.q_sp_WB.z();
  c.yaw_rate_sp = cmd.setpoint.yaw_rate_sp_rad_s;
  put(c.a_des_W, cmd.a_des_W);
  put(c.v_des_W, cmd.v_des_W);
  return c;
}

swarmmsg::agent_pose_t toPoseMsg(const autonomy::PoseMessage& p) {
  swarmmsg::agent_pose_t m{};
  copyStamp(m, p);
  m.agent_id = p.agent_id;
  m.role = static_cast<int8_t>(p.role);
  m.flags = static_cast<int8_t>(p.flags);
  put(m.p_W, p.p_W);
  put(m.v_W, p.v_W);
  put(m.v_cmd_W, p.v_cmd_W);
  put(m.a_W, p.a_W);
  return m;
}

autonomy::PoseMessage fromPoseMsg(const swarmmsg::agent_pose_t& m) {
  autonomy::PoseMessage p;
  copyStamp(p, m);
  p.agent_id = m.agent_id;
  p.role = m.role;
  p.flags = m.flags;
  p.p_W = vec(m.p_W);
  p.v_W = vec(m.v_W);
  p.v_cmd_W = vec(m.v_cmd_W);
  p.a_W = vec(m.a_W);
  return p;
}

swarmmsg::affine_t toAffineMsg(const autonomy::AffineMessage& a) {
  swarmmsg::affine_t m{};
  copyStamp(m, a);
  m.source_id = a.source_id;
  m.dimension = static_cast<int8_t>(a.dimension);
  put(m.A, a.s.A);
  put(m.A_dot, a.s.A_dot);
  put(m.A_ddot, a.s.A_ddot);
  put(m.b, a.s.b);
  put(m.b_dot, a.s.b_dot);
  put(m.b_ddot, a.s.b_ddot);
  return m;
}

autonomy::AffineMessage fromAffineMsg(const swarmmsg::affine_t& m) {
  autonomy::AffineMessage a;
  copyStamp(a, m);
  a.source_id = m.source_id;
  a.dimension = m.dimension;
  a.s.A = mat(m.A);
  a.s.A_dot = mat(m.A_dot);
  a.s.A_ddot = mat(m.A_ddot);
  a.s.b = vec(m.b);
  a.s.b_dot = vec(m.b_dot);
  a.s.b_ddot = vec(m.b_ddot);
  return a;
}

swarmmsg::run_info_t toRunInfo(const scenario::ScenarioSpec& spec, const std::string& world_path, double body_radius_m) {
  swarmmsg::run_info_t m{};
  m.scenario_name = spec.name;
  m.scenario_path = spec.path;
  m.world_path = world_path;
  m.dimension = static_cast<int8_t>(spec.formation.dimension);
  const auto ids = spec.allIds();
  m.num_agents = static_cast<int32_t>(ids.size());
  for (int id : ids) {
    m.agent_id.push_back(id);
    const scenario::Role r = spec.roleOf(id);
    m.role.push_back(static_cast<int8_t>(r));
    const Eigen::Vector3d& r_i = spec.formation.nominal[static_cast<size_t>(id - 1)];
    m.nominal.push_back({r_i.x(), r_i.y(), r_i.z()});
    m.body_radius_m.push_back(r == scenario::Role::Virtual ? 0.0f : static_cast<float>(body_radius_m));
  }
  m.num_edges = static_cast<int32_t>(spec.formation.edges.size());
  for (const auto& e : spec.formation.edges) m.edge.push_back({e.first, e.second});
  m.dt_control_s = spec.timing.dt_control_s;
  m.duration_s = spec.duration_s;
  m.tolerance_m = spec.metrics.tolerance_m;
  m.altitude_m = spec.mission.altitude_m;
  m.lockstep = spec.lockstep ? 1 : 0;
  m.seed = static_cast<int64_t>(spec.seed);
  return m;
}

}  // namespace swarm::bridge
