// The occupied cells of an OctoMap as a short list of axis-aligned boxes, for
// viewers that draw the world the simulator raycasts (swarm-view, through
// `swarm-world FILE --export-boxes OUT.json`).
//
// A pruned tree of a forest holds ~10^5 leaves; drawn one by one that is slow
// in a browser's software WebGL. Leaves are merged into boxes first: runs
// along z (trunks and walls become columns), then along x, then along y,
// wherever two boxes have the same cross-section and touch. The union of the
// boxes is exactly the union of the occupied leaves (no box covers a free cell).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}

namespace swarm::tools {

/// An axis-aligned box in W [m].
struct Box {
  Eigen::Vector3d min_W, max_W;
};

struct BoxSet {
  double resolution_m = 0.0;   // finest voxel edge of the tree
  size_t leaves = 0;           // occupied leaves of the (pruned) tree
  size_t voxels = 0;           // finest voxels they cover
  std::vector<Box> boxes;      // merged; their volumes add up to voxels * resolution^3
};

/// The occupied leaves of `tree`, merged into boxes (see above).
BoxSet occupiedBoxes(const octomap::OcTree& tree);

/// Writes `set` as JSON: {"source", "resolution_m", "leaves", "voxels",
/// "bounds_W": {"min", "max"} (null when empty), "boxes": [[x0, y0, z0, x1, y1, z1], ...]} [m].
void writeBoxesJson(std::ostream& os, const std::string& source, const BoxSet& set);

}  // namespace swarm::tools
