#include "render/synth/run_messages.hpp"

namespace swarm::synth {
namespace {

void copy3(double* dst, const Eigen::Vector3d& v) {
  dst[0] = v.x();
  dst[1] = v.y();
  dst[2] = v.z();
}

// A zeroed message with its simulation time [us] and tick.
template <typename Msg>
Msg stamped(int64_t tick, int64_t utime) {
  Msg m{};
  m.utime = utime;
  m.tick = tick;
  return m;
}

// Pose and affine messages come one a tick, so their sequence number is the tick.
template <typename Msg>
Msg sequenced(int64_t tick, int64_t utime) {
  Msg m = stamped<Msg>(tick, utime);
  m.seq = tick;
  return m;
}

}  // namespace

swarmmsg::drone_state_t flyingState(int64_t tick, int64_t utime, int drone_id, const Eigen::Vector3d& p_W,
                                    const Eigen::Vector3d& v_W, float clearance_m) {
  auto s = stamped<swarmmsg::drone_state_t>(tick, utime);
  s.drone_id = drone_id;
  copy3(s.p_W, p_W);
  copy3(s.v_W, v_W);
  s.q_WB[0] = 1.0;
  s.clearance_m = clearance_m;
  s.mode = swarmmsg::drone_state_t::MODE_FLYING;
  s.last_cmd_seq = tick - 1;
  s.last_cmd_tick = tick - 1;
  return s;
}

swarmmsg::range_scan_t emptyScan(const swarmmsg::drone_state_t& state, float max_range_m) {
  auto r = stamped<swarmmsg::range_scan_t>(state.tick, state.utime);
  r.drone_id = state.drone_id;
  for (int i = 0; i < 3; ++i) r.origin_W[i] = state.p_W[i];
  r.max_range_m = max_range_m;
  r.num_beams = 0;
  r.detect_range_m = 3.0f;
  r.num_nearby = 0;
  return r;
}

void addBeam(swarmmsg::range_scan_t& scan, const Eigen::Vector3f& dir_W, float range_m, int8_t status,
             const Eigen::Vector3f& hit_W) {
  scan.dir_W.push_back({dir_W.x(), dir_W.y(), dir_W.z()});
  scan.range_m.push_back(range_m);
  scan.status.push_back(status);
  scan.hit_W.push_back({hit_W.x(), hit_W.y(), hit_W.z()});
  scan.num_beams = static_cast<int16_t>(scan.status.size());
}

swarmmsg::drone_sense_t senseOf(const swarmmsg::drone_state_t& state, const swarmmsg::range_scan_t& scan) {
  auto sense = stamped<swarmmsg::drone_sense_t>(state.tick, state.utime);
  sense.drone_id = state.drone_id;
  sense.state = state;
  sense.scan = scan;
  return sense;
}

swarmmsg::sim_tick_t lockstepTick(int64_t tick, int64_t utime, int64_t wall_utime, int32_t dt_control_us, bool running) {
  auto t = stamped<swarmmsg::sim_tick_t>(tick, utime);
  t.wall_utime = wall_utime;
  t.dt_control_us = dt_control_us;
  t.lockstep = 1;
  t.running = running ? 1 : 0;
  return t;
}

swarmmsg::agent_pose_t airbornePose(int64_t tick, int64_t utime, int agent_id, int8_t role, const Eigen::Vector3d& p_W,
                                    const Eigen::Vector3d& v_W) {
  auto p = sequenced<swarmmsg::agent_pose_t>(tick, utime);
  p.agent_id = agent_id;
  p.role = role;
  p.flags = swarmmsg::agent_pose_t::FLAG_AIRBORNE;
  copy3(p.p_W, p_W);
  copy3(p.v_W, v_W);
  return p;
}

swarmmsg::affine_t identityAffine(int64_t tick, int64_t utime, int source_id, int dimension, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& b_dot) {
  auto af = sequenced<swarmmsg::affine_t>(tick, utime);
  af.source_id = source_id;
  af.dimension = static_cast<int8_t>(dimension);
  for (int i = 0; i < 3; ++i) af.A[i][i] = 1.0;
  copy3(af.b, b);
  copy3(af.b_dot, b_dot);
  return af;
}

}  // namespace swarm::synth
