// One point of the scale sweep: N agent processes flown in real time (with
// range sensing, through swarm-launch, measured by swarm-timing's library)
// and, optionally, the same N in lockstep for the simulated seconds per wall
// second.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace swarm::bench {

struct SweepOptions {
  std::string bin_dir;             // swarm-launch and the processes
  std::string scenario;            // a scenario that --agents resizes (scale_grid.yaml)
  std::vector<int> agents{5, 25, 50, 100};
  double duration_s = 15;          // [s] real-time flight per point
  double lockstep_duration_s = 5;  // [s] simulated per lockstep point (0: no lockstep)
  bool sim_fifo = false;           // SCHED_FIFO 50 for the simulator (when permitted)
  std::string run_root;            // run folders: <run_root>/realtime-<N>, lockstep-<N>
};

struct SweepPoint {
  int agents = 0, physical = 0;
  std::string error;               // "" when the real-time run gave figures
  // real time
  double realtime_factor = 0;      // simulated s / wall s of the simulator
  int64_t ticks = 0, deadline_misses = 0;  // misses counted strictly (late ticks + skipped periods)
  int64_t deadlines = 0, deadlines_skipped = 0;
  double miss_rate = 0;                    // deadline_misses / deadlines
  double tick_rate_min_hz = 0;             // the slowest agent's achieved tick rate
  double loop_rate_min_hz = 0;
  double lateness_p99_median_us = 0, lateness_max_us = 0;
  double bare_lateness_p99_us = 0;  // same-run bare sleep loop
  double e2e_p50_us = 0, e2e_p99_us = 0;
  double rx_median_hz = 0, rx_max_hz = 0;         // messages accepted per second, per agent
  double wakeups_median_hz = 0, wakeups_max_hz = 0;
  double cpu_median = 0, cpu_max = 0;             // [fraction of one core] per agent
  double rss_median_mb = 0, rss_max_mb = 0, anon_median_mb = 0, pss_median_mb = 0;
  double sim_tick_mean_us = 0, sim_tick_p99_us = 0;
  double sim_cpu = 0, sim_rss_mb = 0, logger_cpu = 0;
  double total_cpu = 0;            // [cores] every process of the run
  int64_t msgs_missing = 0, msgs_reported = 0, kernel_drops = 0;
  int64_t publish_failed = 0;                     // publishes LCM refused, every process
  int64_t seq_holes = 0, seq_late = 0, seq_duplicate = 0;  // in the log (SequenceTracker)
  // lockstep
  std::optional<double> lockstep_factor;  // simulated s per wall s
  std::string lockstep_error;
};

/// Runs one point (real time, then lockstep when asked).
SweepPoint runPoint(const SweepOptions& opt, int agents);

nlohmann::json pointJson(const SweepPoint& p);

}  // namespace swarm::bench
