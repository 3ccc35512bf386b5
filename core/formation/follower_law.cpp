#include <cmath>
#include <stdexcept>
#include <string>

#include "formation/laws.hpp"

namespace swarm::formation {
namespace {

bool allFinite(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const std::vector<NeighbourState>& neighbours,
               const Eigen::Vector3d& p_star) {
  if (!p.allFinite() || !v.allFinite() || !p_star.allFinite()) return false;
  for (const NeighbourState& n : neighbours)
    if (!std::isfinite(n.weight) || !n.p_W.allFinite() || !n.v_W.allFinite() || !n.a_W.allFinite()) return false;
  return true;
}

void requirePositive(double v, const char* name) {
  if (!(v > 0.0)) throw std::invalid_argument(std::string("FollowerController: ") + name + " must be > 0");
}

}  // namespace

FollowerController::FollowerController(FollowerGains gains, int dimension, double gamma_i)
    : gains_(gains), dimension_(dimension), gamma_i_(gamma_i) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("FollowerController: dimension must be 2 or 3");
  requirePositive(gains.max_speed_mps, "max_speed_mps");
  requirePositive(gains.max_accel_mps2, "max_accel_mps2");
  if (gains.k_robust < 0.0 || gains.boundary_layer_m < 0.0)
    throw std::invalid_argument("FollowerController: k_robust and boundary_layer_m must be >= 0");
  if (gains.law == FollowerLaw::DoubleIntegrator) {
    requirePositive(gains.kp, "kp");
    requirePositive(gains.kv, "kv");
  } else {
    requirePositive(gains.alpha, "alpha");
  }
  if (gains.law == FollowerLaw::Theorem2) requirePositive(gains.beta, "beta");
  if (gains.law == FollowerLaw::Theorem3 || gains.law == FollowerLaw::DoubleIntegrator)
    requirePositive(gamma_i, "gamma_i (the follower's Omega_ii)");
}

void FollowerController::reset() {
  xi_.setZero();
  v_prev_W_.setZero();
  has_prev_ = false;
}

FollowerController::Output FollowerController::update(const Eigen::Vector3d& p_i, const Eigen::Vector3d& v_i,
                                                      const std::vector<NeighbourState>& neighbours,
                                                      const Eigen::Vector3d& p_star_i, double dt_s) {
  return update(p_i, v_i, neighbours, p_star_i, dt_s, FollowerExtras{});
}

FollowerController::Output FollowerController::update(const Eigen::Vector3d& p_i, const Eigen::Vector3d& v_i,
                                                      const std::vector<NeighbourState>& neighbours,
                                                      const Eigen::Vector3d& p_star_i, double dt_s,
                                                      const FollowerExtras& extras) {
  if (!allFinite(p_i, v_i, neighbours, p_star_i) || !extras.u_avoid_W.allFinite() ||
      (extras.v_star_W && !extras.v_star_W->allFinite()))
    return Output{};
  const double dt = clampStep(dt_s);
  const Eigen::Vector3d e_i = maskToDimension(p_i - p_star_i, dimension_);
  const Eigen::Vector3d v_own = maskToDimension(v_i, dimension_);
  const FollowerGains& g = gains_;

  // sum_j w_ij (p_i - p_j) = (Omega p)_i, the stress "force" on agent i.
  Eigen::Vector3d stress_sum = Eigen::Vector3d::Zero();
  for (const NeighbourState& n : neighbours) stress_sum += n.weight * (p_i - n.p_W);

  Eigen::Vector3d xi_next = xi_;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  Eigen::Vector3d robust = Eigen::Vector3d::Zero();
  switch (g.law) {
    case FollowerLaw::Theorem1:
      robust = -g.k_robust * saturatedSign(e_i, g.boundary_layer_m);
      u = -g.alpha * stress_sum + robust;
      break;
    case FollowerLaw::Theorem2:
      xi_next = clampNorm(maskToDimension(xi_ + stress_sum * dt, dimension_), g.max_speed_mps / g.beta);
      robust = -g.k_robust * saturatedSign(e_i, g.boundary_layer_m);
      u = -g.alpha * stress_sum - g.beta * xi_next + robust;
      break;
    case FollowerLaw::Theorem3: {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const NeighbourState& n : neighbours) sum += n.weight * (g.alpha * (p_i - n.p_W) - n.v_W);
      robust = -g.k_robust * saturatedSign(e_i, g.boundary_layer_m);
      u = -sum / gamma_i_ + robust;
      break;
    }
    case FollowerLaw::DoubleIntegrator: {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const NeighbourState& n : neighbours)
        sum += n.weight * (g.kp * (p_i - n.p_W) + g.kv * (v_i - n.v_W) - n.a_W);
      Eigen::Vector3d sliding = (g.kp / g.kv) * e_i;
      if (extras.v_star_W) sliding += maskToDimension(v_i - *extras.v_star_W, dimension_);
      robust = -g.k_robust * saturatedSign(sliding, g.boundary_layer_m);
      u = -sum / gamma_i_ + robust;
      break;
    }
  }
  u = maskToDimension(u + extras.u_avoid_W, dimension_);
  if (!u.allFinite()) return Output{};

  Output out;
  if (g.law == FollowerLaw::DoubleIntegrator) {
    out = limitAccelerationCommand(u, v_own, g.max_speed_mps, g.max_accel_mps2, dt);
  } else {
    out = limitVelocityCommand(u, has_prev_ ? v_prev_W_ : v_own, g.max_speed_mps, g.max_accel_mps2, dt);
    v_prev_W_ = out.v_cmd_W;
    has_prev_ = true;
  }
  xi_ = xi_next;
  out.robust_W = maskToDimension(robust, dimension_);
  return out;
}

}  // namespace swarm::formation
