#include "scenario/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <set>
#include <stdexcept>

namespace swarm::scenario {
namespace {

// Agents are laid out column by column from the front (largest x) so the
// leaders, numbered first, sit in the front row.
struct Grid {
  int rows = 1, cols = 1, layers = 1;  // rows along y, cols along x (front = col 0), layers along z
};

}  // namespace

Lattice generateLattice(const std::string& generator, int n, double spacing_m, double jitter_m, uint64_t seed,
                        int leader_spacing) {
  const bool three_d = generator == "lattice3d";
  if (!three_d && generator != "grid2d") throw std::invalid_argument("unknown generator '" + generator + "'");
  const int d = three_d ? 3 : 2;
  // 2D: d + 2. 3D: the four leaders span a front column and the column
  // behind it, and the front column of two 3-row layers holds 6 agents, so
  // the column behind exists from the 7th on.
  const int min_agents = three_d ? 7 : d + 2;
  if (n < min_agents)
    throw std::invalid_argument("a " + generator + " needs at least " + std::to_string(min_agents) + " agents");
  if (!(spacing_m > 0)) throw std::invalid_argument("spacing must be > 0");

  Grid g;
  if (three_d) {
    g.layers = 2;
    const int per_layer = (n + 1) / 2;
    g.rows = std::max(3, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(per_layer)))));
    g.cols = (per_layer + g.rows - 1) / g.rows;
  } else {
    g.rows = std::max(3, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    g.cols = (n + g.rows - 1) / g.rows;
  }
  // Slot (col, row, layer) -> agent index, filling front columns first.
  std::vector<std::array<int, 3>> slot_of;
  for (int c = 0; c < g.cols && static_cast<int>(slot_of.size()) < n; ++c)
    for (int l = 0; l < g.layers && static_cast<int>(slot_of.size()) < n; ++l)
      for (int r = 0; r < g.rows && static_cast<int>(slot_of.size()) < n; ++r) slot_of.push_back({c, r, l});
  // The pilot (id 1) in the middle of the front row, the other leaders at a
  // front corner, behind it (and above it, in 3D): reorder so those slots
  // come first.
  auto find = [&](int c, int r, int l) {
    for (size_t i = 0; i < slot_of.size(); ++i)
      if (slot_of[i][0] == c && slot_of[i][1] == r && slot_of[i][2] == l) return static_cast<int>(i);
    return -1;
  };
  std::vector<int> order;
  // Front corner and the corner behind it: never collinear with the pilot.
  std::vector<int> lead = {find(0, g.rows / 2, 0), find(0, 0, 0), find(1, 0, 0)};
  if (three_d) lead.push_back(find(0, 0, 1));
  std::set<int> used;
  for (int i : lead) {
    if (i < 0 || used.count(i)) throw std::invalid_argument("grid too small for its leaders");
    order.push_back(i);
    used.insert(i);
  }
  for (int i = 0; i < n; ++i)
    if (!used.count(i)) order.push_back(i);

  Lattice out;
  formation::FormationSpec& f = out.formation;
  f.name = generator + "-" + std::to_string(n);
  f.dimension = d;
  std::vector<int> id_of_slot(static_cast<size_t>(n));
  for (int id = 1; id <= n; ++id) {
    const auto& s = slot_of[static_cast<size_t>(order[static_cast<size_t>(id - 1)])];
    id_of_slot[static_cast<size_t>(order[static_cast<size_t>(id - 1)])] = id;
    const double y = (s[1] - (g.rows - 1) / 2.0) * spacing_m;
    f.nominal.emplace_back(-s[0] * spacing_m, y, three_d ? s[2] * spacing_m : 0.0);
  }
  for (int i = 1; i <= static_cast<int>(lead.size()); ++i) f.leader_ids.push_back(i);
  if (leader_spacing > 0)
    for (int id = static_cast<int>(lead.size()) + 1; id <= n; ++id) {
      const auto& sl = slot_of[static_cast<size_t>(order[static_cast<size_t>(id - 1)])];
      if (sl[0] % leader_spacing == leader_spacing - 1 && sl[1] % leader_spacing == leader_spacing - 1)
        f.leader_ids.push_back(id);
    }
  // Edges: every cell braced by both diagonals, plus "skip" edges two steps
  // along each axis. Braced cells alone fold along grid lines (into a higher
  // dimension, so the grid is not universally rigid); a skip edge spans each
  // fold line and stops that.
  std::set<std::pair<int, int>> edges;
  for (size_t a = 0; a < slot_of.size(); ++a)
    for (size_t b = a + 1; b < slot_of.size(); ++b) {
      const int dc = std::abs(slot_of[a][0] - slot_of[b][0]);
      const int dr = std::abs(slot_of[a][1] - slot_of[b][1]);
      const int dl = std::abs(slot_of[a][2] - slot_of[b][2]);
      const int steps = dc + dr + dl;
      const bool neighbour = dc <= 1 && dr <= 1 && dl <= 1 && steps > 0 && steps < 3;  // no cube body diagonals
      const bool skip = steps == 2 && (dc == 2 || dr == 2 || dl == 2);
      if (!neighbour && !skip) continue;
      const int i = id_of_slot[a], j = id_of_slot[b];
      edges.insert({std::min(i, j), std::max(i, j)});
    }
  f.edges.assign(edges.begin(), edges.end());
  for (const auto& r : f.nominal) f.wing.push_back(std::abs(r.y()) < 1e-9 ? 0 : (r.y() > 0 ? 1 : -1));

  out.pilot_id = 1;
  for (int i = 2; i <= static_cast<int>(lead.size()); ++i) out.virtual_ids.push_back(i);
  std::mt19937_64 rng(seed ^ 0x1a77ce5ULL);
  std::uniform_real_distribution<double> u(-jitter_m, jitter_m);
  for (const auto& r : f.nominal) {
    // The upper layer of a 3D lattice starts shifted half a cell back so no
    // two drones share a spot on the ground.
    const double layer_shift = r.z() > 0 ? -0.65 * spacing_m : 0.0;
    out.start_positions.emplace_back(1.3 * r.x() + layer_shift + u(rng), 1.3 * r.y() + u(rng), 0.0);
  }
  return out;
}

}  // namespace swarm::scenario
