// The worlds in config/worlds load, build, leave the formation's start clear
// and put their obstacles where their comments say.
#include <gtest/gtest.h>

#include <filesystem>

#include "world/collision.hpp"
#include "world/occupancy_grid.hpp"
#include "world/range_sensor.hpp"
#include "world/ray_cast.hpp"
#include "world/world.hpp"
#include "world/world_spec.hpp"

namespace swarm::world {
namespace {

std::string worldFile(const std::string& name) { return std::string(SWARM_WORLDS_DIR) + "/" + name; }

World buildShipped(const std::string& name) { return World::build(loadWorldFile(worldFile(name))); }

// The lead's formation starts around the origin at 2 m altitude, up to 3 m
// wide and 4.5 m long (the 7-agent shape scaled 1.5x): nothing within 1 m.
void expectClearStart(const World& world, const std::string& name) {
  const CollisionWorld cw(world);
  for (double x = -1.5; x <= 3.0; x += 0.5)
    for (double y = -1.5; y <= 1.5; y += 0.5)
      EXPECT_GE(cw.clearance_m({x, y, 2.0}, 1.0), 1.0) << name << " at " << x << ", " << y;
}

// Occupied voxels in the slab x in [x0, x1] at flight height, split by side.
struct Sides {
  size_t left = 0, right = 0;
  double left_inner_y = 1e9, right_inner_y = -1e9;  // faces nearest the corridor centre line y = 0
};
Sides sidesBetween(const World& world, double x0, double x1, double z = 2.0) {
  Sides s;
  for (const Eigen::Vector3d& c : world.surfaceVoxelCenters()) {
    if (c.x() < x0 || c.x() > x1 || std::abs(c.z() - z) > 0.5) continue;
    if (c.y() > 0) {
      ++s.left;
      s.left_inner_y = std::min(s.left_inner_y, c.y() - 0.5 * world.resolution());
    } else {
      ++s.right;
      s.right_inner_y = std::max(s.right_inner_y, c.y() + 0.5 * world.resolution());
    }
  }
  return s;
}

// Obstacles on the left (y > 0) and/or the right (y < 0) of that slab, and only there.
void expectSides(const Sides& s, bool left, bool right) {
  EXPECT_EQ(s.left > 0, left) << s.left << " voxels on the left";
  EXPECT_EQ(s.right > 0, right) << s.right << " voxels on the right";
}

TEST(ShippedWorlds, EveryFileLoadsBuildsAndStartsClear) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SWARM_WORLDS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    const World world = World::build(loadWorldFile(entry.path().string()));
    if (name != "free.yaml") {
      EXPECT_GT(world.occupiedVoxelCount(), 0u);
    }
    expectClearStart(world, name);
    ++files;
  }
  EXPECT_GE(files, 8);
}

TEST(ShippedWorlds, FreeSpaceIsFree) { EXPECT_EQ(buildShipped("free.yaml").occupiedVoxelCount(), 0u); }

TEST(ShippedWorlds, OneSideHasObstaclesOnTheLeftOnly) {
  const Sides s = sidesBetween(buildShipped("one_side.yaml"), 0, 60);
  expectSides(s, true, false);
  EXPECT_LT(s.left_inner_y, 1.0) << "reaches into the left wing (y = +1 m)";
}

TEST(ShippedWorlds, OneSideTwiceHasALeftThenARightObstacle) {
  const World world = buildShipped("one_side_twice.yaml");
  expectSides(sidesBetween(world, 0, 23), true, false);
  expectSides(sidesBetween(world, 23, 60), false, true);
}

TEST(ShippedWorlds, BothSidesNarrowsTheCorridorBelowTheFormationWidth) {
  const World world = buildShipped("both_sides.yaml");
  expectSides(sidesBetween(world, 0, 25), true, false);
  const Sides both = sidesBetween(world, 34, 46);
  expectSides(both, true, true);
  // A 3 m wide shape of 0.78 m drones kept 0.6 m off walls needs 4.98 m.
  EXPECT_LT(both.left_inner_y - both.right_inner_y, 4.98) << "the 3 m wide shape must contract";
  EXPECT_GT(both.left_inner_y - both.right_inner_y, 3.0) << "but a contracted one fits";
}

TEST(ShippedWorlds, NarrowPassageIsOpenOnlyAlongTheCentreLine) {
  const World world = buildShipped("narrow_passage.yaml");
  const auto along = [&](double y) { return castRayGrid(world.grid(), {0, y, 2}, {1, 0, 0}, 60.0); };
  EXPECT_FALSE(along(0.0).hit) << "the gap is open";
  EXPECT_FALSE(along(0.8).hit) << "1.8 m wide";
  EXPECT_TRUE(along(1.0).hit);
  EXPECT_TRUE(along(-1.0).hit);
  EXPECT_TRUE(along(5.0).hit) << "no way around";
}

TEST(ShippedWorlds, RightSideHasAnObstacleOnTheRightOnly) {
  expectSides(sidesBetween(buildShipped("right_side.yaml"), 0, 60), false, true);
}

TEST(ShippedWorlds, ForestIsLargeAndDense) {
  const World world = buildShipped("forest.yaml");
  const Eigen::Vector3d extent = world.grid().gridMax_W() - world.grid().gridMin_W();
  EXPECT_GE(extent.x(), 50.0);
  EXPECT_GE(extent.y(), 50.0);
  // A 32-beam ring flown down the middle sees trunks often.
  const RangeSensor sensor(world, SensorSpec{});
  std::mt19937_64 rng(1);
  std::vector<BeamReading> out;
  int scans_with_hits = 0;
  for (double x = 10; x < 60; x += 1.0) {
    sensor.scan({x, 0.3, 2.0}, Eigen::Quaterniond::Identity(), rng, out);
    for (const auto& r : out)
      if (r.status == beam_status::kHit) {
        ++scans_with_hits;
        break;
      }
  }
  EXPECT_GT(scans_with_hits, 10);
}

TEST(ShippedWorlds, ObstacleFieldHasObstaclesAboveAndBelowFlightHeight) {
  const World world = buildShipped("obstacles_3d.yaml");
  SensorSpec s;
  s.pattern = SensorSpec::Pattern::Sphere;
  s.beams = 64;
  const RangeSensor sensor(world, s);
  std::mt19937_64 rng(1);
  std::vector<BeamReading> out;
  bool up = false, down = false;
  for (double x = 5; x < 50; x += 0.5) {
    sensor.scan({x, 0.0, 3.0}, Eigen::Quaterniond::Identity(), rng, out);
    for (const auto& r : out) {
      if (r.status != beam_status::kHit) continue;
      up |= r.dir_W.z() > 0.7;
      down |= r.dir_W.z() < -0.7;
    }
  }
  EXPECT_TRUE(up);
  EXPECT_TRUE(down);
}

}  // namespace
}  // namespace swarm::world
