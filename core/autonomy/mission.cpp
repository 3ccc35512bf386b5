#include "autonomy/mission.hpp"

#include <algorithm>

namespace swarm::autonomy {

MissionPath::MissionPath(std::vector<Eigen::Vector3d> waypoints_W, double cruise_speed_mps, double waypoint_radius_m,
                         double approach_gain_per_s, int dimension, double max_accel_mps2)
    : waypoints_(std::move(waypoints_W)),
      cruise_mps_(cruise_speed_mps),
      radius_m_(waypoint_radius_m),
      gain_(approach_gain_per_s),
      max_accel_(max_accel_mps2),
      dimension_(dimension) {}

Eigen::Vector3d MissionPath::flat(const Eigen::Vector3d& v) const {
  return dimension_ == 2 ? Eigen::Vector3d(v.x(), v.y(), 0.0) : v;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> MissionPath::segment() const {
  if (waypoints_.empty()) return {start_W_, start_W_};
  const Eigen::Vector3d from = index_ > 0 ? waypoints_[index_ - 1] : start_W_;
  return {from, waypoints_[index_]};
}

Eigen::Vector3d MissionPath::velocity(const Eigen::Vector3d& p_W, double dt_s) {
  if (!has_start_) {
    start_W_ = p_W;
    has_start_ = true;
  }
  const Eigen::Vector3d want = raw(p_W);
  Eigen::Vector3d dv = want - v_prev_;
  const double max_dv = max_accel_ * std::max(0.0, dt_s);
  if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
  v_prev_ += dv;
  return v_prev_;
}

Eigen::Vector3d MissionPath::raw(const Eigen::Vector3d& p_W) {
  if (waypoints_.empty()) return Eigen::Vector3d::Zero();
  // Pass intermediate waypoints without stopping: switch inside the radius.
  while (index_ + 1 < waypoints_.size() && flat(waypoints_[index_] - p_W).norm() < radius_m_) ++index_;
  const Eigen::Vector3d to = flat(waypoints_[index_] - p_W);
  const double dist = to.norm();
  if (index_ + 1 >= waypoints_.size()) {
    if (dist < radius_m_) reached_last_ = true;
    // Into the last waypoint: proportional approach, capped at cruise speed.
    const double speed = std::min(cruise_mps_, gain_ * dist);
    return dist > 1e-9 ? Eigen::Vector3d(to / dist * speed) : Eigen::Vector3d::Zero();
  }
  return dist > 1e-9 ? Eigen::Vector3d(to / dist * cruise_mps_) : Eigen::Vector3d::Zero();
}

void MissionPath::resumeFrom(const Eigen::Vector3d& p_W) {
  if (waypoints_.size() < 2) {
    index_ = 0;
    return;
  }
  double best = 1e300;
  size_t best_end = 1;
  for (size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    const Eigen::Vector3d a = flat(waypoints_[i]), b = flat(waypoints_[i + 1]), p = flat(p_W);
    const Eigen::Vector3d ab = b - a;
    const double u = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (a + u * ab - p).norm();
    if (d < best) {
      best = d;
      best_end = i + 1;
    }
  }
  index_ = best_end;
  reached_last_ = false;
}

}  // namespace swarm::autonomy
