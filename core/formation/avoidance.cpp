#include "formation/avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formation/command_limits.hpp"

namespace swarm::formation {
namespace {

// Below this separation two positions coincide and the direction comes from the tie-break [m].
constexpr double kCoincident_m = 1e-9;

struct Separation {
  Eigen::Vector3d n;  // unit, from the other point to this drone
  double d;           // [m]
};

Separation separation(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_other, int dimension, double tie_sign) {
  const Eigen::Vector3d diff = maskToDimension(p_i - p_other, dimension);
  const double d = diff.norm();
  if (d > kCoincident_m) return {diff / d, d};
  return {Eigen::Vector3d(tie_sign >= 0.0 ? 1.0 : -1.0, 0.0, 0.0), d};
}

// The paper's eq. 16 barrier shape, for x > r_a.
double collisionBarrier(const AvoidanceGains& g, double x) {
  const double gap = x - g.warning_radius_m;
  return std::exp(-g.beta_collision_per_m * gap) / gap;
}

}  // namespace

void validateAvoidanceGains(const AvoidanceGains& g) {
  if (!(g.sensing_radius_m > 0.0) || !(g.min_obstacle_distance_m > 0.0) || !(g.warning_radius_m > 0.0) ||
      !(g.collision_margin_m > 0.0) || !(g.beta_reconfiguration_m2 > 0.0))
    throw std::invalid_argument("avoidance: radii, margin and beta_reconfiguration_m2 must be > 0");
  if (g.k_obstacle < 0.0 || g.k_collision < 0.0 || g.k_reconfiguration < 0.0 || g.k_closing < 0.0 ||
      g.beta_collision_per_m < 0.0 || g.cluster_gap_m < 0.0 || g.max_beam_gap < 1 || g.beams_per_revolution < 0)
    throw std::invalid_argument("avoidance: gains must be >= 0, max_beam_gap >= 1, beams_per_revolution >= 0");
  if (!(g.warning_radius_m + g.collision_margin_m < g.sensing_radius_m))
    throw std::invalid_argument("avoidance: warning_radius_m + collision_margin_m must be < sensing_radius_m");
}

Eigen::Vector3d obstacleRepulsion(const AvoidanceGains& g, const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_obstacle,
                                  int dimension) {
  const Separation s = separation(p_i, p_obstacle, dimension, 1.0);
  if (s.d >= g.sensing_radius_m) return Eigen::Vector3d::Zero();
  const double d = std::max(s.d, g.min_obstacle_distance_m);
  return g.k_obstacle * (1.0 / (d * d) - 1.0 / (g.sensing_radius_m * g.sensing_radius_m)) * s.n;
}

Eigen::Vector3d collisionRepulsion(const AvoidanceGains& g, const Eigen::Vector3d& p_i, const Eigen::Vector3d& v_i,
                                   const NearbyDrone& other, int dimension, double tie_sign) {
  const Separation s = separation(p_i, other.p_W, dimension, tie_sign);
  if (s.d >= g.sensing_radius_m) return Eigen::Vector3d::Zero();
  const double x = std::max(s.d, g.warning_radius_m + g.collision_margin_m);
  double magnitude = g.k_collision * (collisionBarrier(g, x) - collisionBarrier(g, g.sensing_radius_m));
  const double closing_mps = -maskToDimension(v_i - other.v_W, dimension).dot(s.n);
  if (closing_mps > 0.0) magnitude += g.k_closing * closing_mps;
  return magnitude * s.n;
}

Eigen::Vector3d reconfiguration(const AvoidanceGains& g, const Eigen::Vector3d& p_i, const NearbyDrone& other,
                                int dimension, double tie_sign) {
  const Separation s = separation(p_i, other.p_W, dimension, tie_sign);
  if (s.d >= g.sensing_radius_m) return Eigen::Vector3d::Zero();
  const double offset = s.d - g.warning_radius_m;
  return -g.k_reconfiguration * (s.d - other.desired_distance_m) / (g.beta_reconfiguration_m2 + offset * offset) * s.n;
}

AvoidanceTerms::AvoidanceTerms(AvoidanceGains gains, int dimension, int self_id, int expected_hits)
    : gains_(gains), dimension_(dimension), self_id_(self_id) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("AvoidanceTerms: dimension must be 2 or 3");
  validateAvoidanceGains(gains_);
  entries_.reserve(std::max(expected_hits, 1));
  closest_.reserve(std::max(expected_hits, 1));
  closest_distance_.reserve(std::max(expected_hits, 1));
}

int AvoidanceTerms::groupHits(const Eigen::Vector3d& p_i, const std::vector<RangeHit>& hits) {
  const AvoidanceGains& g = gains_;
  entries_.clear();
  closest_.clear();
  closest_distance_.clear();
  const Eigen::Vector3d p = maskToDimension(p_i, dimension_);
  for (const RangeHit& h : hits) {
    if (!h.point_W.allFinite()) continue;
    const Eigen::Vector3d q = maskToDimension(h.point_W, dimension_);
    const double d = (p - q).norm();
    if (d < g.sensing_radius_m) entries_.push_back({h.beam, q, d});
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.beam < b.beam; });
  auto adjacent = [&](const Entry& a, const Entry& b, int beam_gap) {
    return beam_gap <= g.max_beam_gap && (a.point - b.point).norm() <= g.cluster_gap_m;
  };
  for (size_t k = 0; k < entries_.size(); ++k) {
    const Entry& e = entries_[k];
    if (k > 0 && adjacent(entries_[k - 1], e, e.beam - entries_[k - 1].beam)) {
      if (e.distance_m < closest_distance_.back()) {
        closest_.back() = e.point;
        closest_distance_.back() = e.distance_m;
      }
    } else {
      closest_.push_back(e.point);
      closest_distance_.push_back(e.distance_m);
    }
  }
  // A 360-degree scanner: the last group continues into the first across beam 0.
  if (g.beams_per_revolution > 0 && closest_.size() >= 2) {
    const Entry& first = entries_.front();
    const Entry& last = entries_.back();
    if (adjacent(last, first, first.beam + g.beams_per_revolution - last.beam)) {
      if (closest_distance_.back() < closest_distance_.front()) {
        closest_.front() = closest_.back();
        closest_distance_.front() = closest_distance_.back();
      }
      closest_.pop_back();
      closest_distance_.pop_back();
    }
  }
  return static_cast<int>(closest_.size());
}

AvoidanceTerms::Output AvoidanceTerms::compute(const Eigen::Vector3d& p_i, const Eigen::Vector3d& v_i,
                                               const std::vector<RangeHit>& hits,
                                               const std::vector<NearbyDrone>& nearby,
                                               const std::vector<Eigen::Vector3d>& failed_W) {
  Output out;
  if (!p_i.allFinite() || !v_i.allFinite()) return out;
  groupHits(p_i, hits);
  const Eigen::Vector3d p = maskToDimension(p_i, dimension_);
  for (const Eigen::Vector3d& f : failed_W) {
    const Eigen::Vector3d q = maskToDimension(f, dimension_);
    if (f.allFinite() && (p - q).norm() < gains_.sensing_radius_m) closest_.push_back(q);
  }
  out.obstacle_groups = static_cast<int>(closest_.size());
  for (const Eigen::Vector3d& q : closest_) out.u_obstacle_W += obstacleRepulsion(gains_, p_i, q, dimension_);
  for (const NearbyDrone& other : nearby) {
    if (other.id == self_id_ || !other.p_W.allFinite() || !other.v_W.allFinite()) continue;
    const double tie_sign = self_id_ < other.id ? -1.0 : 1.0;
    if (other.same_wing) {
      if (std::isfinite(other.desired_distance_m))
        out.u_reconfiguration_W += reconfiguration(gains_, p_i, other, dimension_, tie_sign);
    } else {
      out.u_collision_W += collisionRepulsion(gains_, p_i, v_i, other, dimension_, tie_sign);
    }
  }
  out.u_total_W = out.u_obstacle_W + out.u_collision_W + out.u_reconfiguration_W;
  return out;
}

}  // namespace swarm::formation
