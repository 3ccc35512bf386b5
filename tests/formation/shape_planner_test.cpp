// The shape planner against geometry worked out by hand: the paper's 7-agent
// formation (scale 1.5: pilot at the apex, wings 1.5 m to each side, 3 and
// 4.5 m behind) flying along +x with an obstacle on one side, on both sides,
// and a gap one drone wide; with nothing in the way it keeps the scripted shape.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "formation/shape_planner.hpp"
#include "formation/wing_span.hpp"

namespace swarm::formation {
namespace {

const std::vector<Eigen::Vector3d> kNominal = {{2, 0, 0}, {1, 1, 0}, {1, -1, 0}, {0, 1, 0},
                                               {0, -1, 0}, {-1, 1, 0}, {-1, -1, 0}};
const std::vector<bool> kPhysical = {true, false, false, true, true, true, true};
constexpr double kRadius_m = 0.39;

AffineState scripted() {
  AffineState s;
  s.A = Eigen::Matrix3d::Identity() * 1.5;
  s.A(2, 2) = 1.0;
  return s;
}

// A wall along x at y = y_wall from x0 to x1, one point every 0.1 m.
std::vector<ObstaclePoint> wallAlongX(double y_wall, double x0, double x1) {
  std::vector<ObstaclePoint> w;
  for (double x = x0; x <= x1 + 1e-9; x += 0.1) w.emplace_back(x, y_wall);
  return w;
}

// Runs the planner for `seconds` with the pilot held at p (the route along +x through y = 0).
ShapePlanner::Plan settle(ShapePlanner& planner, const Eigen::Vector3d& p, const std::vector<ObstaclePoint>& seen,
                          double seconds = 20.0) {
  ShapePlanner::Plan plan;
  for (int k = 0; k < static_cast<int>(seconds / 0.01); ++k)
    plan = planner.update(scripted(), p, {0, 0, 2}, {100, 0, 2}, k == 0 ? seen : std::vector<ObstaclePoint>{}, {}, 0.01);
  return plan;
}

ShapePlannerConfig enabled() {
  ShapePlannerConfig c;
  c.enabled = true;
  c.clearance_m = 0.5;
  return c;
}

// Every physical drone's centre at least R from every point beside it.
double closestApproach(const ShapePlanner::Plan& plan, const Eigen::Vector3d& p_pilot,
                       const std::vector<ObstaclePoint>& points) {
  double best = 1e9;
  for (size_t k = 0; k < kNominal.size(); ++k) {
    if (!kPhysical[k]) continue;
    const Eigen::Vector3d p = p_pilot + plan.offset_m * Eigen::Vector3d::UnitY() + plan.shape.A * (kNominal[k] - kNominal[0]);
    for (const ObstaclePoint& q : points) best = std::min(best, (p.head<2>() - q).norm());
  }
  return best;
}

TEST(ShapePlanner, DisabledReturnsTheScriptedShape) {
  ShapePlanner planner(ShapePlannerConfig{}, kNominal, kPhysical, 1, kRadius_m);
  const auto plan = settle(planner, {0, 0, 2}, wallAlongX(0.8, 0, 10), 1.0);
  EXPECT_TRUE(plan.shape.A.isApprox(scripted().A));
  EXPECT_EQ(plan.offset_m, 0.0);
}

TEST(ShapePlanner, FreeSpaceKeepsShapeAndRoute) {
  ShapePlanner planner(enabled(), kNominal, kPhysical, 1, kRadius_m);
  const auto plan = settle(planner, {0, 0, 2}, {});
  EXPECT_TRUE(plan.shape.A.isApprox(scripted().A, 1e-9));
  EXPECT_NEAR(plan.offset_m, 0.0, 1e-9);
  EXPECT_FALSE(plan.blocked);
}

TEST(ShapePlanner, OneSidedObstacleShiftsTheWholeFormationAway) {
  // The left wing (y = +1.5) would pass 0.7 m inside a face at y = 0.8: shift right, keep the shape.
  ShapePlanner planner(enabled(), kNominal, kPhysical, 1, kRadius_m);
  const auto wall = wallAlongX(0.8, 0.5, 2.5);
  const auto plan = settle(planner, {0, 0, 2}, wall);
  EXPECT_DOUBLE_EQ(plan.width_scale, 1.0);
  EXPECT_TRUE(plan.shape.A.isApprox(scripted().A, 1e-6));
  // Wing at y = offset + 1.5 must stay R = 0.89 m from the face: offset <= 0.8 - 0.89 - 1.5 = -1.59.
  EXPECT_LT(plan.offset_m, -1.59);
  EXPECT_GT(plan.offset_m, -1.8);  // the nearest free offset, not an arbitrary one
  EXPECT_GE(closestApproach(plan, {0, 0, 2}, wall), kRadius_m + 0.5 - 1e-6);
}

TEST(ShapePlanner, ObstaclesOnBothSidesContractTheWings) {
  // A 4.0 m corridor (faces at +-2.0): 3 m of wings plus 2 x 0.89 m do not fit; contract.
  ShapePlannerConfig c = enabled();
  c.min_width_scale = 0.3;
  ShapePlanner planner(c, kNominal, kPhysical, 1, kRadius_m);
  auto walls = wallAlongX(2.0, 1.0, 3.0);
  const auto right = wallAlongX(-2.0, 1.0, 3.0);
  walls.insert(walls.end(), right.begin(), right.end());
  const auto plan = settle(planner, {0, 0, 2}, walls);
  EXPECT_FALSE(plan.file);
  // Wing centres within +-(2.0 - 0.89) = +-1.11: scale <= 1.11 / 1.5 = 0.74; the largest step is 0.70.
  EXPECT_NEAR(plan.width_scale, 0.70, 1e-9);
  EXPECT_NEAR(plan.shape.A(1, 1), 1.5 * plan.width_scale, 1e-3);
  EXPECT_NEAR(plan.shape.A(0, 0), 1.5, 1e-6);  // the along-track extent is untouched
  EXPECT_GE(closestApproach(plan, {0, 0, 2}, walls), kRadius_m + 0.5 - 1e-3);
}

TEST(ShapePlanner, AContractionNeverBringsDronesCloserThanTheSpacing) {
  // A 3.2 m corridor needs scale <= 0.47, which puts the two front followers 1.4 m apart (< 1.6 m): a file instead.
  ShapePlanner planner(enabled(), kNominal, kPhysical, 1, kRadius_m);
  auto walls = wallAlongX(1.6, 1.0, 3.0);
  const auto right = wallAlongX(-1.6, 1.0, 3.0);
  walls.insert(walls.end(), right.begin(), right.end());
  EXPECT_TRUE(settle(planner, {0, 0, 2}, walls).file);
}

TEST(ShapePlanner, OneDroneGapGivesAFileWithSpacing) {
  // Blocks across the route leaving |y| < 0.6: only a file passes.
  ShapePlannerConfig c = enabled();
  c.clearance_m = 0.1;
  ShapePlanner planner(c, kNominal, kPhysical, 1, kRadius_m);
  std::vector<ObstaclePoint> blocks;
  for (double y = 0.6; y <= 8.0; y += 0.1) {
    blocks.emplace_back(2.0, y);
    blocks.emplace_back(2.0, -y);
  }
  const auto plan = settle(planner, {0, 0, 2}, blocks);
  ASSERT_TRUE(plan.file);
  // Physical drones in one line, at least min_spacing_m apart, inside the gap.
  std::vector<Eigen::Vector3d> p;
  for (size_t k = 0; k < kNominal.size(); ++k)
    if (kPhysical[k]) p.push_back(plan.shape.A * (kNominal[k] - kNominal[0]) + plan.offset_m * Eigen::Vector3d::UnitY());
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(std::abs(p[i].y()), 0.6 - kRadius_m - 0.1 + 1e-6) << "drone " << i;
    for (size_t j = i + 1; j < p.size(); ++j) EXPECT_GE((p[i] - p[j]).norm(), c.min_spacing_m - 1e-3);
  }
}

TEST(ShapePlanner, ShapeChangesAreSmoothAndItsDerivativesConsistent) {
  ShapePlanner planner(enabled(), kNominal, kPhysical, 1, kRadius_m);
  auto walls = wallAlongX(2.0, 1.0, 3.0);
  const auto right = wallAlongX(-2.0, 1.0, 3.0);
  walls.insert(walls.end(), right.begin(), right.end());
  ShapePlanner::Plan prev = planner.update(scripted(), {0, 0, 2}, {0, 0, 2}, {100, 0, 2}, walls, {}, 0.01);
  double max_rate = 0;
  for (int k = 1; k < 1000; ++k) {
    const auto plan = planner.update(scripted(), {0, 0, 2}, {0, 0, 2}, {100, 0, 2}, {}, {}, 0.01);
    const Eigen::Matrix3d numeric = (plan.shape.A - prev.shape.A) / 0.01;
    EXPECT_LT((numeric - plan.shape.A_dot).cwiseAbs().maxCoeff(), 0.05) << "tick " << k;
    max_rate = std::max(max_rate, plan.shape.A_dot.cwiseAbs().maxCoeff());
    prev = plan;
  }
  EXPECT_LE(max_rate, enabled().max_shape_rate_per_s * 1.5 + 1e-9);  // E's rate times the scripted 1.5
}

TEST(ShapePlanner, PassedObstaclesAreForgottenAndTheShapeReturns) {
  ShapePlanner planner(enabled(), kNominal, kPhysical, 1, kRadius_m);
  const auto wall = wallAlongX(0.8, 0.5, 2.5);
  settle(planner, {0, 0, 2}, wall, 5.0);
  ASSERT_GT(planner.rememberedPoints(), 0u);
  // Far past it (the tail is 4.5 m behind the pilot, sensed points are taken to extend 30 m).
  const auto plan = settle(planner, {45, 0, 2}, {});
  EXPECT_EQ(planner.rememberedPoints(), 0u);
  EXPECT_NEAR(plan.offset_m, 0.0, 1e-3);
  EXPECT_TRUE(plan.shape.A.isApprox(scripted().A, 1e-3));
}

TEST(ShapePlanner, ABeamThatReturnsNothingEndsTheAssumedContinuation) {
  // A face seen at x in [0.5, 2.5] is taken to continue: far along the route the formation still avoids it...
  ShapePlanner held(enabled(), kNominal, kPhysical, 1, kRadius_m);
  settle(held, {0, 0, 2}, wallAlongX(0.8, 0.5, 2.5), 5.0);
  EXPECT_LT(settle(held, {13, 0, 2}, {}).offset_m, -1.5);
  // ... unless a beam from x = 6 towards (7, 1.9) came back empty: it crosses y = 0.8 at x = 6.42, so the
  // face ends there, and at x = 13 the tail (x = 8.5) has passed it.
  ShapePlanner carved(enabled(), kNominal, kPhysical, 1, kRadius_m);
  settle(carved, {0, 0, 2}, wallAlongX(0.8, 0.5, 2.5), 5.0);
  carved.update(scripted(), {6, 0, 2}, {0, 0, 2}, {100, 0, 2}, {}, {ObstaclePoint(7.0, 1.9)}, 0.01);
  EXPECT_NEAR(settle(carved, {13, 0, 2}, {}).offset_m, 0.0, 1e-3);
}

TEST(WingSpan, AcrossTheMeanVelocity) {
  const std::vector<Eigen::Vector3d> p = {{0, -1.5, 2}, {0, 1.5, 2}, {3, 0, 2}};
  EXPECT_NEAR(*wingSpan(p, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}}), 3.0, 1e-12);
  EXPECT_NEAR(*wingSpan(p, {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}}), 3.0, 1e-12);  // now x is across
  EXPECT_FALSE(wingSpan(p, {{0.1, 0, 0}}).has_value());                       // hovering: no direction
  EXPECT_FALSE(wingSpan({{0, 0, 0}}, {{1, 0, 0}}).has_value());
}

}  // namespace
}  // namespace swarm::formation
