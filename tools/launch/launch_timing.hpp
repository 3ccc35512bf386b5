// The whole command's figure: how fast a user gets a run, start to report,
// beside the simulator's own real-time factor. Phases (steady clock):
//   start-up   validation, recorder, logger warm-up, process start
//   flight     the simulator's process, from its start to its exit
//   shutdown   agents ending, the log audit, the recorder's stop
//   report     swarm-report without its plots (its own report_timing.json)
//   plots      gnuplot (from report_timing.json; 0 with --no-plots)
// real-time factor of the command = simulated seconds / wall seconds from
// the launcher's start until the report is done.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace swarm::launch {

struct LaunchTiming {
  using Clock = std::chrono::steady_clock;
  Clock::time_point start = Clock::now(), flight_start, flight_end, report_start, end;
  double simulated_s = 0.0;                 // [s] the flight's simulated time
  std::optional<double> sim_realtime_factor;  // the simulator's own (sim_status_t.realtime_factor)
  std::optional<double> report_plots_s;       // [s] from DIR/report_timing.json

  double wallS() const { return seconds(start, end); }
  double realtimeFactor() const { return wallS() > 0 ? simulated_s / wallS() : 0.0; }
  nlohmann::json toJson() const;
  /// "whole command: 40.0 s flown in 9.1 s wall = 4.4x real time (simulator 19.9x); start-up 0.62 s, ..."
  std::string summary() const;

  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }
};

/// Reads the simulator's real-time factor (metrics.json sim_status) and the
/// report's plot time (report_timing.json) from the run folder, when there.
void readReportFigures(const std::string& run_dir, LaunchTiming& t);

}  // namespace swarm::launch
