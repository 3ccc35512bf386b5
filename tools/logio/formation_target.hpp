// Targets and tracking errors of the affine formation as the tools see them,
// p*_i = A r_i + b, through core/formation's own target function
// (formation::affineTarget), so a report, a rendered frame and the agents
// mean the same target. In a 2D formation only the upper-left 2x2 block of A
// and b[0..1] are used and only x, y are compared (the height is not part of
// the formation).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "formation/affine.hpp"
#include "swarmmsg/affine_t.hpp"

namespace swarm::logio {

struct AffineMap {
  int dimension = 2;                                 // 2 or 3
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();   // [-]
  Eigen::Vector3d b = Eigen::Vector3d::Zero();       // [m]
};

/// A and b of affine_t; `fallback_dimension` is used when the message's
/// dimension is neither 2 nor 3.
AffineMap affineOf(const swarmmsg::affine_t& m, int fallback_dimension);

/// The core's state for `map`: in 2D the 2x2 block of A and b.x, b.y, with
/// A's z row and column the identity's and b.z = 0 (affine.hpp's convention).
formation::AffineState affineStateOf(const AffineMap& map);

/// Target position p*_i [m] of an agent with nominal position r_i [m]. In 2D
/// the returned z is `z_2d_m` (the flight altitude), since A and b say nothing about it.
Eigen::Vector3d targetPosition(const AffineMap& map, const Eigen::Vector3d& r_i, double z_2d_m);

/// |p_i - p*_i| [m] over the first `dimension` coordinates.
double trackingError(const AffineMap& map, const Eigen::Vector3d& r_i, const Eigen::Vector3d& p_i);

/// Norm of the stacked error vector over the given per-agent errors [m]:
/// sqrt(sum e_i^2). Empty input gives 0.
double stackedNorm(const std::vector<double>& errors_m);

}  // namespace swarm::logio
