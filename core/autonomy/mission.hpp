// The pilot's route: waypoints flown at the cruise speed after the take-off
// hold, slowing into the last one and holding it. Pure; the position is an
// argument.
#pragma once

#include <Eigen/Dense>

#include <utility>
#include <vector>

namespace swarm::autonomy {

class MissionPath {
 public:
  MissionPath() = default;
  /// `dimension` 2 ignores z when measuring distances (altitude is held apart).
  MissionPath(std::vector<Eigen::Vector3d> waypoints_W, double cruise_speed_mps, double waypoint_radius_m,
              double approach_gain_per_s, int dimension, double max_accel_mps2 = 1e9);

  /// Velocity along the route for a vehicle at p_W [m/s], changing by at most
  /// max_accel * dt_s from the previous call (a smooth start: the formation
  /// follows the pilot, so a velocity step would jolt it); advances the
  /// current waypoint when it is reached.
  Eigen::Vector3d velocity(const Eigen::Vector3d& p_W, double dt_s);
  /// Continues the route from p_W (a successor taking over mid-flight): aims
  /// at the end of the route segment closest to p_W.
  void resumeFrom(const Eigen::Vector3d& p_W);
  bool finished() const { return index_ + 1 >= waypoints_.size() && reached_last_; }
  size_t currentIndex() const { return index_; }
  /// The segment being flown, as (from, to): from the previous waypoint (or
  /// where the route was first asked for) to the current one.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> segment() const;
  const std::vector<Eigen::Vector3d>& waypoints() const { return waypoints_; }

 private:
  Eigen::Vector3d flat(const Eigen::Vector3d& v) const;
  std::vector<Eigen::Vector3d> waypoints_;
  double cruise_mps_ = 1.0, radius_m_ = 0.5, gain_ = 1.0, max_accel_ = 1e9;
  Eigen::Vector3d v_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d raw(const Eigen::Vector3d& p_W);
  int dimension_ = 2;
  size_t index_ = 0;
  bool reached_last_ = false;
  Eigen::Vector3d start_W_ = Eigen::Vector3d::Zero();
  bool has_start_ = false;
};

}  // namespace swarm::autonomy
