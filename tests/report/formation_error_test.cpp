// Targets p*_i = A r_i + b and tracking errors against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "formation_target.hpp"

using swarm::logio::AffineMap;
using swarm::logio::stackedNorm;
using swarm::logio::targetPosition;
using swarm::logio::trackingError;

TEST(FormationError, TwoDimensionalUsesUpperLeftBlockAndKeepsAltitude) {
  AffineMap m;
  m.dimension = 2;
  m.A << 0, -2, 9,  //
      1, 0, 9,      //
      9, 9, 9;      // entries outside the 2x2 block must not matter in 2D
  m.b << 1, 2, 7;
  const Eigen::Vector3d p = targetPosition(m, Eigen::Vector3d(1, 1, 5), 1.5);
  EXPECT_DOUBLE_EQ(p.x(), 1 - 2);   // row 0: 0*1 - 2*1 + 1
  EXPECT_DOUBLE_EQ(p.y(), 1 + 2);   // row 1: 1*1 + 0*1 + 2
  EXPECT_DOUBLE_EQ(p.z(), 1.5);     // the flight altitude, not b[2]
}

TEST(FormationError, TwoDimensionalErrorIgnoresHeight) {
  AffineMap m;
  const Eigen::Vector3d r(2, 0, 0);
  EXPECT_DOUBLE_EQ(trackingError(m, r, Eigen::Vector3d(5, 4, 100)), 5.0);  // 3-4-5 in xy, z ignored
}

TEST(FormationError, ThreeDimensionalComparesAllAxes) {
  AffineMap m;
  m.dimension = 3;
  m.A = 2 * Eigen::Matrix3d::Identity();
  m.b = Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d r(1, 1, 1);
  EXPECT_TRUE(targetPosition(m, r, 0).isApprox(Eigen::Vector3d(2, 2, 3)));
  EXPECT_DOUBLE_EQ(trackingError(m, r, Eigen::Vector3d(2, 2, 5)), 2.0);
}

TEST(FormationError, StackedNormIsEuclideanOverAgents) {
  EXPECT_DOUBLE_EQ(stackedNorm({3.0, 4.0}), 5.0);
  EXPECT_DOUBLE_EQ(stackedNorm({}), 0.0);
}
