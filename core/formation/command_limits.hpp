// Shared output stage of the control laws: dimension masking and speed /
// acceleration limits, so that every law saturates the same way.
#pragma once

#include <Eigen/Core>

namespace swarm::formation {

/// What a control law commands for the next step, in W.
struct ControlOutput {
  Eigen::Vector3d v_cmd_W = Eigen::Vector3d::Zero();  // [m/s] velocity set-point
  Eigen::Vector3d a_cmd_W = Eigen::Vector3d::Zero();  // [m/s^2] acceleration (feed-forward or command)
  // The robust term (-k sat(e/phi)) inside the command, [m/s] for the velocity
  // laws, [m/s^2] for the acceleration law: it answers this drone's own
  // disturbance, so neighbours do not feed it forward (see brain.cpp).
  Eigen::Vector3d robust_W = Eigen::Vector3d::Zero();
};

/// dt_s is clamped to this range; a non-finite dt counts as the smallest [s].
constexpr double kMinStep_s = 1e-4;
constexpr double kMaxStep_s = 0.5;
double clampStep(double dt_s);

/// Zeroes the coordinates a `dimension`-D formation does not control (z in 2D).
Eigen::Vector3d maskToDimension(const Eigen::Vector3d& v, int dimension);

/// v scaled down to norm <= limit (unchanged when already within).
Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double limit);

/// Robust term direction: sign(e) per coordinate, softened to e / phi inside
/// the boundary layer |e| < phi (phi = 0: the pure sign of the paper).
Eigen::Vector3d saturatedSign(const Eigen::Vector3d& e, double boundary_layer_m);

/// Single-integrator output: the desired velocity limited to max_speed, then
/// rate-limited from the previous command by max_accel * dt; a_cmd is that rate.
ControlOutput limitVelocityCommand(const Eigen::Vector3d& v_desired_W, const Eigen::Vector3d& v_previous_W,
                                   double max_speed_mps, double max_accel_mps2, double dt_s);

/// Double-integrator output: the acceleration limited to max_accel and reduced
/// so that v_i + a dt stays within max_speed; v_cmd = v_i + a dt.
ControlOutput limitAccelerationCommand(const Eigen::Vector3d& a_desired_W, const Eigen::Vector3d& v_i_W,
                                       double max_speed_mps, double max_accel_mps2, double dt_s);

}  // namespace swarm::formation
