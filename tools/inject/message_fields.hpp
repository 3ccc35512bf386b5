// Field-level access to every swarm message type, for making bad messages:
// a visitor over every number and string of a message (array elements
// included, array counts excluded so that a visited message still encodes),
// the channel kind each type travels on, and the id each per-drone type
// carries. Header-only; no LCM transport.
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "bridge/decode_exact.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_event_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::inject {

namespace detail {
template <class F, class T, size_t N>
void each(F& f, T (&a)[N]) {
  for (T& v : a) f(v);
}
template <class F, class T, size_t N, size_t M>
void each(F& f, T (&a)[N][M]) {
  for (auto& row : a) each(f, row);
}
template <class F, class T>
void each(F& f, std::vector<T>& a) {
  for (T& v : a) {
    if constexpr (std::is_arithmetic_v<T>)
      f(v);
    else
      each(f, v);
  }
}
}  // namespace detail

// visitFields(m, f): f(x) for every number and string x of m (as an lvalue).
template <class F>
void visitFields(swarmmsg::drone_state_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.drone_id);
  detail::each(f, m.p_W), detail::each(f, m.v_W), detail::each(f, m.a_W), detail::each(f, m.q_WB);
  detail::each(f, m.omega_B), detail::each(f, m.motor_rad_s);
  f(m.clearance_m), f(m.mode), f(m.collided), f(m.last_cmd_seq), f(m.last_cmd_tick);
}
template <class F>
void visitFields(swarmmsg::range_scan_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.drone_id);
  detail::each(f, m.origin_W);
  f(m.max_range_m);
  detail::each(f, m.dir_W), detail::each(f, m.range_m), detail::each(f, m.status), detail::each(f, m.hit_W);
  f(m.detect_range_m);
  detail::each(f, m.nearby_id), detail::each(f, m.nearby_p_W), detail::each(f, m.nearby_v_W);
}
template <class F>
void visitFields(swarmmsg::drone_sense_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.drone_id);
  visitFields(m.state, f);
  visitFields(m.scan, f);
}
template <class F>
void visitFields(swarmmsg::command_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.seq), f(m.drone_id), f(m.mode), f(m.thrust_N);
  detail::each(f, m.q_sp_WB);
  f(m.yaw_rate_sp);
  detail::each(f, m.a_des_W), detail::each(f, m.v_des_W);
}
template <class F>
void visitFields(swarmmsg::agent_pose_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.seq), f(m.agent_id), f(m.role), f(m.flags);
  detail::each(f, m.p_W), detail::each(f, m.v_W), detail::each(f, m.v_cmd_W), detail::each(f, m.a_W);
}
template <class F>
void visitFields(swarmmsg::agent_status_t& m, F&& f) {
  f(m.utime), f(m.wall_utime), f(m.agent_id), f(m.role), f(m.state), f(m.pid), f(m.ticks), f(m.deadline_misses);
  f(m.deadlines_skipped), f(m.tick_rate_hz);
  f(m.period_mean_us), f(m.period_p99_us), f(m.period_max_us), f(m.lateness_p50_us), f(m.lateness_p99_us);
  f(m.lateness_max_us), f(m.compute_mean_us), f(m.compute_max_us);
  f(m.msgs_received), f(m.msgs_sent), f(m.msgs_publish_failed), f(m.msgs_rejected), f(m.msgs_lost), f(m.msgs_late);
  f(m.msgs_duplicate), f(m.barrier_timeouts);
  f(m.stale_neighbours), f(m.detail);
}
template <class F>
void visitFields(swarmmsg::affine_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.seq), f(m.source_id), f(m.dimension);
  detail::each(f, m.A), detail::each(f, m.A_dot), detail::each(f, m.A_ddot);
  detail::each(f, m.b), detail::each(f, m.b_dot), detail::each(f, m.b_ddot);
}
template <class F>
void visitFields(swarmmsg::sim_tick_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.wall_utime), f(m.dt_control_us), f(m.lockstep), f(m.running);
}
template <class F>
void visitFields(swarmmsg::sim_event_t& m, F&& f) {
  f(m.utime), f(m.tick), f(m.kind), f(m.drone_id), f(m.other_id);
  detail::each(f, m.p_W);
  f(m.value), f(m.detail);
}
template <class F>
void visitFields(swarmmsg::sim_status_t& m, F&& f) {
  f(m.utime), f(m.wall_utime), f(m.tick), f(m.physical_drones), f(m.drones_in_failsafe), f(m.realtime_factor);
  f(m.tick_cost_mean_us), f(m.tick_cost_max_us), f(m.commands_applied), f(m.commands_rejected);
  f(m.barrier_timeouts), f(m.commands_lost), f(m.commands_late), f(m.commands_duplicate), f(m.msgs_rejected);
  f(m.msgs_sent), f(m.msgs_publish_failed);
  f(m.tick_cost_p99_us), f(m.tick_late_p50_us), f(m.tick_late_p99_us), f(m.tick_late_max_us), f(m.ticks_overrun);
  f(m.cmd_latency_p50_us), f(m.cmd_latency_p99_us), f(m.cmd_latency_max_us), f(m.cmd_latency_samples);
  f(m.realtime);
}
template <class F>
void visitFields(swarmmsg::run_info_t& m, F&& f) {
  f(m.utime), f(m.scenario_name), f(m.scenario_path), f(m.world_path), f(m.dimension);
  detail::each(f, m.agent_id), detail::each(f, m.role), detail::each(f, m.nominal), detail::each(f, m.body_radius_m);
  detail::each(f, m.edge);
  f(m.dt_control_s), f(m.duration_s), f(m.tolerance_m), f(m.altitude_m), f(m.lockstep), f(m.seed);
}

/// The id field a per-drone message carries (nullptr for types without one).
inline int32_t* idField(swarmmsg::drone_sense_t& m) { return &m.drone_id; }
inline int32_t* idField(swarmmsg::command_t& m) { return &m.drone_id; }
inline int32_t* idField(swarmmsg::agent_pose_t& m) { return &m.agent_id; }
inline int32_t* idField(swarmmsg::agent_status_t& m) { return &m.agent_id; }
inline int32_t* idField(swarmmsg::affine_t& m) { return &m.source_id; }
inline int32_t* idField(swarmmsg::drone_state_t& m) { return &m.drone_id; }
inline int32_t* idField(swarmmsg::range_scan_t& m) { return &m.drone_id; }
template <class Msg>
int32_t* idField(Msg&) {
  return nullptr;
}

/// Calls f(Msg{}) with the message type that travels on channels of `kind`
/// ("SENSE", "CMD", "POSE", "STATUS", "AFFINE", "TICK", "EVENT", "SIM_STATUS",
/// "RUN_INFO", and the older per-drone "STATE" and "RANGE"). False for an
/// unknown kind.
template <class F>
bool withKindType(const std::string& kind, F&& f) {
  if (kind == "SENSE") return f(swarmmsg::drone_sense_t{}), true;
  if (kind == "CMD") return f(swarmmsg::command_t{}), true;
  if (kind == "POSE") return f(swarmmsg::agent_pose_t{}), true;
  if (kind == "STATUS") return f(swarmmsg::agent_status_t{}), true;
  if (kind == "AFFINE") return f(swarmmsg::affine_t{}), true;
  if (kind == "TICK") return f(swarmmsg::sim_tick_t{}), true;
  if (kind == "EVENT") return f(swarmmsg::sim_event_t{}), true;
  if (kind == "SIM_STATUS") return f(swarmmsg::sim_status_t{}), true;
  if (kind == "RUN_INFO") return f(swarmmsg::run_info_t{}), true;
  if (kind == "STATE") return f(swarmmsg::drone_state_t{}), true;
  if (kind == "RANGE") return f(swarmmsg::range_scan_t{}), true;
  return false;
}

/// Every swarm message type, one default value each (for wrong-type messages).
template <class F>
void forEachType(F&& f) {
  f(swarmmsg::drone_sense_t{}), f(swarmmsg::command_t{}), f(swarmmsg::agent_pose_t{}), f(swarmmsg::agent_status_t{});
  f(swarmmsg::affine_t{}), f(swarmmsg::sim_tick_t{}), f(swarmmsg::sim_event_t{}), f(swarmmsg::sim_status_t{});
  f(swarmmsg::run_info_t{}), f(swarmmsg::drone_state_t{}), f(swarmmsg::range_scan_t{});
}

/// Encodes any lcm-gen message.
template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

/// Decodes exactly (every byte used, no exception); false otherwise.
template <class Msg>
bool decodeExact(const std::vector<uint8_t>& bytes, Msg& m) {
  return bridge::decodeExact(bytes.data(), bytes.size(), m);
}

}  // namespace swarm::inject
