#include "run_accumulator.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "message_conversion.hpp"

namespace swarm::report {
namespace {

int64_t toUs(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

void keepMin(std::optional<double>& slot, double v) {
  if (std::isfinite(v) && (!slot || v < *slot)) slot = v;
}
void keepMax(std::optional<double>& slot, double v) {
  if (std::isfinite(v) && (!slot || v > *slot)) slot = v;
}

// The recording's own view of a per-sender counter (tick or seq): holes are
// lost, a number read after a later one is late, a repeat is a duplicate.
void countSeq(SequenceTracker& t, int64_t seq, std::optional<int64_t> tick, int64_t& lost, DroneMetrics& m) {
  const SequenceCounts d = t.observeChange(seq, tick);
  lost += d.lost;
  m.observed_late += d.late;
  m.observed_duplicate += d.duplicate;
}

void stampFrame(TickFrame& f, int64_t tick, int64_t utime) {
  f.tick = tick;
  f.utime = utime;
}

}  // namespace

RunAccumulator::RunAccumulator(AccumulatorOptions options)
    : opt_(options), frames_(options.frame_lag_ticks, &stampFrame) {}

void RunAccumulator::attach(logio::RunHandlers& d) {
  d.on_run_info = [this](const swarmmsg::run_info_t& m, int64_t) { onRunInfo(m); };
  d.on_state = [this](const swarmmsg::drone_state_t& m, int64_t) { onState(m); };
  d.on_pose = [this](const swarmmsg::agent_pose_t& m, int64_t) { onPose(m); };
  d.on_range = [this](const swarmmsg::range_scan_t& m, int64_t) { onRange(m); };
  d.on_affine = [this](const swarmmsg::affine_t& m, int64_t) { onAffine(m); };
  d.on_tick = [this](const swarmmsg::sim_tick_t& m, int64_t) { onTick(m); };
  d.on_status = [this](const swarmmsg::agent_status_t& m, int64_t) { onStatus(m); };
  d.on_event = [this](const swarmmsg::sim_event_t& m, int64_t) { onEvent(m); };
  d.on_sim_status = [this](const swarmmsg::sim_status_t& m, int64_t) { onSimStatus(m); };
}

double RunAccumulator::holdS() const {
  if (opt_.hold_s) return *opt_.hold_s;
  if (run_ && run_->metrics_hold_s) return *run_->metrics_hold_s;
  return kDefaultHoldS;
}

double RunAccumulator::toleranceM() const {
  if (opt_.tolerance_m) return *opt_.tolerance_m;
  return run_ ? run_->tolerance_m : 0.0;
}

RunAccumulator::AgentTrack& RunAccumulator::agent(int id) {
  AgentTrack& t = tracks_[id];
  t.m.id = id;
  return t;
}

void RunAccumulator::onRunInfo(const swarmmsg::run_info_t& m) {
  ++m_.ingest.run_info_messages;
  RunDescription d = describeRun(m);
  // A damaged run_info would set dt and roles for everything that follows: check it first.
  bool sane = (m.dimension == 2 || m.dimension == 3) && m.dt_control_s > 0 && m.dt_control_s <= 1.0 &&
              std::isfinite(m.tolerance_m) && m.tolerance_m >= 0 && std::isfinite(m.altitude_m) &&
              !d.agents.empty() && static_cast<int32_t>(d.agents.size()) == m.num_agents;
  for (const auto& [id, a] : d.agents)
    sane = sane && id >= 1 && a.nominal_r.allFinite() && a.role >= kRolePilot && a.role <= kRoleFollower;
  if (!sane) {
    ++m_.ingest.implausible_messages;
    return;
  }
  if (!run_) {
    run_ = std::move(d);
    flush(false);
  } else if (!run_->sameRun(d)) {
    ++m_.ingest.run_info_changes;
  }
}

bool RunAccumulator::plausible(int64_t tick, int64_t utime) const {
  if (tick < 0 || utime < 0) return false;
  const double dt_s = run_ && run_->dt_control_s > 0 ? run_->dt_control_s : dt_from_ticks_s_;
  if (dt_s > 0) {
    const double expected_us = static_cast<double>(tick) * dt_s * 1e6;
    // Three ticks: the agents' real-time loop stamps up to 2 dt past the tick (agent_node.cpp).
    if (std::fabs(static_cast<double>(utime) - expected_us) > 3 * dt_s * 1e6) return false;
  }
  return !newest_tick_ || tick - *newest_tick_ <= opt_.max_tick_jump;
}

bool RunAccumulator::accept(int id, bool finite, int64_t tick, int64_t utime) {
  // Ids are 1-based everywhere (and RunDecoder does not compare negative ids with the channel).
  if (id >= 1 && finite && plausible(tick, utime)) return true;
  ++m_.ingest.implausible_messages;
  return false;
}

TickFrame* RunAccumulator::frameFor(int64_t tick, int64_t utime) {
  newest_tick_ = std::max(tick, newest_tick_.value_or(tick));
  TickFrame* f = frames_.frameFor(tick, utime);
  if (!f) ++m_.ingest.late_messages;
  return f;
}

void RunAccumulator::onState(const swarmmsg::drone_state_t& m) {
  const DroneSample sample = droneSampleOf(m);
  if (!accept(m.drone_id, sample.p_W.allFinite() && sample.v_W.allFinite(), m.tick, m.utime)) return;
  AgentTrack& t = agent(m.drone_id);
  countSeq(t.state_ticks, m.tick, std::nullopt, t.m.observed_state_gaps, t.m);
  store(m.tick, m.utime, &TickFrame::states, m.drone_id, sample);
}

void RunAccumulator::onPose(const swarmmsg::agent_pose_t& m) {
  const PoseSample sample = poseSampleOf(m);
  const bool finite = sample.p_W.allFinite() && sample.v_W.allFinite() && sample.a_W.allFinite();
  if (!accept(m.agent_id, finite, m.tick, m.utime)) return;
  AgentTrack& t = agent(m.agent_id);
  countSeq(t.pose_seqs, m.seq, m.tick, t.m.observed_pose_gaps, t.m);
  store(m.tick, m.utime, &TickFrame::poses, m.agent_id, sample);
}

void RunAccumulator::onRange(const swarmmsg::range_scan_t& m) {
  if (accept(m.drone_id, true, m.tick, m.utime)) store(m.tick, m.utime, &TickFrame::ranges, m.drone_id, rangeSampleOf(m));
}

void RunAccumulator::onTick(const swarmmsg::sim_tick_t& m) {
  if (!accept(1, m.dt_control_us >= 0, m.tick, m.utime)) return;
  if (m.dt_control_us > 0 && dt_from_ticks_s_ == 0.0) dt_from_ticks_s_ = m.dt_control_us * 1e-6;
  frameFor(m.tick, m.utime);
  flush(false);
}

void RunAccumulator::onAffine(const swarmmsg::affine_t& m) {
  const AffineMap a = affineOf(m, run_ ? run_->dimension : 2);
  if (accept(1, a.A.allFinite() && a.b.allFinite(), m.tick, m.utime)) affines_[m.tick] = a;
}

void RunAccumulator::onStatus(const swarmmsg::agent_status_t& m) {
  if (!accept(m.agent_id, true, 0, 0)) return;  // status utime is not bound to a tick
  status_.add(m.agent_id, m.pid, m.utime, countersOf(m));
  AgentTrack& t = agent(m.agent_id);
  if (t.m.role == kRoleUnknown) t.m.role = m.role;
}

void RunAccumulator::onEvent(const swarmmsg::sim_event_t& m) {
  if (!accept(std::max(m.drone_id, 1), std::isfinite(m.value), m.tick, m.utime)) return;
  SimEvent e{m.utime, m.tick, m.kind, m.drone_id, m.other_id, Eigen::Vector3d(m.p_W[0], m.p_W[1], m.p_W[2]),
             m.value, m.detail};
  m_.events.push_back(e);
  if (m.kind == swarmmsg::sim_event_t::KIND_COLLISION_OBSTACLE || m.kind == swarmmsg::sim_event_t::KIND_COLLISION_DRONE) {
    const ContactKind kind =
        m.kind == swarmmsg::sim_event_t::KIND_COLLISION_DRONE ? ContactKind::kDrone : ContactKind::kObstacle;
    contacts_.push_back(ContactEvent{kind, m.tick, m.utime, m.drone_id, m.other_id, e.p_W, m.value});
  }
  if (m.kind == swarmmsg::sim_event_t::KIND_FAILSAFE_HOVER || m.kind == swarmmsg::sim_event_t::KIND_FAILSAFE_LAND)
    ++agent(m.drone_id).m.failsafe_events;
}

void RunAccumulator::onSimStatus(const swarmmsg::sim_status_t& m) {
  if (!m_.sim.seen || m.tick >= m_.sim.tick) m_.sim = simCountersOf(m);  // keep the latest
}

std::optional<AffineMap> RunAccumulator::affineFor(int64_t tick) {
  auto it = affines_.upper_bound(tick);
  if (it == affines_.begin()) return std::nullopt;
  --it;
  const AffineMap a = it->second;
  affines_.erase(affines_.begin(), it);  // later ticks never need older parameters
  return a;
}

void RunAccumulator::flush(bool all) {
  // Held back while run_info is unknown (up to max_pending_ticks), so a late joiner still has the formation.
  frames_.releaseWhile(
      [&] {
        return all || (run_ ? frames_.frontSettled()
                            : static_cast<int64_t>(frames_.pending()) > opt_.max_pending_ticks);
      },
      [&](TickFrame&& frame) { evaluate(frame); });
}

void RunAccumulator::evaluate(TickFrame& frame) {
  const std::optional<AffineMap> affine = affineFor(frame.tick);
  evaluateFrame(frame, run_ ? &*run_ : nullptr, affine);
  if (run_ && !affine && !(frame.states.empty() && frame.poses.empty())) ++m_.ingest.ticks_without_affine;
  if (run_ && affine && !run_->followerIds().empty() && std::isnan(frame.formation_error_m))
    ++m_.ingest.incomplete_ticks;
  track(frame);
  if (!observers_begun_) {
    for (FrameObserver* o : observers_) o->begin(run_ ? &*run_ : nullptr);
    observers_begun_ = true;
  }
  for (FrameObserver* o : observers_) o->onFrame(frame);
}

void RunAccumulator::track(const TickFrame& f) {
  if (f.states.empty() && f.poses.empty()) return;  // a bare sim_tick_t says nothing about the swarm
  ++m_.ticks;
  if (!m_.first_utime) m_.first_utime = f.utime;
  m_.last_utime = std::max(f.utime, m_.last_utime.value_or(f.utime));

  if (std::isfinite(f.min_interdrone_m) && !(f.min_interdrone_m >= m_.min_interdrone_m.value_or(INFINITY))) {
    m_.min_interdrone_m = f.min_interdrone_m;
    m_.min_interdrone_a = f.min_pair_a;
    m_.min_interdrone_b = f.min_pair_b;
    m_.min_interdrone_utime = f.utime;
  }
  if (std::isfinite(f.min_clearance_m) && !(f.min_clearance_m >= m_.min_clearance_m.value_or(INFINITY))) {
    m_.min_clearance_m = f.min_clearance_m;
    m_.min_clearance_id = f.min_clearance_id;
    m_.min_clearance_utime = f.utime;
  }
  if (std::isfinite(f.formation_error_m)) {
    error_series_.push_back(ErrorSample{f.utime, f.formation_error_m});
    if (!m_.formation_error_max_m || f.formation_error_m > *m_.formation_error_max_m) {
      m_.formation_error_max_m = f.formation_error_m;
      m_.formation_error_max_utime = f.utime;
    }
    m_.formation_error_final_m = f.formation_error_m;
  }
  if (f.reconfiguring) ++m_.reconfiguring_ticks;
  if (std::isfinite(f.wing_span_m)) wing_span_series_.emplace_back(f.utime, f.wing_span_m);
  if (f.avoiding) {
    avoiding_utimes_.push_back(f.utime);
    std::set<int>& who = avoiding_agents_[f.utime];
    for (const auto& [id, pose] : f.poses)
      if (pose.flags & kFlagAvoiding) who.insert(id);
  }

  std::set<int> ids;
  for (const auto& [id, s] : f.states) ids.insert(id);
  for (const auto& [id, p] : f.poses) ids.insert(id);
  for (const int id : ids) {
    AgentTrack& t = agent(id);
    DroneMetrics& d = t.m;
    ++d.samples;
    const auto state = f.states.find(id);
    const auto pose = f.poses.find(id);
    if (pose != f.poses.end()) {
      if (d.role == kRoleUnknown) d.role = pose->second.role;
      keepMax(d.max_accel_cmd_m_s2, pose->second.a_W.norm());
      if (pose->second.flags & kFlagAvoiding) ++d.avoiding_ticks;
      if (pose->second.flags & kFlagReconfiguring) ++d.reconfiguring_ticks;
    }
    if (state != f.states.end()) {
      d.physical = true;
      keepMin(d.min_clearance_m, state->second.clearance_m);
      if (state->second.collided) ++d.collided_ticks;
      if (const auto n = f.nearest_drone.find(id); n != f.nearest_drone.end() &&
                                                   !(n->second.distance_m >= d.min_distance_to_drone_m.value_or(INFINITY))) {
        d.min_distance_to_drone_m = n->second.distance_m;
        d.nearest_drone_id = n->second.other_id;
      }
    }
    const Eigen::Vector3d& p = *f.position(id);
    keepMax(d.max_speed_m_s, f.velocity(id)->norm());
    if (t.last_p_W) d.path_length_m += (p - *t.last_p_W).norm();
    t.last_p_W = p;
    if (!m_.has_extent) {
      m_.extent_min_W = m_.extent_max_W = p;
      m_.has_extent = true;
    }
    m_.extent_min_W = m_.extent_min_W.cwiseMin(p);
    m_.extent_max_W = m_.extent_max_W.cwiseMax(p);
    if (const auto e = f.tracking_error_m.find(id); e != f.tracking_error_m.end()) {
      keepMax(d.max_tracking_error_m, e->second);
      d.final_tracking_error_m = e->second;
    }
  }
}

void RunAccumulator::analyseSeries(RunMetrics& out) const {
  const double tol = out.tolerance_m;
  const int64_t hold_us = toUs(out.hold_s);
  if (tol > 0) out.convergence_utime = firstSettledTime(error_series_, tol, hold_us);
  if (out.convergence_utime) {
    double sum = 0.0;
    int64_t n = 0;
    for (const ErrorSample& s : error_series_)
      if (s.utime >= *out.convergence_utime) {
        keepMax(out.formation_error_max_after_convergence_m, s.error_m);
        sum += s.error_m;
        ++n;
      }
    if (n > 0) out.formation_error_mean_after_convergence_m = sum / static_cast<double>(n);
  }

  // Consecutive flagged ticks are one tick apart: the gap allowed is on top of that.
  const double dt_s = run_ && run_->dt_control_s > 0 ? run_->dt_control_s : 0.01;
  for (const Interval& iv : groupEpisodes(avoiding_utimes_, toUs(opt_.avoidance_merge_gap_s + dt_s))) {
    AvoidanceEpisode ep;
    ep.start_utime = iv.start_utime;
    ep.end_utime = iv.end_utime;
    std::set<int> who;
    for (auto it = avoiding_agents_.lower_bound(iv.start_utime);
         it != avoiding_agents_.end() && it->first <= iv.end_utime; ++it)
      who.insert(it->second.begin(), it->second.end());
    ep.agents.assign(who.begin(), who.end());
    ep.peak_error_m = peakError(error_series_, iv);
    if (tol > 0) ep.recovered_utime = firstSettledTime(error_series_, tol, hold_us, iv.end_utime);
    const int64_t until = ep.recovered_utime.value_or(out.last_utime.value_or(iv.end_utime));
    ep.peak_error_until_recovered_m = peakError(error_series_, Interval{iv.start_utime, std::max(until, iv.end_utime)});
    out.avoidance.push_back(ep);
  }
  wingSpans(out);
}

void RunAccumulator::wingSpans(RunMetrics& out) const {
  if (!out.convergence_utime) return;
  std::vector<double> formed;
  for (const auto& [utime, span] : wing_span_series_) {
    if (utime < *out.convergence_utime) continue;
    const bool avoiding = std::any_of(out.avoidance.begin(), out.avoidance.end(), [&](const AvoidanceEpisode& ep) {
      return utime >= ep.start_utime && utime <= ep.end_utime;
    });
    if (!avoiding) {
      formed.push_back(span);
    } else if (!(span >= out.wing_span_min_avoiding_m.value_or(INFINITY))) {
      out.wing_span_min_avoiding_m = span;
      out.wing_span_min_utime = utime;
    }
  }
  if (formed.empty()) return;
  std::nth_element(formed.begin(), formed.begin() + formed.size() / 2, formed.end());
  out.wing_span_formed_m = formed[formed.size() / 2];
}

void RunAccumulator::fillPerDrone(RunMetrics& out) {
  if (run_)
    for (const auto& [id, a] : run_->agents) {
      AgentTrack& t = agent(id);
      t.m.role = a.role;
      t.m.physical = isPhysicalRole(a.role);
      t.m.in_run_info = true;
    }
  for (auto& [id, t] : tracks_) {
    t.m.counters = status_.agent(id);
    t.m.processes = status_.processes(id);
    for (const CollisionEpisode& c : out.collisions)
      if (c.drone_id == id || (c.kind == ContactKind::kDrone && c.other_id == id)) ++t.m.collisions;
    out.per_drone[id] = t.m;
  }
}

RunMetrics RunAccumulator::finish() {
  flush(true);
  if (!observers_begun_) {  // a run with no tick at all still gets (empty) outputs
    for (FrameObserver* o : observers_) o->begin(run_ ? &*run_ : nullptr);
    observers_begun_ = true;
  }
  RunMetrics out = std::move(m_);
  out.run = run_;
  out.hold_s = holdS();
  out.tolerance_m = toleranceM();
  out.formation_error_samples = static_cast<int64_t>(error_series_.size());
  out.collisions = collisionEpisodes(contacts_, opt_.collision_merge_ticks);
  analyseSeries(out);
  fillPerDrone(out);
  out.agent_totals = status_.total();

  if (run_) {
    out.agents = static_cast<int>(run_->agents.size());
    out.physical_drones = run_->physicalCount();
    out.followers = static_cast<int>(run_->followerIds().size());
  } else {
    out.agents = static_cast<int>(out.per_drone.size());
    for (const auto& [id, d] : out.per_drone) {
      out.physical_drones += d.physical ? 1 : 0;
      out.followers += d.role == kRoleFollower ? 1 : 0;
    }
  }

  auto warn = [&](const std::string& w) { out.warnings.push_back(w); };
  if (!run_) warn("no run_info_t read: roles, nominal shape and tolerance unknown, formation metrics unavailable");
  if (run_ && out.tolerance_m <= 0) warn("run_info tolerance_m is not positive: convergence not evaluated");
  if (run_ && out.ticks > 0 && out.ingest.ticks_without_affine == out.ticks)
    warn("no affine_t read: targets and formation error unavailable");
  if (out.ingest.run_info_changes > 0) warn("run_info_t changed during the log; the first one was used");
  if (out.ingest.implausible_messages > 0)
    warn(std::to_string(out.ingest.implausible_messages) +
         " message(s) decoded with impossible values (damaged data?) and were ignored");
  if (out.ingest.late_messages > 0)
    warn(std::to_string(out.ingest.late_messages) + " message(s) arrived after their tick was evaluated (ignored)");
  for (const auto& [id, d] : out.per_drone)
    if (run_ && !d.in_run_info) warn("agent " + std::to_string(id) + " is not in run_info_t");
  return out;
}

}  // namespace swarm::report
