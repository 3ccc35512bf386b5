// swarm-world --export-boxes (tools/world/box_export.hpp): the merged boxes
// cover exactly the occupied cells of the tree, with no overlap, and a
// grid-aligned block comes out as the one box it is.
#include "box_export.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "test_support.hpp"
#include "world/world.hpp"

namespace swarm::tools {
namespace {

bool inside(const Box& b, const Eigen::Vector3d& p) {
  return (p.array() > b.min_W.array()).all() && (p.array() < b.max_W.array()).all();
}

// Every box's finest cells are occupied in the tree, every occupied leaf's
// centre lies in a box, and the boxes' volumes add up to the occupied volume:
// so their union is the occupied set and they do not overlap.
void expectExactCover(const octomap::OcTree& tree, const BoxSet& set) {
  const double res = set.resolution_m;
  double volume_voxels = 0;
  for (const Box& b : set.boxes) {
    const Eigen::Vector3d n = ((b.max_W - b.min_W) / res).array().round();
    volume_voxels += n.prod();
    for (int i = 0; i < n.x(); ++i)
      for (int j = 0; j < n.y(); ++j)
        for (int k = 0; k < n.z(); ++k) {
          const Eigen::Vector3d c = b.min_W + res * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
          const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
          ASSERT_TRUE(node && tree.isNodeOccupied(node)) << "a box covers the free cell at " << c.transpose();
        }
  }
  EXPECT_EQ(volume_voxels, static_cast<double>(set.voxels));
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    bool covered = false;
    for (const Box& b : set.boxes) covered = covered || inside(b, c);
    ASSERT_TRUE(covered) << "occupied leaf at " << c.transpose() << " is in no box";
  }
}

TEST(WorldBoxes, GridAlignedBlockIsOneBox) {
  world::WorldSpec spec = world::test::emptySpec(0.1);
  spec.obstacles.push_back(world::test::boxFromCorners({0.0, -0.8, 0.0}, {1.6, 0.0, 2.4}));
  const world::World w = world::World::build(spec);
  const BoxSet set = occupiedBoxes(w.tree());
  ASSERT_EQ(set.boxes.size(), 1u);
  EXPECT_TRUE(set.boxes[0].min_W.isApprox(Eigen::Vector3d(0.0, -0.8, 0.0), 1e-9)) << set.boxes[0].min_W.transpose();
  EXPECT_TRUE(set.boxes[0].max_W.isApprox(Eigen::Vector3d(1.6, 0.0, 2.4), 1e-9)) << set.boxes[0].max_W.transpose();
  EXPECT_EQ(set.voxels, 16u * 8u * 24u);
  EXPECT_EQ(set.leaves, w.occupiedLeafCount());
}

TEST(WorldBoxes, ClutteredWorldIsCoveredExactlyByFewerBoxes) {
  const world::World w = world::World::build(world::test::clutteredSpec(0.1, 7));
  const BoxSet set = occupiedBoxes(w.tree());
  EXPECT_EQ(set.voxels, w.occupiedVoxelCount());
  EXPECT_LT(set.boxes.size(), set.leaves / 4) << "merging should cut the count well below the leaves";
  expectExactCover(w.tree(), set);
}

TEST(WorldBoxes, JsonHasTheBoxesAndTheirBounds) {
  world::WorldSpec spec = world::test::emptySpec(0.1);
  spec.obstacles.push_back(world::test::boxFromCorners({1.0, 1.0, 0.0}, {1.3, 1.2, 0.5}));
  spec.obstacles.push_back(world::test::boxFromCorners({-2.0, 0.0, 1.0}, {-1.5, 0.3, 1.2}));
  const BoxSet set = occupiedBoxes(world::World::build(spec).tree());
  std::ostringstream os;
  writeBoxesJson(os, "w.bt", set);
  const nlohmann::json j = nlohmann::json::parse(os.str());
  EXPECT_EQ(j["source"], "w.bt");
  EXPECT_EQ(j["boxes"].size(), set.boxes.size());
  EXPECT_EQ(j["voxels"], 3 * 2 * 5 + 5 * 3 * 2);
  EXPECT_EQ(j["bounds_W"]["min"], nlohmann::json({-2.0, 0.0, 0.0}));
  EXPECT_EQ(j["bounds_W"]["max"], nlohmann::json({1.3, 1.2, 1.2}));
}

TEST(WorldBoxes, EmptyTreeHasNoBoxesAndNullBounds) {
  const BoxSet set = occupiedBoxes(world::World::build(world::test::emptySpec(0.1)).tree());
  EXPECT_TRUE(set.boxes.empty());
  std::ostringstream os;
  writeBoxesJson(os, "free.bt", set);
  const nlohmann::json j = nlohmann::json::parse(os.str());
  EXPECT_TRUE(j["bounds_W"].is_null());
  EXPECT_EQ(j["voxels"], 0);
}

}  // namespace
}  // namespace swarm::tools
