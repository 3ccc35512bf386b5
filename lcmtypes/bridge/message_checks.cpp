#include "bridge/message_checks.hpp"

#include <cmath>
#include <vector>

#include "bridge/channels.hpp"

namespace swarm::bridge {
namespace {

template <class T, size_t N>
bool finite(const T (&a)[N]) {
  for (const T& v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

template <class T>
bool finite(const std::vector<T>& a) {
  for (const T& v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

template <class T>
bool finite(const std::vector<std::vector<T>>& rows) {
  for (const auto& r : rows)
    if (!finite(r)) return false;
  return true;
}

// Finite, and within a bound no flight reaches: a finite 1e300 passes
// isfinite but overflows to inf in the first product of a control law
// (fuzz_agent found a NaN command from such a pose).
constexpr double kMaxMagnitude = 1e6;  // [m], [m/s], [m/s^2]: far beyond any world or airframe

template <class T, size_t N>
bool bounded(const T (&a)[N]) {
  for (const T& v : a)
    if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) return false;
  return true;
}

// True when the channel has no id suffix or its suffix is `id`.
bool idMatches(const std::string& channel, int32_t id) {
  const auto cid = channelId(channel);
  return !cid || *cid == id;
}

const char* checkState(const swarmmsg::drone_state_t& m) {
  if (m.utime < 0 || m.tick < 0) return "negative utime or tick";
  if (m.drone_id < 1) return "drone_id < 1";
  if (!finite(m.p_W) || !finite(m.v_W) || !finite(m.a_W) || !finite(m.q_WB) || !finite(m.omega_B))
    return "non-finite state";
  if (!bounded(m.p_W) || !bounded(m.v_W) || !bounded(m.a_W) || !bounded(m.omega_B)) return "state out of bounds";
  if (!finite(m.motor_rad_s) || !std::isfinite(m.clearance_m)) return "non-finite motor speed or clearance";
  if (m.mode < swarmmsg::drone_state_t::MODE_GROUNDED || m.mode > swarmmsg::drone_state_t::MODE_LANDED)
    return "unknown mode";
  if (m.collided != 0 && m.collided != 1) return "collided is not 0 or 1";
  if (m.last_cmd_seq < -1 || m.last_cmd_tick < -1) return "last command seq or tick < -1";
  return nullptr;
}

const char* checkScan(const swarmmsg::range_scan_t& m) {
  if (m.utime < 0 || m.tick < 0) return "negative utime or tick";
  if (m.drone_id < 1) return "drone_id < 1";
  if (!finite(m.origin_W)) return "non-finite origin_W";
  if (!std::isfinite(m.max_range_m) || m.max_range_m < 0) return "bad max_range_m";
  if (!std::isfinite(m.detect_range_m) || m.detect_range_m < 0) return "bad detect_range_m";
  // The decoder sized every array from its count; a negative count does not decode.
  if (!finite(m.dir_W) || !finite(m.range_m) || !finite(m.hit_W)) return "non-finite beam";
  for (int8_t s : m.status)
    if (s != swarmmsg::range_scan_t::STATUS_NO_RETURN && s != swarmmsg::range_scan_t::STATUS_HIT &&
        s != swarmmsg::range_scan_t::STATUS_DROPOUT)
      return "unknown beam status";
  for (int32_t id : m.nearby_id)
    if (id < 1) return "nearby id < 1";
  if (!finite(m.nearby_p_W) || !finite(m.nearby_v_W)) return "non-finite nearby drone";
  return nullptr;
}

}  // namespace

const char* malformedReason(const swarmmsg::agent_pose_t& m, const std::string& channel) {
  if (m.utime < 0 || m.tick < 0 || m.seq < 0) return "negative utime, tick or seq";
  if (m.agent_id < 1 || !idMatches(channel, m.agent_id)) return "agent_id differs from the channel";
  if (m.role < swarmmsg::agent_pose_t::ROLE_PILOT || m.role > swarmmsg::agent_pose_t::ROLE_FOLLOWER)
    return "unknown role";
  constexpr int kFlags = swarmmsg::agent_pose_t::FLAG_AIRBORNE | swarmmsg::agent_pose_t::FLAG_AVOIDING |
                         swarmmsg::agent_pose_t::FLAG_DEGRADED | swarmmsg::agent_pose_t::FLAG_RECONFIGURING;
  if ((m.flags & ~kFlags) != 0) return "unknown flag bits";
  if (!finite(m.p_W) || !finite(m.v_W) || !finite(m.v_cmd_W) || !finite(m.a_W)) return "non-finite pose";
  if (!bounded(m.p_W) || !bounded(m.v_W) || !bounded(m.v_cmd_W) || !bounded(m.a_W)) return "pose out of bounds";
  return nullptr;
}

const char* malformedReason(const swarmmsg::affine_t& m, const std::string&) {
  if (m.utime < 0 || m.tick < 0 || m.seq < 0) return "negative utime, tick or seq";
  if (m.source_id < 1) return "source_id < 1";
  if (m.dimension != 2 && m.dimension != 3) return "dimension is not 2 or 3";
  for (int r = 0; r < 3; ++r)
    if (!finite(m.A[r]) || !finite(m.A_dot[r]) || !finite(m.A_ddot[r])) return "non-finite A";
  if (!finite(m.b) || !finite(m.b_dot) || !finite(m.b_ddot)) return "non-finite b";
  for (int r = 0; r < 3; ++r)
    if (!bounded(m.A[r]) || !bounded(m.A_dot[r]) || !bounded(m.A_ddot[r])) return "A out of bounds";
  if (!bounded(m.b) || !bounded(m.b_dot) || !bounded(m.b_ddot)) return "b out of bounds";
  return nullptr;
}

const char* malformedReason(const swarmmsg::drone_state_t& m, const std::string& channel) {
  if (const char* why = checkState(m)) return why;
  return idMatches(channel, m.drone_id) ? nullptr : "drone_id differs from the channel";
}

const char* malformedReason(const swarmmsg::range_scan_t& m, const std::string& channel) {
  if (const char* why = checkScan(m)) return why;
  return idMatches(channel, m.drone_id) ? nullptr : "drone_id differs from the channel";
}

const char* malformedReason(const swarmmsg::drone_sense_t& m, const std::string& channel) {
  if (m.drone_id < 1 || !idMatches(channel, m.drone_id)) return "drone_id differs from the channel";
  if (m.state.drone_id != m.drone_id || m.scan.drone_id != m.drone_id) return "state or scan of another drone";
  if (m.state.tick != m.tick || m.scan.tick != m.tick || m.state.utime != m.utime || m.scan.utime != m.utime)
    return "state, scan and message disagree on the tick";
  if (const char* why = checkState(m.state)) return why;
  return checkScan(m.scan);
}

const char* malformedReason(const swarmmsg::sim_tick_t& m, const std::string&) {
  if (m.utime < 0 || m.tick < 0 || m.wall_utime < 0) return "negative utime, tick or wall_utime";
  if (m.dt_control_us <= 0) return "dt_control_us <= 0";
  if ((m.lockstep != 0 && m.lockstep != 1) || (m.running != 0 && m.running != 1)) return "lockstep or running not 0/1";
  // utime is tick * dt rounded to whole microseconds, and dt_control_us is dt
  // rounded: they agree within half a microsecond per tick.
  const __int128 expected = static_cast<__int128>(m.tick) * m.dt_control_us;
  const __int128 diff = static_cast<__int128>(m.utime) - expected;
  if ((diff < 0 ? -diff : diff) > static_cast<__int128>(m.tick) / 2 + 1) return "utime does not match tick";
  return nullptr;
}

const char* malformedReason(const swarmmsg::sim_status_t& m, const std::string&) {
  if (m.utime < 0 || m.tick < 0 || m.wall_utime < 0) return "negative utime, tick or wall_utime";
  if (m.physical_drones < 0 || m.drones_in_failsafe < 0 || m.drones_in_failsafe > m.physical_drones)
    return "bad drone counts";
  for (float v : {m.realtime_factor, m.tick_cost_mean_us, m.tick_cost_max_us, m.tick_cost_p99_us, m.tick_late_p50_us,
                  m.tick_late_p99_us, m.tick_late_max_us, m.cmd_latency_p50_us, m.cmd_latency_p99_us,
                  m.cmd_latency_max_us})
    if (!std::isfinite(v) || v < 0) return "bad timing figure";
  for (int64_t c : {m.commands_applied, m.commands_rejected, m.barrier_timeouts, m.commands_lost, m.commands_late,
                    m.commands_duplicate, m.msgs_rejected, m.msgs_sent, m.msgs_publish_failed, m.ticks_overrun,
                    m.cmd_latency_samples})
    if (c < 0) return "negative counter";
  return nullptr;
}

const char* malformedReason(const swarmmsg::agent_status_t& m, const std::string& channel) {
  if (m.agent_id < 1 || !idMatches(channel, m.agent_id)) return "agent_id differs from the channel";
  if (m.utime < 0 || m.wall_utime < 0) return "negative utime";
  if (m.role < swarmmsg::agent_pose_t::ROLE_PILOT || m.role > swarmmsg::agent_pose_t::ROLE_FOLLOWER)
    return "unknown role";
  if (m.state < swarmmsg::agent_status_t::STATE_STARTING || m.state > swarmmsg::agent_status_t::STATE_DONE)
    return "unknown state";
  if (m.pid <= 0) return "pid <= 0";
  for (float v : {m.period_mean_us, m.period_p99_us, m.period_max_us, m.lateness_p50_us, m.lateness_p99_us,
                  m.lateness_max_us, m.compute_mean_us, m.compute_max_us, m.tick_rate_hz})
    if (!std::isfinite(v)) return "non-finite timing figure";
  if (m.tick_rate_hz < 0) return "negative tick rate";
  for (int64_t c : {m.ticks, m.deadline_misses, m.deadlines_skipped, m.msgs_received, m.msgs_sent,
                    m.msgs_publish_failed, m.msgs_rejected, m.msgs_lost, m.msgs_late, m.msgs_duplicate,
                    m.barrier_timeouts})
    if (c < 0) return "negative counter";
  if (m.stale_neighbours < 0) return "negative stale_neighbours";
  return nullptr;
}

const char* malformedReason(const swarmmsg::sim_event_t& m, const std::string&) {
  if (m.utime < 0 || m.tick < 0) return "negative utime or tick";
  if (m.kind < swarmmsg::sim_event_t::KIND_COLLISION_OBSTACLE || m.kind > swarmmsg::sim_event_t::KIND_RUN_END)
    return "unknown kind";
  if (m.drone_id < 0 || m.other_id < 0) return "negative id";
  if (!finite(m.p_W) || !std::isfinite(m.value)) return "non-finite position or value";
  return nullptr;
}

const char* malformedReason(const swarmmsg::run_info_t& m, const std::string&) {
  if (m.utime < 0) return "negative utime";
  if (m.dimension != 2 && m.dimension != 3) return "dimension is not 2 or 3";
  if (m.num_agents < 1) return "no agents";
  for (int32_t id : m.agent_id)
    if (id < 1 || id > m.num_agents) return "agent id out of range";
  for (int8_t r : m.role)
    if (r < swarmmsg::agent_pose_t::ROLE_PILOT || r > swarmmsg::agent_pose_t::ROLE_FOLLOWER) return "unknown role";
  if (!finite(m.nominal) || !finite(m.body_radius_m)) return "non-finite nominal shape or body radius";
  for (float r : m.body_radius_m)
    if (r < 0) return "negative body radius";
  for (const auto& e : m.edge)
    for (int32_t id : e)
      if (id < 1 || id > m.num_agents) return "edge names an agent out of range";
  if (!std::isfinite(m.dt_control_s) || m.dt_control_s <= 0) return "bad dt_control_s";
  if (!std::isfinite(m.duration_s) || m.duration_s <= 0) return "bad duration_s";
  if (!std::isfinite(m.tolerance_m) || m.tolerance_m < 0 || !std::isfinite(m.altitude_m)) return "bad metrics";
  if (m.lockstep != 0 && m.lockstep != 1) return "lockstep is not 0 or 1";
  return nullptr;
}

}  // namespace swarm::bridge
