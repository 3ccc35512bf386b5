// Per-agent tracks for the plots. Filtering the tick-ordered CSV by id costs
// gnuplot one pass over the whole file, with an expression per row, for each
// agent and panel (4.3 s of a 40 s run's report for 7 agents; minutes at 100
// agents); this file lists each agent's samples together, blocks separated
// by a blank line (gnuplot starts a new line there), so a line reads its own
// block (`every :::b::b`) and a large swarm draws in one pass with `lc
// variable`. Decimated to at most `max_points` per agent when the swarm has
// more than `few_agents` agents; a small swarm keeps every sample up to
// `max_points_few` per agent (200 s at 100 Hz), a longer run every 2nd, 4th, ...
//   plots/tracks.csv  id,t_s,x_m,y_m,z_m,ax_m_s2,ay_m_s2,az_m_s2
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tick_frame.hpp"

namespace swarm::report {

class PlotTracks : public FrameObserver {
 public:
  PlotTracks(size_t few_agents, int max_points = 1000, int max_points_few = 20000)
      : few_agents_(few_agents), max_points_(max_points), max_points_few_(max_points_few) {}
  void onFrame(const TickFrame& frame) override;
  /// Writes `path`; throws std::runtime_error naming it on failure.
  void write(const std::string& path) const;
  /// The agents with samples, in the order of their blocks in the file.
  std::vector<int> ids() const;

 private:
  struct Point {
    int64_t utime;
    Eigen::Vector3d p_W, a_W;
  };
  size_t few_agents_;
  int max_points_, max_points_few_;
  int64_t frames_ = 0;
  int64_t stride_ = 1;  // keep every stride-th frame; doubles when an agent's track is full
  std::map<int, std::vector<Point>> tracks_;
};

}  // namespace swarm::report
