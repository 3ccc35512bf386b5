// Generated formations for scale runs (`swarm-launch --agents N`): a 2D grid
// or a 3D lattice of N agents, with edges that make it universally rigid
// (every cell braced by both diagonals plus edges two steps along each axis;
// the stress design certifies it), d+1 leaders (the pilot in the middle of the front row,
// the others at the front corner, behind it and, in 3D, above it), and an
// irregular start on the ground.
#pragma once

#include <Eigen/Dense>

#include <random>
#include <string>
#include <vector>

#include "formation/formation_spec.hpp"

namespace swarm::scenario {

struct Lattice {
  formation::FormationSpec formation;
  int pilot_id = 1;
  std::vector<int> virtual_ids;               // the other leaders
  std::vector<Eigen::Vector3d> start_positions;  // index id-1, on the ground (z = 0)
};

/// generator: "grid2d" (N >= 4) or "lattice3d" (N >= 7). spacing_m > 0. The start
/// is the nominal grid (scaled by 1.3 so drones start apart) with a seeded
/// horizontal jitter of up to jitter_m. Throws std::invalid_argument.
/// leader_spacing > 0 adds physical leaders at every leader_spacing-th grid
/// node (column and row): far from the front, followers are then pinned by
/// nearby leaders instead of only by the front row, which large grids need
/// to converge in seconds rather than minutes.
Lattice generateLattice(const std::string& generator, int num_agents, double spacing_m, double jitter_m, uint64_t seed,
                        int leader_spacing = 0);

}  // namespace swarm::scenario
