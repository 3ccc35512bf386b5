// Everything swarm-report writes after the run has been read: metrics.json,
// events.csv, formation snapshots, the obstacles' footprint and the plots.
// (The per-tick CSV series are written while reading, by TimeSeriesCsv.)
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "plot_tracks.hpp"
#include "run_metrics.hpp"

namespace swarm::report {

/// Writes `j` (pretty-printed) to `path`; throws std::runtime_error naming the file on failure.
void writeJsonFile(const std::string& path, const nlohmann::json& j);

struct PlotOptions {
  std::string out_dir;                      // DIR; scripts and images go to DIR/plots
  bool pdf = true;
  std::string world_override;               // --world: use this .bt instead of run_info.world_path
  std::vector<std::string> search_dirs;     // where a relative world_path may be (log dir, cwd)
  double band_half_height_m = 0.5;          // [m] obstacles this far above/below the flown heights are drawn
  bool has_snapshots = false;               // DIR/formation_snapshots.csv has segments to draw
  const PlotTracks* tracks = nullptr;       // every agent's track, written to plots/tracks.csv (required)
  int jobs = 1;                             // gnuplot processes at a time
};

struct PlotOutcome {
  std::vector<std::string> notes;           // one line each: what was drawn, skipped or failed
  std::vector<std::string> images;          // files written (relative to DIR)
};

/// Writes DIR/obstacles.csv (when a world is found) and DIR/plots/*.gp, then
/// runs gnuplot on them when it is installed. Never throws for a missing
/// world or gnuplot: those are notes. Throws std::runtime_error when a file cannot be written.
PlotOutcome writePlots(const RunMetrics& m, const PlotOptions& options);

}  // namespace swarm::report
