#include "autonomy/agent_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::autonomy {
namespace {

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

bool finiteAffine(const formation::AffineState& s) {
  return s.A.allFinite() && s.A_dot.allFinite() && s.A_ddot.allFinite() && s.b.allFinite() && s.b_dot.allFinite() &&
         s.b_ddot.allFinite();
}

// Messages larger than any sensor this project simulates are refused whole.
constexpr size_t kMaxBeams = 4096, kMaxNearby = 4096;

}  // namespace

int64_t toUtime(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e6)); }

template <typename M>
void AgentLoop::History<M>::push(const M& m) {
  for (int i = kSize - 1; i > 0; --i) ring[i] = ring[i - 1];
  ring[0] = m;
  count = std::min(count + 1, kSize);
}

template <typename M>
const M* AgentLoop::History<M>::atOrBefore(int64_t k) const {
  for (int i = 0; i < count; ++i)
    if (ring[i].tick <= k) return &ring[i];
  return nullptr;
}

AgentLoop::~AgentLoop() = default;

AgentLoop::AgentLoop(const scenario::ScenarioSpec& spec, const formation::StressDesign& stress,
                     const dynamics::Airframe& airframe, int id)
    : spec_(spec), id_(id) {
  if (id < 1 || id > spec_.numAgents())
    throw std::invalid_argument("--id " + std::to_string(id) + " is not in the formation (1.." +
                                std::to_string(spec_.numAgents()) + ")");
  brain_ = std::make_unique<AgentBrain>(spec_, stress, airframe, id_);
  for (int j : brain_->neighbourIds()) neighbours_[j];
}

bool AgentLoop::onSense(const simulation::DroneSense& m) {
  if (!physical() || m.drone_id != id_ || !finite3(m.p_W) || !finite3(m.v_W) ||
      !std::all_of(m.q_WB.begin(), m.q_WB.end(), [](double q) { return std::isfinite(q); }) ||
      (have_sense_ && m.tick < sense_.tick) || m.beams.size() > kMaxBeams || m.nearby.size() > kMaxNearby)
    return false;
  sense_ = m;
  have_sense_ = true;
  return true;
}

bool AgentLoop::onSimTick(int64_t tick, bool running) {
  if (have_tick_ && tick < sim_tick_) return false;
  sim_tick_ = tick;
  have_tick_ = true;
  if (!running) run_ended_ = true;
  return true;
}

bool AgentLoop::onAffine(const AffineMessage& m) {
  const std::vector<int>& sources = brain_->affineSources();
  if (std::find(sources.begin(), sources.end(), m.source_id) == sources.end() || !finiteAffine(m.s)) return false;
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
}

bool AgentLoop::onNeighbourPose(int j, const PoseMessage& m) {
  auto it = neighbours_.find(j);
  if (it == neighbours_.end()) return false;
  Neighbour& n = it->second;
  if (m.agent_id != j || !finite3(m.p_W) || !finite3(m.v_W) || !finite3(m.v_cmd_W) || !finite3(m.a_W)) return false;
  // Counted before the freshness check: a pose overtaken by a later one is
  // late (and not used), not lost.
  n.seqs.observe(m.seq, m.tick);
  if (n.seen && (m.tick < n.last.tick || (m.tick == n.last.tick && m.seq <= n.last.seq)))
    return false;  // stale, duplicated or replayed
  n.last = m;
  n.seen = true;
  n.history.push(m);
  return true;
}

int64_t AgentLoop::newestSimTick() const {
  if (physical()) return have_sense_ ? sense_.tick : -1;
  return have_tick_ ? sim_tick_ : -1;
}

bool AgentLoop::simLost(int64_t now_ns) const {
  if (last_sim_ns_ < 0) return false;  // not started yet
  // The loop looks once a control period (lockstep waits in slices of one),
  // and its status still has to reach the others: a silence threshold three
  // periods short of the timeout notices within it with a period to spare
  // for a late wake-up (measured with two: 84-103 ms on a loaded machine).
  // The simulator heartbeats at >= 20 Hz, so at the default 100 ms the 70 ms
  // threshold still spans more than one missed heartbeat.
  const double period_s = spec_.timing.dt_control_s;
  const double threshold_s = std::max(0.5 * spec_.timing.sim_lost_timeout_s, spec_.timing.sim_lost_timeout_s - 3 * period_s);
  return now_ns - last_sim_ns_ > static_cast<int64_t>(threshold_s * 1e9);
}

bool AgentLoop::listeningForFormation(int64_t k) {
  if (last_computed_tick_ >= 0 || brain_->configuredRole() != scenario::Role::Pilot || have_affine_) return false;
  if (first_seen_tick_ < 0) first_seen_tick_ = k;
  const double dt = spec_.timing.dt_control_s;
  // At the start of a run (t < pilot_lost_s) nobody else can be flying the
  // formation yet; later, wait up to pilot_lost_s for its parameters.
  return k * dt > spec_.timing.pilot_lost_s && (k - first_seen_tick_) * dt < spec_.timing.pilot_lost_s;
}

bool AgentLoop::neighboursIn(int64_t k) const {
  // Wait only for neighbours that are live: seen within the last few ticks.
  for (const auto& [j, n] : neighbours_)
    if (n.seen && n.last.tick >= k - 3 && n.last.tick < k - 1) return false;
  const scenario::Role r = brain_->actingRole();
  if (r != scenario::Role::Pilot && have_affine_ && affine_.tick >= k - 3 && affine_.tick < k - 1) return false;
  return true;
}

Inputs AgentLoop::inputsFor(int64_t k, double t_s, double dt_s) {
  Inputs in;
  in.tick = k;
  in.t_s = t_s;
  in.dt_s = dt_s;
  const int64_t stale_ticks = static_cast<int64_t>(std::llround(spec_.timing.neighbour_stale_s / spec_.timing.dt_control_s));
  const simulation::DroneSense& s = sense_;
  if (physical() && have_sense_) {
    in.own.valid = true;
    in.own.tick = s.tick;
    in.own.state.p_W = s.p_W;
    in.own.state.v_W = s.v_W;
    in.own.state.q_WB = Eigen::Quaterniond(s.q_WB[0], s.q_WB[1], s.q_WB[2], s.q_WB[3]).normalized();
    in.own.state.omega_B = s.omega_B;
    for (int i = 0; i < 4; ++i) in.own.state.motor_rad_s[i] = s.motor_rad_s[static_cast<size_t>(i)];
    in.own.a_W = s.a_W;
    in.own.airborne = s.p_W[2] > 0.05;
  }
  stale_neighbours_ = 0;
  stale_ids_.clear();
  const bool lockstep = spec_.lockstep;
  for (int j : brain_->neighbourIds()) {
    NeighbourPose np;
    np.id = j;
    const History<PoseMessage>& h = neighbours_[j].history;
    const PoseMessage* p = lockstep ? h.atOrBefore(k - 1) : h.newest();
    if (p) {
      np.tick = p->tick;
      np.p_W = p->p_W;
      np.v_W = p->v_W;
      np.v_cmd_W = p->v_cmd_W;
      np.a_W = p->a_W;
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
  const AffineMessage* aff = lockstep ? affine_history_.atOrBefore(k - 1) : (have_affine_ ? &affine_ : nullptr);
  if (aff) {
    in.affine.valid = k - aff->tick <= stale_ticks * 5;
    in.affine.source_id = aff->source_id;
    in.affine.tick = aff->tick;
    in.affine.t_s = aff->utime * 1e-6;
    in.affine.s = aff->s;
  }
  if (physical() && have_sense_ && s.tick <= k) {
    for (size_t b = 0; b < s.beams.size(); ++b) {
      const world::BeamReading& beam = s.beams[b];
      if (beam.status == world::beam_status::kHit) {
        if (beam.hit_W.allFinite())
          in.hits.push_back(formation::RangeHit{beam.hit_W.cast<double>(), static_cast<int>(b)});
      } else if (beam.status == world::beam_status::kNoReturn) {
        const Eigen::Vector3d end = s.origin_W + static_cast<double>(s.max_range_m) * beam.dir_W.cast<double>();
        if (end.allFinite()) in.clear_ends_W.push_back(end);
      }
    }
    for (const simulation::NearbySense& n : s.nearby) {
      SeenDrone d;
      d.id = n.id;
      d.p_W = n.p_W.cast<double>();
      d.v_W = n.v_W.cast<double>();
      if (d.p_W.allFinite() && d.v_W.allFinite()) in.nearby.push_back(d);
    }
  }
  return in;
}

StepMessages AgentLoop::step(int64_t k, double t_s, bool may_command) {
  const double dt = last_computed_tick_ < 0 ? spec_.timing.dt_control_s : std::max(1e-4, t_s - last_t_s_);
  last_t_s_ = t_s;
  StepMessages m;
  m.out = brain_->step(inputsFor(k, t_s, dt));
  const Outputs& out = m.out;
  const int64_t utime = toUtime(t_s);
  PoseMessage& pose = m.pose;
  pose.utime = utime;
  pose.tick = k;
  pose.seq = pose_seq_++;
  pose.agent_id = id_;
  pose.role = static_cast<int>(brain_->actingRole());
  pose.flags = (physical() && sense_.p_W[2] > 0.05 ? kPoseAirborne : 0) | (out.avoiding ? kPoseAvoiding : 0) |
               (out.degraded ? kPoseDegraded : 0) | (out.reconfiguring ? kPoseReconfiguring : 0);
  pose.p_W = out.p_W;
  pose.v_W = out.v_W;
  pose.v_cmd_W = out.v_cmd_W;
  pose.a_W = out.a_W;
  if (out.has_affine) {
    m.has_affine = true;
    AffineMessage& a = m.affine;
    a.utime = utime;
    a.tick = k;
    a.seq = affine_seq_++;
    a.source_id = id_;
    a.dimension = spec_.formation.dimension;
    a.s = out.affine;
    affine_ = a;  // the acting pilot uses its own parameters too
    have_affine_ = true;
    affine_history_.push(a);
  }
  if (out.has_command && may_command) {
    m.has_command = true;
    m.command_utime = utime;
    simulation::Command& c = m.command;
    c.tick = k;
    c.seq = cmd_seq_++;
    c.mode = out.command_mode;
    c.setpoint = out.setpoint;
    c.a_des_W = out.a_des_W;
    c.v_des_W = out.v_des_W;
  }
  last_computed_tick_ = k;
  return m;
}

std::string AgentLoop::changes(int64_t k) {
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
  return detail;
}

SequenceCounts AgentLoop::neighbourPoseCounts() const {
  SequenceCounts total;
  for (const auto& [j, n] : neighbours_) total += n.seqs.counts();
  return total;
}

}  // namespace swarm::autonomy
