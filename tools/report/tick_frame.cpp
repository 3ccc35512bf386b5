#include "tick_frame.hpp"

#include <Eigen/Dense>

#include "formation/wing_span.hpp"

namespace swarm::report {

const Eigen::Vector3d* TickFrame::position(int id) const {
  if (const auto s = states.find(id); s != states.end()) return &s->second.p_W;
  if (const auto p = poses.find(id); p != poses.end()) return &p->second.p_W;
  return nullptr;
}

const Eigen::Vector3d* TickFrame::velocity(int id) const {
  if (const auto s = states.find(id); s != states.end()) return &s->second.v_W;
  if (const auto p = poses.find(id); p != poses.end()) return &p->second.v_W;
  return nullptr;
}

void evaluateFrame(TickFrame& frame, const RunDescription* run, const std::optional<AffineMap>& affine) {
  frame.affine = affine;
  for (const auto& [id, pose] : frame.poses) {
    if (pose.flags & kFlagAvoiding) frame.avoiding = true;
    if (pose.flags & kFlagReconfiguring) frame.reconfiguring = true;
  }
  std::vector<Eigen::Vector3d> p_drones, v_drones;
  for (const auto& [id, s] : frame.states) {
    p_drones.push_back(s.p_W);
    v_drones.push_back(s.v_W);
  }
  frame.wing_span_m = formation::wingSpan(p_drones, v_drones).value_or(kNaN);

  // Closest pair of drone centres: O(N^2) is ~5000 pairs at 100 drones, cheap next to I/O.
  for (auto a = frame.states.begin(); a != frame.states.end(); ++a) {
    const DroneSample& sa = a->second;
    if (std::isfinite(sa.clearance_m) && !(sa.clearance_m >= frame.min_clearance_m)) {
      frame.min_clearance_m = sa.clearance_m;
      frame.min_clearance_id = a->first;
    }
    for (auto b = std::next(a); b != frame.states.end(); ++b) {
      const double d = (sa.p_W - b->second.p_W).norm();
      for (const auto& [self, other] : {std::make_pair(a->first, b->first), std::make_pair(b->first, a->first)}) {
        TickFrame::Nearest& n = frame.nearest_drone[self];
        if (!(d >= n.distance_m)) n = TickFrame::Nearest{d, other};
      }
      if (!(d >= frame.min_interdrone_m)) {
        frame.min_interdrone_m = d;
        frame.min_pair_a = a->first;
        frame.min_pair_b = b->first;
      }
    }
  }

  if (!run || !affine) return;
  std::vector<double> follower_errors;
  bool followers_complete = true;
  for (const auto& [id, agent] : run->agents) {
    frame.targets_W[id] = targetPosition(*affine, agent.nominal_r, run->altitude_m);
    // Physical drones are judged by ground truth only; a pose is what the agent believes.
    const Eigen::Vector3d* p = nullptr;
    if (isPhysicalRole(agent.role)) {
      if (const auto s = frame.states.find(id); s != frame.states.end()) p = &s->second.p_W;
    } else if (const auto q = frame.poses.find(id); q != frame.poses.end()) {
      p = &q->second.p_W;
    }
    if (!p) {
      if (agent.role == kRoleFollower) followers_complete = false;
      continue;
    }
    const double e = trackingError(*affine, agent.nominal_r, *p);
    frame.tracking_error_m[id] = e;
    if (agent.role == kRoleFollower) follower_errors.push_back(e);
  }
  if (followers_complete && !follower_errors.empty()) frame.formation_error_m = stackedNorm(follower_errors);
}

}  // namespace swarm::report
