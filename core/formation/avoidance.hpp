// Avoidance terms of section 3.1, rebuilt from the paper's descriptions (the
// extracted equations lost their signs). Each is added to the follower law's
// command (FollowerExtras::u_avoid_W): [m/s] with Theorems 1-3, read as [m/s^2]
// with the double integrator. d is a distance, n the unit vector from the other
// point to this drone, so a positive magnitude pushes away.
//
//  Obstacles (eqs. 14-15). For the closest point p_o of each obstacle h seen
//  within the sensing radius r_s:
//      u_h = k_o (1/d^2 - 1/r_s^2) n,   d = |p_i - p_o| < r_s,   u_o = sum_h u_h
//  It is 0 at d = r_s and grows as the drone closes in; d is clamped to
//  min_obstacle_distance_m so the term stays finite. Hit points of one obstacle:
//  range hits are sorted by beam index and consecutive hits whose beams are
//  adjacent (index gap <= max_beam_gap, across 0 for a 360-degree scanner) and
//  whose points are within cluster_gap_m form one group; only the group's closest
//  point counts, so a wall seen by 30 beams pushes once, not 30 times.
//
//  Drones on the other wing (eq. 16), within the sensing radius:
//      u_ij = k_c [g(max(d, r_a + m)) - g(r_s)] n,   g(x) = exp(-beta_c (x - r_a)) / (x - r_a)
//  The paper's g is a barrier at the warning radius r_a that decays
//  exponentially away from it. As printed it is singular at r_a and changes sign
//  inside, so here it is held at its value at r_a + m (collision_margin_m) for
//  every d below that (finite, still repulsive inside the warning area, at its
//  strongest), and shifted by g(r_s) so it vanishes continuously at r_s.
//  Optional (k_closing > 0, not in the paper): an extra k_closing * closing speed
//  along n while the two drones approach each other.
//
//  Drones on the same wing (eq. 17), within the sensing radius, hold the desired
//  distance d_ij (e.g. |A (r_i - r_j)|):
//      u_ij = -k_r (d - d_ij) / (beta_r + (d - r_a)^2) n
//  attractive when too far, repulsive when too close, strongest near r_a;
//  beta_r > 0 is the paper's smoothing factor that keeps it finite. It is zero at
//  d = d_ij, so it does not fight a formation that holds its shape.
//
// Only the first `dimension` coordinates act: a 2D formation at a fixed
// altitude measures distances in the x-y plane and never commands z.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "common/config.hpp"

namespace swarm::formation {

/// One range-sensor return: where the beam hit, and which beam it was.
struct RangeHit {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();  // [m]
  int beam = 0;                                       // beam index of the sensor
};

/// Another drone within sensing range.
struct NearbyDrone {
  int id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // [m/s] (closing-speed term)
  bool same_wing = false;                         // same wing: eq. 17, else eq. 16
  double desired_distance_m = 0.0;                // d_ij for eq. 17 [m]
};

struct AvoidanceGains {
  double sensing_radius_m = 2.0;          // r_s: obstacles and drones act within it (paper: 2 m)
  double k_obstacle = 0.2;                // k_o [m^3/s]
  double min_obstacle_distance_m = 0.1;   // [m] d is clamped here (eq. 14 stays finite)
  double cluster_gap_m = 0.3;             // [m] adjacent hit points closer than this: one obstacle
  int max_beam_gap = 1;                   // beams whose indices differ by <= this are adjacent
  int beams_per_revolution = 0;           // > 0: a 360-degree scanner, beam n-1 is adjacent to beam 0
  double k_collision = 0.1;               // k_c [m^2/s]
  double beta_collision_per_m = 2.0;      // beta_c [1/m]
  double warning_radius_m = 0.8;          // r_a [m], < sensing radius
  double collision_margin_m = 0.1;        // [m] barrier held constant below r_a + margin
  double k_closing = 0.0;                 // [-] extra repulsion per m/s of closing speed (0: paper)
  double k_reconfiguration = 0.5;         // k_r [m^2/s]
  double beta_reconfiguration_m2 = 1.0;   // beta_r [m^2] smoothing factor
};

/// Throws std::invalid_argument when the radii are inconsistent (r_a + margin < r_s needed) or a gain < 0.
void validateAvoidanceGains(const AvoidanceGains& gains);

/// Strict loader (all keys optional, defaults above, same names as the fields); unknown keys are
/// reported by the caller's finish(). Inconsistent radii are a ConfigError at warning_radius_m.
AvoidanceGains loadAvoidanceGains(const config::Node& map);

/// Eq. 14 for one obstacle point (0 when d >= r_s).
Eigen::Vector3d obstacleRepulsion(const AvoidanceGains& g, const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_obstacle,
                                  int dimension);
/// Eq. 16 for one drone on the other wing (0 when d >= r_s). `tie_sign` (+1 or -1) picks the
/// direction along x when the two positions coincide.
Eigen::Vector3d collisionRepulsion(const AvoidanceGains& g, const Eigen::Vector3d& p_i, const Eigen::Vector3d& v_i,
                                   const NearbyDrone& other, int dimension, double tie_sign);
/// Eq. 17 for one drone on the same wing (0 when d >= r_s).
Eigen::Vector3d reconfiguration(const AvoidanceGains& g, const Eigen::Vector3d& p_i, const NearbyDrone& other,
                                int dimension, double tie_sign);

/// The three terms for one drone; keeps scratch buffers so that compute() does not
/// allocate once they are large enough (reserved for `expected_hits`).
class AvoidanceTerms {
 public:
  struct Output {
    Eigen::Vector3d u_obstacle_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d u_collision_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d u_reconfiguration_W = Eigen::Vector3d::Zero();
    Eigen::Vector3d u_total_W = Eigen::Vector3d::Zero();  // sum of the three
    int obstacle_groups = 0;                              // obstacles counted by eq. 15
  };

  AvoidanceTerms(AvoidanceGains gains, int dimension, int self_id, int expected_hits = 256);

  /// p_i, v_i: own state [m], [m/s]; hits: this tick's range returns (any order; non-finite
  /// points are skipped); nearby: drones seen this tick (non-finite entries skipped);
  /// failed_W: the closest body points of drones that no longer fly themselves (a
  /// drone in failsafe does not give way), each an obstacle of its own.
  Output compute(const Eigen::Vector3d& p_i, const Eigen::Vector3d& v_i, const std::vector<RangeHit>& hits,
                 const std::vector<NearbyDrone>& nearby, const std::vector<Eigen::Vector3d>& failed_W = {});

  /// Closest point of each obstacle group of the last compute() (eq. 15's p_o,h).
  const std::vector<Eigen::Vector3d>& obstaclePoints() const { return closest_; }
  const AvoidanceGains& gains() const { return gains_; }

 private:
  struct Entry {
    int beam;
    Eigen::Vector3d point;  // masked to the dimension
    double distance_m;
  };
  int groupHits(const Eigen::Vector3d& p_i, const std::vector<RangeHit>& hits);

  AvoidanceGains gains_;
  int dimension_;
  int self_id_;
  std::vector<Entry> entries_;  // scratch: hits within r_s, sorted by beam
  std::vector<Eigen::Vector3d> closest_;
  std::vector<double> closest_distance_;
};

}  // namespace swarm::formation
