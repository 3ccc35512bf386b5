// gnuplot scripts for the paper-style figures, written to DIR/plots/ and fed
// from the CSV files in DIR (so a user can edit and re-run them:
// `cd DIR/plots && gnuplot trajectories.gp`). Each script writes NAME.png
// (pngcairo) and, when asked, NAME.pdf (pdfcairo):
//
//   trajectories    top view: every agent's path, the obstacles' footprint,
//                   the formation shape at a few instants        (paper figs 7, 10, 13, 16, 19)
//   tracking_error  formation error and per-follower errors over time, the
//                   tolerance, avoidance episodes shaded          (figs 8, 11, 14, 17, 20)
//   accelerations   commanded accelerations per axis over time   (figs 9, 12, 15, 18, 21)
//   safety          minimum obstacle clearance and minimum inter-drone distance over time
#pragma once

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace swarm::report {

struct PlotAgent {
  int id = 0;
  std::string role;  // roleName()
};

struct PlotContext {
  std::string title;                      // scenario name (may be "")
  std::vector<PlotAgent> agents;          // agents with positions, by id
  std::vector<int> followers;             // columns of tracking_error.csv
  int dimension = 2;
  double tolerance_m = 0.0;               // 0: no tolerance line
  double body_radius_m = 0.0;             // largest drone radius (0: unknown)
  std::vector<std::pair<double, double>> avoidance_s;  // [s] episodes to shade
  bool has_obstacles = false;             // ../obstacles.csv has cells
  bool has_snapshots = false;             // ../formation_snapshots.csv has segments
  std::vector<int> track_ids;             // the agents' blocks in plots/tracks.csv, in file order (plot_tracks.hpp)
  bool use_tracks = false;                // many agents: draw them from tracks.csv in one pass, no legend
  Eigen::Vector2d xy_min = Eigen::Vector2d::Zero(), xy_max = Eigen::Vector2d::Zero();  // [m] plot window
};

/// Above this many agents every agent's line comes from one gnuplot pass over
/// tracks.csv (decimated) and the legend is off; up to it each agent has its
/// own titled line from its own block, every sample kept.
constexpr size_t kMaxAgentLines = 14;

struct PlotScript {
  std::string name;  // file stem: NAME.gp -> NAME.png / NAME.pdf
  std::string text;
};

std::vector<PlotScript> plotScripts(const PlotContext& ctx, bool pdf);

}  // namespace swarm::report
