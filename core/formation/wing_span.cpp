#include "formation/wing_span.hpp"

#include <algorithm>

namespace swarm::formation {

std::optional<double> wingSpan(const std::vector<Eigen::Vector3d>& p_W, const std::vector<Eigen::Vector3d>& v_W) {
  if (p_W.size() < 2 || v_W.empty()) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& v : v_W) mean += v.head<2>();
  mean /= static_cast<double>(v_W.size());
  if (mean.norm() < kWingSpanMinSpeed_mps) return std::nullopt;
  const Eigen::Vector2d across(-mean.y() / mean.norm(), mean.x() / mean.norm());
  double lo = across.dot(p_W.front().head<2>()), hi = lo;
  for (const Eigen::Vector3d& p : p_W) {
    const double c = across.dot(p.head<2>());
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  return hi - lo;
}

}  // namespace swarm::formation
