#include "messages.hpp"

#include <cmath>

namespace swarm::sim {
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
// run_info_t.role holds agent_pose_t.ROLE_*: scenario::Role is tied to them
// in agents/agent_node.cpp, where poses are written.

}  // namespace

int64_t toUtime(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e6)); }

swarmmsg::drone_state_t toStateMsg(const simulation::DroneView& v, int64_t tick, double t_s) {
  swarmmsg::drone_state_t m{};
  m.utime = toUtime(t_s);
  m.tick = tick;
  m.drone_id = v.id;
  for (int i = 0; i < 3; ++i) {
    m.p_W[i] = v.state.p_W[i];
    m.v_W[i] = v.state.v_W[i];
    m.a_W[i] = v.a_W[i];
    m.omega_B[i] = v.state.omega_B[i];
  }
  m.q_WB[0] = v.state.q_WB.w();
  m.q_WB[1] = v.state.q_WB.x();
  m.q_WB[2] = v.state.q_WB.y();
  m.q_WB[3] = v.state.q_WB.z();
  for (int i = 0; i < 4; ++i) m.motor_rad_s[i] = static_cast<float>(v.state.motor_rad_s[i]);
  m.clearance_m = static_cast<float>(v.clearance_m);
  m.mode = static_cast<int8_t>(v.mode);
  m.collided = v.collided ? 1 : 0;
  m.last_cmd_seq = v.last_cmd_seq;
  m.last_cmd_tick = v.last_cmd_tick;
  return m;
}

void toRangeMsg(int id, int64_t tick, double t_s, const Eigen::Vector3d& origin_W, const world::SensorSpec& spec,
                const std::vector<world::BeamReading>& beams, const std::vector<simulation::NearbyDrone>& nearby,
                double detect_range_m, swarmmsg::range_scan_t& m) {
  m.utime = toUtime(t_s);
  m.tick = tick;
  m.drone_id = id;
  for (int i = 0; i < 3; ++i) m.origin_W[i] = origin_W[i];
  m.max_range_m = static_cast<float>(spec.max_range_m);
  m.num_beams = static_cast<int16_t>(beams.size());
  m.dir_W.resize(beams.size());
  m.range_m.resize(beams.size());
  m.status.resize(beams.size());
  m.hit_W.resize(beams.size());
  for (size_t b = 0; b < beams.size(); ++b) {
    m.dir_W[b] = {beams[b].dir_W.x(), beams[b].dir_W.y(), beams[b].dir_W.z()};
    m.range_m[b] = beams[b].range_m;
    m.status[b] = static_cast<int8_t>(beams[b].status);
    m.hit_W[b] = {beams[b].hit_W.x(), beams[b].hit_W.y(), beams[b].hit_W.z()};
  }
  m.detect_range_m = static_cast<float>(detect_range_m);
  m.num_nearby = static_cast<int16_t>(nearby.size());
  m.nearby_id.resize(nearby.size());
  m.nearby_p_W.resize(nearby.size());
  m.nearby_v_W.resize(nearby.size());
  for (size_t j = 0; j < nearby.size(); ++j) {
    m.nearby_id[j] = nearby[j].id;
    m.nearby_p_W[j] = {static_cast<float>(nearby[j].p_W.x()), static_cast<float>(nearby[j].p_W.y()),
                       static_cast<float>(nearby[j].p_W.z())};
    m.nearby_v_W[j] = {static_cast<float>(nearby[j].v_W.x()), static_cast<float>(nearby[j].v_W.y()),
                       static_cast<float>(nearby[j].v_W.z())};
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

}  // namespace swarm::sim
