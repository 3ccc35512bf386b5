#include "box_export.hpp"

#include <octomap/OcTree.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

namespace swarm::tools {
namespace {

// Boxes are merged on the tree's grid, in integer voxel units, so that
// "touching" and "same cross-section" are exact comparisons.
struct GridBox {
  std::array<int64_t, 3> lo, hi;  // [voxels] half-open
};

// Merges boxes that touch along `axis` and have equal extents on the other two.
std::vector<GridBox> mergeAlong(std::vector<GridBox> in, int axis) {
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  std::sort(in.begin(), in.end(), [&](const GridBox& p, const GridBox& q) {
    return std::tie(p.lo[a], p.hi[a], p.lo[b], p.hi[b], p.lo[axis]) <
           std::tie(q.lo[a], q.hi[a], q.lo[b], q.hi[b], q.lo[axis]);
  });
  std::vector<GridBox> out;
  for (const GridBox& g : in) {
    if (!out.empty()) {
      GridBox& last = out.back();
      if (last.lo[a] == g.lo[a] && last.hi[a] == g.hi[a] && last.lo[b] == g.lo[b] && last.hi[b] == g.hi[b] &&
          last.hi[axis] == g.lo[axis]) {
        last.hi[axis] = g.hi[axis];
        continue;
      }
    }
    out.push_back(g);
  }
  return out;
}

double metres(int64_t k, double res) { return std::round(k * res * 1e6) / 1e6; }  // no 0.30000000000000004 in the JSON

}  // namespace

BoxSet occupiedBoxes(const octomap::OcTree& tree) {
  BoxSet set;
  set.resolution_m = tree.getResolution();
  const double res = set.resolution_m;
  std::vector<GridBox> grid;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    const int64_t n = std::llround(it.getSize() / res);  // leaf edge [voxels]: 2^k
    GridBox g;
    for (int i = 0; i < 3; ++i) {
      g.lo[i] = std::llround(c(i) / res - 0.5 * n);
      g.hi[i] = g.lo[i] + n;
    }
    grid.push_back(g);
    ++set.leaves;
    set.voxels += static_cast<size_t>(n * n * n);
  }
  for (int axis : {2, 0, 1}) grid = mergeAlong(std::move(grid), axis);
  for (const GridBox& g : grid)
    set.boxes.push_back({Eigen::Vector3d(metres(g.lo[0], res), metres(g.lo[1], res), metres(g.lo[2], res)),
                         Eigen::Vector3d(metres(g.hi[0], res), metres(g.hi[1], res), metres(g.hi[2], res))});
  return set;
}

void writeBoxesJson(std::ostream& os, const std::string& source, const BoxSet& set) {
  nlohmann::json boxes = nlohmann::json::array();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const Box& b : set.boxes) {
    boxes.push_back({b.min_W.x(), b.min_W.y(), b.min_W.z(), b.max_W.x(), b.max_W.y(), b.max_W.z()});
    lo = lo.cwiseMin(b.min_W);
    hi = hi.cwiseMax(b.max_W);
  }
  nlohmann::json bounds = nullptr;
  if (!set.boxes.empty()) bounds = {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}};
  const nlohmann::json out = {{"source", source},      {"resolution_m", set.resolution_m}, {"leaves", set.leaves},
                              {"voxels", set.voxels},   {"bounds_W", bounds},               {"boxes", boxes}};
  os << out.dump() << "\n";
}

}  // namespace swarm::tools
