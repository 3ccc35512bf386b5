#include "formation_target.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace swarm::logio {

AffineMap affineOf(const swarmmsg::affine_t& m, int fallback_dimension) {
  AffineMap a;
  a.dimension = (m.dimension == 2 || m.dimension == 3) ? m.dimension : fallback_dimension;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.A(r, c) = m.A[r][c];
  a.b = Eigen::Vector3d(m.b[0], m.b[1], m.b[2]);
  return a;
}

formation::AffineState affineStateOf(const AffineMap& map) {
  formation::AffineState s;
  if (map.dimension == 3) {
    s.A = map.A;
    s.b = map.b;
  } else {
    s.A.topLeftCorner<2, 2>() = map.A.topLeftCorner<2, 2>();
    s.b.head<2>() = map.b.head<2>();
  }
  return s;
}

Eigen::Vector3d targetPosition(const AffineMap& map, const Eigen::Vector3d& r_i, double z_2d_m) {
  Eigen::Vector3d p = formation::affineTarget(affineStateOf(map), r_i).p_W;
  if (map.dimension != 3) p.z() = z_2d_m;
  return p;
}

double trackingError(const AffineMap& map, const Eigen::Vector3d& r_i, const Eigen::Vector3d& p_i) {
  const Eigen::Vector3d d = p_i - targetPosition(map, r_i, p_i.z());
  return map.dimension == 3 ? d.norm() : d.head<2>().norm();
}

double stackedNorm(const std::vector<double>& errors_m) {
  double sum = 0.0;
  for (const double e : errors_m) sum += e * e;
  return std::sqrt(sum);
}

}  // namespace swarm::logio
