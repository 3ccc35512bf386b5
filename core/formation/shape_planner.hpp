// The leader side's choice of the formation's transformation from the
// environment (paper sections 4.1 and 5: "the formation transformation
// parameters are obtained from the flight environment"; Corollary 1). The
// acting pilot calls it once per tick with what its range sensor sees (and,
// for known obstacles, the world map it was given); it returns the shape
// A(t) with its first two derivatives and a cross-track offset of the route,
// both smooth (C1 with bounded acceleration), so the virtual leaders placed
// from the pilot and A(t) (section 3.2) carry the whole formation around the
// obstacle instead of each drone being pushed out of shape by it.
//
// The decision, per tick, in the route's frame (d along the route, n to its
// left, horizontal): every obstacle point remembered and not yet passed by
// the drone it concerns forbids an interval of cross-track offsets c for the
// pilot: drone j (nominal offset o_j from the pilot under the candidate shape,
// along-track a_j, cross-track c_j) would come within R = body radius +
// clearance of point q when |c + c_j - q_c| < R. Candidates, in order of
// preference, until one leaves a free interval of offsets within max_offset:
//   1. the scripted shape (shift only: one-sided obstacles, paper 5.2, 5.5),
//   2. the shape contracted across the route by a factor down to min_width_scale
//      (the wings close in: obstacles on both sides, paper 5.3),
//   3. a file: a shear plus a scaling that puts the physical drones in one line
//      min_spacing_m apart along the route (a narrow passage, paper 5.4).
// The offset chosen is the free one nearest the route line within the free
// interval nearest the previous choice (so the formation does not switch sides).
// With nothing in the way the shape returns to the scripted one and the offset
// to 0. Only the physical drones count: virtual leaders have no body.
//
// Pure: no clock, no I/O; time enters as dt_s.
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "common/config.hpp"
#include "formation/affine.hpp"

namespace swarm::formation {

struct ShapePlannerConfig {
  bool enabled = false;
  double clearance_m = 0.6;         // [m] kept between a body's surface and an obstacle point
  double max_offset_m = 3.0;        // [m] largest cross-track shift of the route
  double min_width_scale = 0.3;     // [-] narrowest contraction across the route before a file is tried
  double width_step = 0.05;         // [-] contraction candidates are 1, 1 - step, ...
  double min_spacing_m = 1.6;       // [m] between physical drones' centres in a planned shape (a contraction
                                    //     keeps the scripted shape's spacing where that is smaller)
  double file_width_scale = 0.05;   // [-] what is left of the cross-track extent in a file
  double lookahead_m = 8.0;         // [m] along the route ahead of each drone, points that already count
  double forget_behind_m = 0.5;     // [m] a point this far behind the last drone is forgotten
  double merge_m = 0.15;            // [m] remembered points closer than this are one
  double sensed_extent_m = 30.0;    // [m] a sensed point is taken to continue this far along the route (once
                                    //     the pilot has moved aside it no longer sees the rest of the obstacle),
                                    //     until a beam that returned nothing crosses that continuation
  double response_time_s = 1.5;     // [s] time constant of the shape and offset changes
  double max_offset_rate_mps = 0.8; // [m/s] cross-track speed of the planned offset
  double max_shape_rate_per_s = 0.8;// [1/s] largest rate of an entry of A
  double cross_track_gain_per_s = 1.5; // [1/s] pilot: gain on the cross-track error to the planned line
  bool known_map = false;           // seed the memory with the world map's obstacles (known obstacles)
};

/// Strict loader: every key optional (names as the fields); unknown keys are reported by
/// the caller's finish().
ShapePlannerConfig loadShapePlannerConfig(const config::Node& map);

/// A 2D point of an obstacle in W (x, y; a 2D formation flies at one altitude).
using ObstaclePoint = Eigen::Vector2d;

class ShapePlanner {
 public:
  struct Plan {
    AffineState shape;      // A, A_dot, A_ddot (b, b_dot, b_ddot zero)
    double offset_m = 0.0;             // [m] cross-track offset of the route (to the left of d)
    double offset_rate_mps = 0.0;      // [m/s]
    double width_scale = 1.0;          // [-] the contraction chosen (1 none; file: file_width_scale)
    bool file = false;                 // the file shape was chosen
    bool blocked = false;              // no candidate was free: the last plan is held
  };

  /// nominal: every agent's nominal position; physical: whether agent id = k+1 has a body;
  /// pilot_id: the anchor; body_radius_m: of one drone.
  ShapePlanner(ShapePlannerConfig config, std::vector<Eigen::Vector3d> nominal, std::vector<bool> physical,
               int pilot_id, double body_radius_m);

  /// Adds known obstacle points (the world map), kept until passed like sensed ones.
  void addKnownPoints(const std::vector<ObstaclePoint>& points_W);

  /// One tick. scripted: the mission's shape at this time (A and derivatives); p_pilot_W:
  /// the pilot's position; route_from_W/route_to_W: the route segment flown (its line is
  /// where offset 0 lies); seen_W: obstacle points the pilot's sensor returned this tick;
  /// clear_ends_W: the far ends of the beams that returned nothing (the segment from the pilot
  /// to each is free: it ends the assumed continuation of a sensed obstacle it crosses).
  Plan update(const AffineState& scripted, const Eigen::Vector3d& p_pilot_W,
              const Eigen::Vector3d& route_from_W, const Eigen::Vector3d& route_to_W,
              const std::vector<ObstaclePoint>& seen_W, const std::vector<ObstaclePoint>& clear_ends_W, double dt_s);

  size_t rememberedPoints() const { return memory_.size(); }
  const ShapePlannerConfig& config() const { return config_; }

 private:
  struct Goal {
    Eigen::Matrix2d A_route = Eigen::Matrix2d::Identity();  // in (d, n) coordinates, applied to the scripted shape
    double offset_m = 0.0;
    double width_scale = 1.0;
    bool file = false;
  };
  bool choose(const Eigen::Matrix3d& A_scripted, const Eigen::Vector2d& d, const Eigen::Vector2d& n,
              const Eigen::Vector2d& origin, const Eigen::Vector2d& p_pilot, Goal& goal) const;
  bool freeOffset(const std::vector<Eigen::Vector2d>& offsets_dn, const Eigen::Vector2d& d, const Eigen::Vector2d& n,
                  const Eigen::Vector2d& origin, const Eigen::Vector2d& p_pilot, double& offset_m) const;
  void remember(const ObstaclePoint& q, double extent_m);
  void forget(const Eigen::Vector2d& d, const Eigen::Vector2d& p_pilot, double tail_m);
  void carve(const Eigen::Vector2d& d, const Eigen::Vector2d& n, const Eigen::Vector2d& p_pilot,
             const std::vector<ObstaclePoint>& clear_ends_W);
  Eigen::Matrix2d fileMatrix(const std::vector<Eigen::Vector2d>& offsets_dn) const;

  ShapePlannerConfig config_;
  std::vector<Eigen::Vector3d> nominal_;
  std::vector<bool> physical_;
  int pilot_id_;
  double body_radius_m_;
  struct Remembered {
    ObstaclePoint p_W;
    double extent_m;  // along the route beyond p_W that it is taken to cover
  };
  std::vector<Remembered> memory_;
  Goal goal_;
  bool started_ = false;
  // Second-order reference filters of the planned quantities.
  Eigen::Matrix2d M_ = Eigen::Matrix2d::Identity(), M_dot_ = Eigen::Matrix2d::Zero(), M_ddot_ = Eigen::Matrix2d::Zero();
  double c_ = 0.0, c_dot_ = 0.0;
};

}  // namespace swarm::formation
