#include "formation/shape_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace swarm::formation {
namespace {

// A free interval of offsets narrower than this is a sliver between two
// forbidden ones, not a way through (the clearance is already in them).
constexpr double kMinFreeWidth_m = 0.02;
// The offset chosen keeps this far inside its free interval.
constexpr double kInsideMargin_m = 0.01;
// A drone counts as past a point only this far beyond it (drones lag their places).
constexpr double kPassMargin_m = 0.5;

// x'' = w^2 (goal - x) - 2 w x' (critically damped), |x'| <= max_rate.
void secondOrder(double goal, double w, double max_rate, double dt, double& x, double& x_dot, double& x_ddot) {
  x_ddot = w * w * (goal - x) - 2.0 * w * x_dot;
  x_dot = std::clamp(x_dot + x_ddot * dt, -max_rate, max_rate);
  x += x_dot * dt;
}

Eigen::Matrix3d embed(const Eigen::Matrix2d& m_dn, const Eigen::Vector2d& d, const Eigen::Vector2d& n) {
  Eigen::Matrix2d F;
  F.col(0) = d;
  F.col(1) = n;
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  e.topLeftCorner<2, 2>() = F * m_dn * F.transpose();
  return e;
}

// Smallest distance between two of the offsets (infinite for fewer than two).
double minSpacing(const std::vector<Eigen::Vector2d>& offsets) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < offsets.size(); ++i)
    for (size_t j = i + 1; j < offsets.size(); ++j) best = std::min(best, (offsets[i] - offsets[j]).norm());
  return best;
}

}  // namespace

ShapePlannerConfig loadShapePlannerConfig(const config::Node& map) {
  ShapePlannerConfig c;
  c.enabled = map.getBool("enabled", c.enabled);
  c.clearance_m = map.getInRange("clearance_m", 0.0, 5.0, c.clearance_m);
  c.max_offset_m = map.getInRange("max_offset_m", 0.0, 50.0, c.max_offset_m);
  c.min_width_scale = map.getInRange("min_width_scale", 0.05, 1.0, c.min_width_scale);
  c.width_step = map.getInRange("width_step", 0.01, 0.5, c.width_step);
  c.min_spacing_m = map.getInRange("min_spacing_m", 0.1, 10.0, c.min_spacing_m);
  c.file_width_scale = map.getInRange("file_width_scale", 0.0, 1.0, c.file_width_scale);
  c.lookahead_m = map.getInRange("lookahead_m", 0.0, 100.0, c.lookahead_m);
  c.forget_behind_m = map.getInRange("forget_behind_m", 0.0, 100.0, c.forget_behind_m);
  c.merge_m = map.getInRange("merge_m", 0.01, 1.0, c.merge_m);
  c.sensed_extent_m = map.getInRange("sensed_extent_m", 0.0, 100.0, c.sensed_extent_m);
  c.response_time_s = map.getInRange("response_time_s", 0.05, 20.0, c.response_time_s);
  c.max_offset_rate_mps = map.getInRange("max_offset_rate_mps", 0.01, 10.0, c.max_offset_rate_mps);
  c.max_shape_rate_per_s = map.getInRange("max_shape_rate_per_s", 0.01, 10.0, c.max_shape_rate_per_s);
  c.cross_track_gain_per_s = map.getInRange("cross_track_gain_per_s", 0.0, 10.0, c.cross_track_gain_per_s);
  c.known_map = map.getBool("known_map", c.known_map);
  return c;
}

ShapePlanner::ShapePlanner(ShapePlannerConfig config, std::vector<Eigen::Vector3d> nominal, std::vector<bool> physical,
                           int pilot_id, double body_radius_m)
    : config_(config), nominal_(std::move(nominal)), physical_(std::move(physical)), pilot_id_(pilot_id),
      body_radius_m_(body_radius_m) {
  if (nominal_.size() != physical_.size() || pilot_id < 1 || pilot_id > static_cast<int>(nominal_.size()))
    throw std::invalid_argument("ShapePlanner: nominal, physical and pilot id disagree");
}

void ShapePlanner::remember(const ObstaclePoint& q, double extent_m) {
  if (!q.allFinite()) return;
  const double merge2 = config_.merge_m * config_.merge_m;
  for (const Remembered& m : memory_)
    if ((m.p_W - q).squaredNorm() < merge2) return;
  memory_.push_back(Remembered{q, extent_m});
}

void ShapePlanner::addKnownPoints(const std::vector<ObstaclePoint>& points_W) {
  for (const ObstaclePoint& q : points_W) remember(q, 0.0);
}

void ShapePlanner::forget(const Eigen::Vector2d& d, const Eigen::Vector2d& p_pilot, double tail_m) {
  const double behind = tail_m - body_radius_m_ - config_.clearance_m - config_.forget_behind_m;
  memory_.erase(std::remove_if(memory_.begin(), memory_.end(),
                               [&](const Remembered& q) { return (q.p_W - p_pilot).dot(d) + q.extent_m < behind; }),
                memory_.end());
}

void ShapePlanner::carve(const Eigen::Vector2d& d, const Eigen::Vector2d& n, const Eigen::Vector2d& p_pilot,
                         const std::vector<ObstaclePoint>& clear_ends_W) {
  for (Remembered& q : memory_) {
    if (q.extent_m <= 0.0) continue;
    const double c_q = (q.p_W - p_pilot).dot(n), s_q = (q.p_W - p_pilot).dot(d);
    for (const ObstaclePoint& end : clear_ends_W) {
      const Eigen::Vector2d u = end - p_pilot;
      const double across = u.dot(n);
      if (std::abs(across) < 1e-9) continue;
      const double t = c_q / across;  // where the free segment crosses the point's line along d
      if (t < 0.0 || t > 1.0) continue;
      const double s_x = t * u.dot(d);
      if (s_x > s_q && s_x < s_q + q.extent_m) q.extent_m = s_x - s_q;
    }
  }
}

bool ShapePlanner::freeOffset(const std::vector<Eigen::Vector2d>& offsets_dn, const Eigen::Vector2d& d,
                              const Eigen::Vector2d& n, const Eigen::Vector2d& origin, const Eigen::Vector2d& p_pilot,
                              double& offset_m) const {
  const double R = body_radius_m_ + config_.clearance_m;
  const double s_p = (p_pilot - origin).dot(d);
  std::vector<std::pair<double, double>> forbidden;
  for (const Remembered& q : memory_) {
    const double s_q = (q.p_W - origin).dot(d), c_q = (q.p_W - origin).dot(n);
    for (const Eigen::Vector2d& o : offsets_dn) {
      const double s_j = s_p + o.x();
      // Passed (with a margin for a drone lagging its place), or not yet in view.
      if (s_q + q.extent_m < s_j - R - kPassMargin_m || s_q > s_j + config_.lookahead_m) continue;
      forbidden.emplace_back(c_q - o.y() - R, c_q - o.y() + R);
    }
  }
  std::sort(forbidden.begin(), forbidden.end());
  // The free intervals of [-max, max] between the forbidden ones.
  std::vector<std::pair<double, double>> free;
  double lo = -config_.max_offset_m;
  for (const auto& [a, b] : forbidden) {
    if (a >= config_.max_offset_m) break;
    if (a > lo) free.emplace_back(lo, a);
    lo = std::max(lo, b);
  }
  if (lo < config_.max_offset_m) free.emplace_back(lo, config_.max_offset_m);
  bool found = false;
  double best_cost = 0.0;
  for (const auto& [a, b] : free) {
    if (b - a < kMinFreeWidth_m) continue;
    // Nearest the route line inside the interval; the interval nearest the last choice.
    const double c = std::clamp(0.0, a + kInsideMargin_m, b - kInsideMargin_m);
    const double cost = std::abs(c - goal_.offset_m);
    if (!found || cost < best_cost) {
      found = true;
      best_cost = cost;
      offset_m = c;
    }
  }
  return found;
}

Eigen::Matrix2d ShapePlanner::fileMatrix(const std::vector<Eigen::Vector2d>& o) const {
  // o: physical drones' offsets from the pilot in the scripted shape, (along, cross) of the route
  // frame in which M acts: the file puts along' = a (along + rho cross), cross' = f cross.
  // rho maximising the smallest along-track gap between two drones, the smaller |rho| on a tie.
  double best_rho = 0.0, best_gap = -1.0;
  for (int k = 0; k <= 40; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const double rho = sign * 0.025 * k;
      double gap = 1e300;
      for (size_t i = 0; i < o.size(); ++i)
        for (size_t j = i + 1; j < o.size(); ++j)
          gap = std::min(gap, std::abs((o[i].x() - o[j].x()) + rho * (o[i].y() - o[j].y())));
      if (gap > best_gap + 1e-9) {
        best_gap = gap;
        best_rho = rho;
      }
    }
  }
  const double a = best_gap > 1e-6 ? std::max(1.0, config_.min_spacing_m / best_gap) : 1.0;
  Eigen::Matrix2d m;
  m << a, a * best_rho, 0.0, config_.file_width_scale;
  return m;
}

bool ShapePlanner::choose(const Eigen::Matrix3d& A_scripted, const Eigen::Vector2d& d, const Eigen::Vector2d& n,
                          const Eigen::Vector2d& origin, const Eigen::Vector2d& p_pilot, Goal& goal) const {
  Eigen::Matrix2d F;
  F.col(0) = d;
  F.col(1) = n;
  const Eigen::Vector3d r_p = nominal_[static_cast<size_t>(pilot_id_ - 1)];
  std::vector<Eigen::Vector2d> base;  // scripted offsets in (d, n)
  for (size_t k = 0; k < nominal_.size(); ++k)
    if (physical_[k]) base.push_back(F.transpose() * (A_scripted * (nominal_[k] - r_p)).head<2>());
  std::vector<Eigen::Vector2d> offsets(base.size());
  const auto tryShape = [&](const Eigen::Matrix2d& m, double width, bool file) {
    for (size_t k = 0; k < base.size(); ++k) offsets[k] = m * base[k];
    // A contraction may not bring two drones closer than the spacing kept (the file is built to keep it).
    const double spacing = std::min(config_.min_spacing_m, minSpacing(base));
    if (!file && minSpacing(offsets) < spacing - 1e-9) return false;
    double c = 0.0;
    if (!freeOffset(offsets, d, n, origin, p_pilot, c)) return false;
    goal.A_route = m;
    goal.offset_m = c;
    goal.width_scale = width;
    goal.file = file;
    return true;
  };
  const int steps = static_cast<int>(std::floor((1.0 - config_.min_width_scale) / config_.width_step + 1e-9));
  for (int k = 0; k <= steps; ++k) {
    const double w = std::max(config_.min_width_scale, 1.0 - k * config_.width_step);
    Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
    m(1, 1) = w;
    if (tryShape(m, w, false)) return true;
  }
  return tryShape(fileMatrix(base), config_.file_width_scale, true);
}

ShapePlanner::Plan ShapePlanner::update(const AffineState& scripted, const Eigen::Vector3d& p_pilot_W,
                                        const Eigen::Vector3d& route_from_W, const Eigen::Vector3d& route_to_W,
                                        const std::vector<ObstaclePoint>& seen_W,
                                        const std::vector<ObstaclePoint>& clear_ends_W, double dt_s) {
  Plan plan;
  plan.shape = scripted;
  if (!config_.enabled) return plan;
  const double dt = std::clamp(dt_s, 1e-4, 0.5);
  Eigen::Vector2d d = (route_to_W - route_from_W).head<2>();
  if (d.norm() < 1e-6) d = Eigen::Vector2d::UnitX();
  d.normalize();
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d origin = route_to_W.head<2>();
  const Eigen::Vector2d p_pilot = p_pilot_W.head<2>();

  for (const ObstaclePoint& q : seen_W) remember(q, config_.sensed_extent_m);
  carve(d, n, p_pilot, clear_ends_W);
  double tail = 0.0;
  const Eigen::Vector3d r_p = nominal_[static_cast<size_t>(pilot_id_ - 1)];
  for (size_t k = 0; k < nominal_.size(); ++k)
    if (physical_[k]) {
      const Eigen::Vector2d o = (embed(M_ - Eigen::Matrix2d::Identity(), d, n) + Eigen::Matrix3d::Identity()).topLeftCorner<2, 2>() *
                                (scripted.A * (nominal_[k] - r_p)).head<2>();
      tail = std::min(tail, o.dot(d));
    }
  forget(d, p_pilot, tail);

  Goal next = goal_;
  plan.blocked = !choose(scripted.A, d, n, origin, p_pilot, next);
  if (!plan.blocked) goal_ = next;

  // Smooth the way to the goal: entries of M and the offset, each a critically damped second-order model.
  const double w = 2.0 / config_.response_time_s;
  if (!started_) {
    started_ = true;
    c_ = 0.0;
  }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      secondOrder(goal_.A_route(i, j), w, config_.max_shape_rate_per_s, dt, M_(i, j), M_dot_(i, j), M_ddot_(i, j));
  double c_ddot = 0.0;
  secondOrder(goal_.offset_m, w, config_.max_offset_rate_mps, dt, c_, c_dot_, c_ddot);

  // A = E A_s with E = I + F (M - I) F^T (z untouched), and its derivatives.
  const Eigen::Matrix3d E = Eigen::Matrix3d::Identity() + embed(M_ - Eigen::Matrix2d::Identity(), d, n);
  const Eigen::Matrix3d E_dot = embed(M_dot_, d, n), E_ddot = embed(M_ddot_, d, n);
  plan.shape.A = E * scripted.A;
  plan.shape.A_dot = E_dot * scripted.A + E * scripted.A_dot;
  plan.shape.A_ddot = E_ddot * scripted.A + 2.0 * E_dot * scripted.A_dot + E * scripted.A_ddot;
  plan.offset_m = c_;
  plan.offset_rate_mps = c_dot_;
  plan.width_scale = goal_.width_scale;
  plan.file = goal_.file;
  return plan;
}

}  // namespace swarm::formation
