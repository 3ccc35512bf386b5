#include "agent_node.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "bridge/channels.hpp"
#include "dynamics/airframe.hpp"
#include "formation/stress.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/sim_status_t.hpp"

namespace swarm::agent {
namespace {

// The brain's role and command mode are cast to the LCM constants: tie their
// values (run_info_t.role, written by the simulator, uses the same ROLE_*).
template <typename E>
constexpr int value(E e) { return static_cast<int>(e); }
using swarmmsg::agent_pose_t;
static_assert(value(scenario::Role::Pilot) == agent_pose_t::ROLE_PILOT);
static_assert(value(scenario::Role::Virtual) == agent_pose_t::ROLE_VIRTUAL);
static_assert(value(scenario::Role::Leader) == agent_pose_t::ROLE_LEADER);
static_assert(value(scenario::Role::Follower) == agent_pose_t::ROLE_FOLLOWER);
static_assert(swarmmsg::command_t::MODE_FLY == 1, "autonomy::Outputs::command_mode is 1 when flying (brain.cpp)");

constexpr int64_t kStatusPeriodNs = 100'000'000;  // 10 Hz

int64_t toUtime(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e6)); }

template <size_t N>
bool finiteArr(const double (&a)[N]) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

Eigen::Vector3d vec(const double (&a)[3]) { return Eigen::Vector3d(a[0], a[1], a[2]); }
void put(double (&a)[3], const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}

formation::AffineState fromAffine(const swarmmsg::affine_t& m) {
  formation::AffineState s;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      s.A(r, c) = m.A[r][c];
      s.A_dot(r, c) = m.A_dot[r][c];
      s.A_ddot(r, c) = m.A_ddot[r][c];
    }
    s.b[r] = m.b[r];
    s.b_dot[r] = m.b_dot[r];
    s.b_ddot[r] = m.b_ddot[r];
  }
  return s;
}

bool finiteAffine(const swarmmsg::affine_t& m) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(m.A[r][c]) || !std::isfinite(m.A_dot[r][c]) || !std::isfinite(m.A_ddot[r][c])) return false;
    if (!std::isfinite(m.b[r]) || !std::isfinite(m.b_dot[r]) || !std::isfinite(m.b_ddot[r])) return false;
  }
  return true;
}

}  // namespace

void AgentNode::PoseHistory::push(const swarmmsg::agent_pose_t& p) {
  for (int i = kSize - 1; i > 0; --i) ring[i] = ring[i - 1];
  ring[0] = p;
  count = std::min(count + 1, kSize);
}

const swarmmsg::agent_pose_t* AgentNode::PoseHistory::atOrBefore(int64_t k) const {
  for (int i = 0; i < count; ++i)
    if (ring[i].tick <= k) return &ring[i];
  return nullptr;
}

void AgentNode::AffineHistory::push(const swarmmsg::affine_t& a) {
  for (int i = kSize - 1; i > 0; --i) ring[i] = ring[i - 1];
  ring[0] = a;
  count = std::min(count + 1, kSize);
}

const swarmmsg::affine_t* AgentNode::AffineHistory::atOrBefore(int64_t k) const {
  for (int i = 0; i < count; ++i)
    if (ring[i].tick <= k) return &ring[i];
  return nullptr;
}

AgentNode::~AgentNode() = default;

AgentNode::AgentNode(const scenario::ScenarioSpec& spec, int id, const AgentOptions& opt)
    : spec_(spec), id_(id), opt_(opt) {
  if (id < 1 || id > spec_.numAgents())
    throw std::invalid_argument("--id " + std::to_string(id) + " is not in the formation (1.." +
                                std::to_string(spec_.numAgents()) + ")");
  const formation::StressDesign stress = formation::designStress(spec_.formation);
  const dynamics::Airframe airframe = dynamics::loadAirframeFile(spec_.airframe_path);
  brain_ = std::make_unique<autonomy::AgentBrain>(spec_, stress, airframe, id_);
  // Before LCM starts its reader thread, which inherits the scheduling class
  // and affinity (applied later, it stayed SCHED_OTHER under --fifo).
  realtime_ = bridge::applyRealtime(opt_.realtime);
  bus_ = std::make_unique<bridge::Bus>(spec_.lcm_url, bridge::ReceivePath::kDirect);
  if (!spec_.security.auth_key_file.empty()) {
    std::set<std::string> kinds(spec_.security.signed_kinds.begin(), spec_.security.signed_kinds.end());
    bus_->enableAuth(std::make_shared<bridge::Authenticator>(
                         bridge::Authenticator::readKeyFile(spec_.security.auth_key_file), 1, spec_.security.max_age_s),
                     kinds);
  }

  const auto mark_sim = [this] { last_sim_msg_ns_ = bridge::monoNowNs(); };
  if (brain_->physical()) {
    bus_->subscribe<swarmmsg::drone_sense_t>(
        bridge::senseChannel(id_), [this, mark_sim](const swarmmsg::drone_sense_t& m, const bridge::RxInfo&) {
          const swarmmsg::drone_state_t& st = m.state;
          if (m.drone_id != id_ || st.drone_id != id_ || m.scan.drone_id != id_ || st.tick != m.tick ||
              m.scan.tick != m.tick || !finiteArr(st.p_W) || !finiteArr(st.v_W) || !finiteArr(st.q_WB) ||
              (have_state_ && m.tick < state_.tick) || m.scan.num_beams > 4096 || m.scan.num_nearby > 4096)
            return false;
          if (!have_state_ || m.tick > state_.tick) newest_arrival_ns_ = bridge::monoNowNs();
          state_ = st;
          scan_ = m.scan;
          have_state_ = have_scan_ = true;
          mark_sim();
          return true;
        });
  }
  bus_->subscribe<swarmmsg::sim_tick_t>(bridge::kTickChannel,
                                        [this, mark_sim](const swarmmsg::sim_tick_t& m, const bridge::RxInfo&) {
                                          if (have_tick_ && m.tick < tick_.tick) return false;
                                          if (!brain_->physical() && (!have_tick_ || m.tick > tick_.tick))
                                            newest_arrival_ns_ = bridge::monoNowNs();
                                          tick_ = m;
                                          have_tick_ = true;
                                          if (!m.running) run_ended_ = true;
                                          mark_sim();
                                          return true;
                                        });
  bus_->subscribe<swarmmsg::sim_status_t>(bridge::kSimStatusChannel,
                                          [mark_sim](const swarmmsg::sim_status_t&, const bridge::RxInfo&) {
                                            mark_sim();
                                            return true;
                                          });
  const std::vector<int>& sources = brain_->affineSources();
  bus_->subscribe<swarmmsg::affine_t>(bridge::kAffineChannel, [this, sources](const swarmmsg::affine_t& m,
                                                                               const bridge::RxInfo&) {
    if (std::find(sources.begin(), sources.end(), m.source_id) == sources.end() || !finiteAffine(m)) return false;
    if (m.source_id == id_) return true;  // our own, looped back
    if (have_affine_) {
      const bool newer = m.tick > affine_.tick;
      const auto rank = [&](int sid) { return std::find(sources.begin(), sources.end(), sid) - sources.begin(); };
      const bool same_tick_better = m.tick == affine_.tick && rank(m.source_id) < rank(affine_.source_id);
      if (!newer && !same_tick_better) return false;
    }
    affine_ = m;
    have_affine_ = true;
    affine_history_.push(m);
    return true;
  });
  for (int j : brain_->neighbourIds()) {
    neighbours_[j].id = j;
    bus_->subscribe<swarmmsg::agent_pose_t>(
        bridge::poseChannel(j), [this, j](const swarmmsg::agent_pose_t& m, const bridge::RxInfo&) {
          Neighbour& n = neighbours_[j];
          if (m.agent_id != j || !finiteArr(m.p_W) || !finiteArr(m.v_W) || !finiteArr(m.v_cmd_W) || !finiteArr(m.a_W))
            return false;
          // Counted before the freshness check: a pose overtaken by a later
          // one is late (and not used), not lost.
          n.seqs.observe(m.seq, m.tick);
          if (n.seen && (m.tick < n.last.tick || (m.tick == n.last.tick && m.seq <= n.last_seq)))
            return false;  // stale, duplicated or replayed
          n.last = m;
          n.last_seq = m.seq;
          n.seen = true;
          history_[j].push(m);
          return true;
        });
  }
  sim_channels_ = {brain_->physical() ? bridge::senseChannel(id_) : bridge::kTickChannel};
  std::vector<std::string> published{bridge::poseChannel(id_), bridge::statusChannel(id_), bridge::kAffineChannel};
  if (brain_->physical()) published.push_back(bridge::commandChannel(id_));
  bus_->announce(published);
}

int64_t AgentNode::newestSimTick() const {
  if (brain_->physical()) {
    if (!have_state_ || !have_scan_) return -1;
    return std::min(state_.tick, scan_.tick);
  }
  return have_tick_ ? tick_.tick : -1;
}

bool AgentNode::simLost() const {
  if (last_sim_msg_ns_ < 0) return false;  // not started yet
  // The loop looks once a control period (lockstep waits in slices of one),
  // and its status still has to reach the others: a silence threshold three
  // periods short of the timeout notices within it with a period to spare
  // for a late wake-up (measured with two: 84-103 ms on a loaded machine).
  // The simulator heartbeats at >= 20 Hz, so at the default 100 ms the 70 ms
  // threshold still spans more than one missed heartbeat.
  const double period_s = spec_.timing.dt_control_s;
  const double threshold_s = std::max(0.5 * spec_.timing.sim_lost_timeout_s, spec_.timing.sim_lost_timeout_s - 3 * period_s);
  return bridge::monoNowNs() - last_sim_msg_ns_ > static_cast<int64_t>(threshold_s * 1e9);
}

void AgentNode::reportChanges(int64_t k) {
  const int role = static_cast<int>(brain_->actingRole());
  std::string detail;
  if (stale_ids_ != reported_stale_ids_) {
    auto list = [](const std::vector<int>& ids) {
      std::string out;
      for (int j : ids) out += (out.empty() ? "" : ",") + std::to_string(j);
      return out.empty() ? std::string("none") : out;
    };
    detail = "stale neighbours: " + list(stale_ids_) + " (were " + list(reported_stale_ids_) + ") at tick " +
             std::to_string(k);
    reported_stale_ids_ = stale_ids_;
  }
  if (reported_role_ >= 0 && role != reported_role_) {
    if (!detail.empty()) detail += "; ";
    detail += std::string("acting role: ") + scenario::toString(brain_->actingRole()) + " (was " +
              scenario::toString(static_cast<scenario::Role>(reported_role_)) + ") at tick " + std::to_string(k);
  }
  reported_role_ = role;
  if (detail.empty()) return;
  publishStatus(swarmmsg::agent_status_t::STATE_RUNNING, detail);
  std::cerr << "swarm-agent " << id_ << ": " << detail << "\n";
}

bool AgentNode::listeningForFormation(int64_t k) {
  if (last_computed_tick_ >= 0 || brain_->configuredRole() != scenario::Role::Pilot || have_affine_) return false;
  if (first_seen_tick_ < 0) first_seen_tick_ = k;
  const double dt = spec_.timing.dt_control_s;
  // At the start of a run (t < pilot_lost_s) nobody else can be flying the
  // formation yet; later, wait up to pilot_lost_s for its parameters.
  return k * dt > spec_.timing.pilot_lost_s && (k - first_seen_tick_) * dt < spec_.timing.pilot_lost_s;
}

bool AgentNode::neighboursIn(int64_t k) const {
  // Wait only for neighbours that are live: seen within the last few ticks.
  for (const auto& kv : neighbours_) {
    const Neighbour& n = kv.second;
    if (n.seen && n.last.tick >= k - 3 && n.last.tick < k - 1) return false;
  }
  const scenario::Role r = brain_->actingRole();
  if (r != scenario::Role::Pilot && have_affine_ && affine_.tick >= k - 3 && affine_.tick < k - 1) return false;
  return true;
}

bool AgentNode::waitLockstepInputs(int64_t k) {
  const int64_t give_up = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.lockstep_timeout_s * 1e9);
  while (!bridge::stopRequested() && !run_ended_) {
    if (newestSimTick() >= k && neighboursIn(k)) return true;
    if (newestSimTick() >= k && bridge::monoNowNs() > give_up) {
      ++barrier_timeouts_;
      return true;  // go on with what we have; stale neighbours fall back to their targets
    }
    if (simLost()) return false;
    const int64_t slice_ns = static_cast<int64_t>(std::llround(spec_.timing.dt_control_s * 1e9));
    const auto ready = [&] { return bridge::stopRequested() || run_ended_ || (newestSimTick() >= k && neighboursIn(k)); };
    // The simulator's tick comes last (it waits for every agent's tick k-1):
    // until it is in, sleep on its channel only, so the neighbours' poses and
    // the formation's parameters of k-1 do not wake this loop one by one.
    if (newestSimTick() < k) bus_->handleUntilAny(bridge::monoNowNs() + slice_ns, sim_channels_, ready);
    else bus_->handleUntil(bridge::monoNowNs() + slice_ns, ready);
    maybeStatus(swarmmsg::agent_status_t::STATE_RUNNING);
  }
  return false;
}

autonomy::Inputs AgentNode::gatherInputs(int64_t k, double t_s, double dt_s) {
  autonomy::Inputs in;
  in.tick = k;
  in.t_s = t_s;
  in.dt_s = dt_s;
  const int64_t stale_ticks = static_cast<int64_t>(std::llround(spec_.timing.neighbour_stale_s / spec_.timing.dt_control_s));
  if (brain_->physical() && have_state_) {
    in.own.valid = true;
    in.own.tick = state_.tick;
    in.own.state.p_W = vec(state_.p_W);
    in.own.state.v_W = vec(state_.v_W);
    in.own.state.q_WB = Eigen::Quaterniond(state_.q_WB[0], state_.q_WB[1], state_.q_WB[2], state_.q_WB[3]).normalized();
    in.own.state.omega_B = vec(state_.omega_B);
    for (int i = 0; i < 4; ++i) in.own.state.motor_rad_s[i] = state_.motor_rad_s[i];
    in.own.a_W = vec(state_.a_W);
    in.own.airborne = state_.p_W[2] > 0.05;
  }
  stale_neighbours_ = 0;
  stale_ids_.clear();
  const bool lockstep = spec_.lockstep;
  for (int j : brain_->neighbourIds()) {
    autonomy::NeighbourPose np;
    np.id = j;
    const PoseHistory& h = history_[j];
    const swarmmsg::agent_pose_t* p = lockstep ? h.atOrBefore(k - 1) : (h.count ? &h.ring[0] : nullptr);
    if (p) {
      np.tick = p->tick;
      np.p_W = vec(p->p_W);
      np.v_W = vec(p->v_W);
      np.v_cmd_W = vec(p->v_cmd_W);
      np.a_W = vec(p->a_W);
      np.fresh = k - p->tick <= stale_ticks;
    }
    // A neighbour never heard from is not "stale" (it may not have started):
    // the stale set reports neighbours that went silent.
    if (!np.fresh && p) stale_ids_.push_back(j);
    stale_neighbours_ += !np.fresh;
    in.neighbours.push_back(np);
  }
  // Lockstep uses exactly the parameters of tick k-1 (deterministic even if
  // tick k's have arrived); real time the newest.
  const swarmmsg::affine_t* aff = lockstep ? affine_history_.atOrBefore(k - 1) : (have_affine_ ? &affine_ : nullptr);
  if (aff) {
    in.affine.valid = k - aff->tick <= stale_ticks * 5;
    in.affine.source_id = aff->source_id;
    in.affine.tick = aff->tick;
    in.affine.t_s = aff->utime * 1e-6;
    in.affine.s = fromAffine(*aff);
  }
  if (brain_->physical() && have_scan_ && scan_.tick <= k) {
    for (int b = 0; b < scan_.num_beams; ++b)
      if (scan_.status[static_cast<size_t>(b)] == swarmmsg::range_scan_t::STATUS_HIT) {
        const auto& h = scan_.hit_W[static_cast<size_t>(b)];
        if (std::isfinite(h[0]) && std::isfinite(h[1]) && std::isfinite(h[2]))
          in.hits.push_back(formation::RangeHit{Eigen::Vector3d(h[0], h[1], h[2]), b});
      } else if (scan_.status[static_cast<size_t>(b)] == swarmmsg::range_scan_t::STATUS_NO_RETURN) {
        const auto& u = scan_.dir_W[static_cast<size_t>(b)];
        const Eigen::Vector3d end = Eigen::Vector3d(scan_.origin_W[0], scan_.origin_W[1], scan_.origin_W[2]) +
                                    static_cast<double>(scan_.max_range_m) * Eigen::Vector3d(u[0], u[1], u[2]);
        if (end.allFinite()) in.clear_ends_W.push_back(end);
      }
    for (int j = 0; j < scan_.num_nearby; ++j) {
      const auto& pp = scan_.nearby_p_W[static_cast<size_t>(j)];
      const auto& vv = scan_.nearby_v_W[static_cast<size_t>(j)];
      autonomy::SeenDrone s;
      s.id = scan_.nearby_id[static_cast<size_t>(j)];
      s.p_W = Eigen::Vector3d(pp[0], pp[1], pp[2]);
      s.v_W = Eigen::Vector3d(vv[0], vv[1], vv[2]);
      if (s.p_W.allFinite() && s.v_W.allFinite()) in.nearby.push_back(s);
    }
  }
  return in;
}

void AgentNode::publishOutputs(const autonomy::Outputs& out, int64_t k, double t_s) {
  swarmmsg::agent_pose_t pose{};
  pose.utime = toUtime(t_s);
  pose.tick = k;
  pose.seq = pose_seq_++;
  pose.agent_id = id_;
  pose.role = static_cast<int8_t>(brain_->actingRole());
  pose.flags = static_cast<int8_t>((brain_->physical() && state_.p_W[2] > 0.05 ? swarmmsg::agent_pose_t::FLAG_AIRBORNE : 0) |
                                   (out.avoiding ? swarmmsg::agent_pose_t::FLAG_AVOIDING : 0) |
                                   (out.degraded ? swarmmsg::agent_pose_t::FLAG_DEGRADED : 0) |
                                   (out.reconfiguring ? swarmmsg::agent_pose_t::FLAG_RECONFIGURING : 0));
  put(pose.p_W, out.p_W);
  put(pose.v_W, out.v_W);
  put(pose.v_cmd_W, out.v_cmd_W);
  put(pose.a_W, out.a_W);
  bus_->publish(bridge::poseChannel(id_), pose);
  if (out.has_affine) {
    swarmmsg::affine_t a{};
    a.utime = toUtime(t_s);
    a.tick = k;
    a.seq = affine_seq_++;
    a.source_id = id_;
    a.dimension = static_cast<int8_t>(spec_.formation.dimension);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        a.A[r][c] = out.affine.A(r, c);
        a.A_dot[r][c] = out.affine.A_dot(r, c);
        a.A_ddot[r][c] = out.affine.A_ddot(r, c);
      }
      a.b[r] = out.affine.b[r];
      a.b_dot[r] = out.affine.b_dot[r];
      a.b_ddot[r] = out.affine.b_ddot[r];
    }
    bus_->publish(bridge::kAffineChannel, a);
    affine_ = a;  // the acting pilot uses its own parameters too
    have_affine_ = true;
    affine_history_.push(a);
  }
  if (out.has_command && !simLost()) {
    swarmmsg::command_t c{};
    c.utime = toUtime(t_s);
    c.tick = k;
    c.seq = cmd_seq_++;
    c.drone_id = id_;
    c.mode = static_cast<int8_t>(out.command_mode);
    c.thrust_N = out.setpoint.thrust_N;
    c.q_sp_WB[0] = out.setpoint.q_sp_WB.w();
    c.q_sp_WB[1] = out.setpoint.q_sp_WB.x();
    c.q_sp_WB[2] = out.setpoint.q_sp_WB.y();
    c.q_sp_WB[3] = out.setpoint.q_sp_WB.z();
    c.yaw_rate_sp = out.setpoint.yaw_rate_sp_rad_s;
    put(c.a_des_W, out.a_des_W);
    put(c.v_des_W, out.v_des_W);
    bus_->publish(bridge::commandChannel(id_), c);
  }
}

SequenceCounts AgentNode::neighbourPoseCounts() const {
  SequenceCounts total;
  for (const auto& [j, n] : neighbours_) total += n.seqs.counts();
  return total;
}

void AgentNode::publishStatus(int8_t state, const std::string& detail) {
  swarmmsg::agent_status_t s{};
  s.utime = toUtime(last_computed_tick_ < 0 ? 0.0 : last_computed_tick_ * spec_.timing.dt_control_s);
  s.wall_utime = bridge::wallNowUs();
  s.agent_id = id_;
  s.role = static_cast<int8_t>(brain_->actingRole());
  s.state = state;
  s.pid = static_cast<int32_t>(getpid());
  s.ticks = stats_.ticks;
  s.deadline_misses = stats_.deadline_misses;
  s.deadlines_skipped = stats_.deadlines_skipped;
  s.tick_rate_hz = static_cast<float>(stats_.tickRateHz());
  s.period_mean_us = static_cast<float>(stats_.period_us.mean());
  s.period_p99_us = static_cast<float>(stats_.period_us.percentile(0.99));
  s.period_max_us = static_cast<float>(stats_.period_us.max());
  s.lateness_p50_us = static_cast<float>(stats_.lateness_us.percentile(0.5));
  s.lateness_p99_us = static_cast<float>(stats_.lateness_us.percentile(0.99));
  s.lateness_max_us = static_cast<float>(stats_.lateness_us.max());
  s.compute_mean_us = static_cast<float>(stats_.compute_us.mean());
  s.compute_max_us = static_cast<float>(stats_.compute_us.max());
  const bridge::BusCounters& c = bus_->counters();
  s.msgs_received = c.received;
  s.msgs_sent = c.sent + 1;  // this status message included
  s.msgs_publish_failed = c.publish_failed;
  s.msgs_rejected = c.rejectedTotal();
  const SequenceCounts poses = neighbourPoseCounts();
  s.msgs_lost = poses.lost;
  s.msgs_late = poses.late;
  s.msgs_duplicate = poses.duplicate;
  s.barrier_timeouts = barrier_timeouts_;
  s.stale_neighbours = stale_neighbours_;
  s.detail = detail;
  bus_->publish(bridge::statusChannel(id_), s);
  last_status_ns_ = bridge::monoNowNs();
  last_state_ = state;
}

void AgentNode::maybeStatus(int8_t state) {
  if (state != last_state_ || bridge::monoNowNs() - last_status_ns_ >= kStatusPeriodNs) publishStatus(state, "");
}

int AgentNode::run() {
  const std::string& rt = realtime_;
  if (opt_.verbose)
    std::cerr << "swarm-agent " << id_ << ": " << scenario::toString(brain_->configuredRole()) << ", "
              << brain_->neighbourIds().size() << " neighbours, " << rt << "\n";
  // Ready: subscribed and announced. Say so until the simulator starts.
  while (!bridge::stopRequested() && newestSimTick() < 0 && !run_ended_) {
    publishStatus(swarmmsg::agent_status_t::STATE_READY, rt);
    bus_->handleUntil(bridge::monoNowNs() + kStatusPeriodNs, [&] { return bridge::stopRequested() || newestSimTick() >= 0; });
  }
  const int64_t period_ns = static_cast<int64_t>(std::llround(spec_.timing.dt_control_s * 1e9));
  int64_t deadline = bridge::monoNowNs();
  int64_t sim_lost_since = -1;
  int rc = 0;
  while (!bridge::stopRequested() && !run_ended_) {
    int64_t k = -1;
    int64_t wake = 0;
    if (spec_.lockstep) {
      const int64_t next = std::max(last_computed_tick_ + 1, newestSimTick());
      if (!waitLockstepInputs(next)) {
        if (run_ended_ || bridge::stopRequested()) break;
      } else {
        k = next;
        deadline = bridge::monoNowNs();
      }
      wake = bridge::monoNowNs();
    } else {
      bridge::sleepUntilMono(deadline);
      wake = bridge::monoNowNs();
      bus_->drain();
      // Real time: compute every period with the newest data, as an agent on
      // real hardware would; a period without new simulator data is counted.
      k = newestSimTick();
      if (k >= 0 && k <= last_computed_tick_) ++stale_inputs_;
    }
    // The simulator is gone: stop commanding, report, and exit if it stays away.
    if (simLost()) {
      if (sim_lost_since < 0) {
        sim_lost_since = bridge::monoNowNs();
        const int64_t silent_ms = (sim_lost_since - last_sim_msg_ns_) / 1'000'000;
        const std::string detail =
            "no simulator data for " + std::to_string(silent_ms) + " ms: not commanding";
        publishStatus(swarmmsg::agent_status_t::STATE_SIM_LOST, detail);
        std::cerr << "swarm-agent " << id_ << ": simulator lost (" << detail << ")\n";
      }
      if (bridge::monoNowNs() - sim_lost_since > static_cast<int64_t>(spec_.timing.sim_lost_exit_s * 1e9)) {
        rc = 3;
        break;
      }
      if (spec_.lockstep) bus_->handleUntil(bridge::monoNowNs() + period_ns);
      else deadline += period_ns;
      continue;
    }
    if (sim_lost_since >= 0) {
      const std::string detail = "simulator data again after " +
                                 std::to_string((bridge::monoNowNs() - sim_lost_since) / 1'000'000) +
                                 " ms without: commanding";
      publishStatus(swarmmsg::agent_status_t::STATE_RUNNING, detail);
      std::cerr << "swarm-agent " << id_ << ": " << detail << "\n";
      sim_lost_since = -1;
    }
    if (k >= 0 && listeningForFormation(k)) {
      // A pilot restarted mid-run listens before its first step, so that it
      // joins a formation a successor already flies (brain: first step with
      // foreign parameters -> leader) instead of splitting it.
      if (spec_.lockstep) bus_->handleUntil(bridge::monoNowNs() + period_ns, [&] { return have_affine_; });
      else deadline += period_ns;
      continue;
    }
    if (k >= 0) {
      // Time of this step: the newest data's, plus (real time) how long ago it
      // arrived, so time advances every period even without new data.
      double t = k * spec_.timing.dt_control_s;
      if (!spec_.lockstep)
        t += std::clamp((bridge::monoNowNs() - newest_arrival_ns_) * 1e-9, 0.0, 2 * spec_.timing.dt_control_s);
      const double dt = last_computed_tick_ < 0 ? spec_.timing.dt_control_s : std::max(1e-4, t - last_t_s_);
      last_t_s_ = t;
      const autonomy::Outputs out = brain_->step(gatherInputs(k, t, dt));
      publishOutputs(out, k, t);
      last_computed_tick_ = k;
      reportChanges(k);
    }
    const int64_t done = bridge::monoNowNs();
    // After an overrun the loop skips the periods already over rather than
    // bursting; LoopStats counts each of them as a miss.
    if (spec_.lockstep) stats_.recordUnpaced(wake, done);
    else deadline = stats_.recordPeriodic(deadline, wake, done, period_ns);
    maybeStatus(swarmmsg::agent_status_t::STATE_RUNNING);
  }
  publishStatus(swarmmsg::agent_status_t::STATE_DONE,
                rc == 3 ? "simulator lost" : (run_ended_ ? "run ended" : "stopped by signal"));
  if (opt_.verbose || rc != 0)
    std::cerr << "swarm-agent " << id_ << ": " << stats_.ticks << " ticks, " << stats_.deadline_misses
              << " deadline misses (" << stats_.deadlines_skipped << " periods skipped), "
              << bus_->counters().rejectedTotal() << " messages rejected, " << neighbourPoseCounts().lost << " lost, "
              << barrier_timeouts_ << " barrier timeouts\n";
  if (rc == 0 && bridge::stopRequested() && !run_ended_) rc = 130;
  return rc;
}

}  // namespace swarm::agent
