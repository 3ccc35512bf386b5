// Per-agent loop figures from each agent process's own statistics
// (agent_status_t: period, wake-up lateness against the absolute deadline,
// compute, deadline misses, message counters) and from /proc (CPU, memory,
// scheduling), and the same summarised over the fleet.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "launch_run.hpp"
#include "run_log.hpp"

namespace swarm::timing {

struct AgentFigures {
  int id = 0;
  int32_t pid = 0;
  bool done = false;              // ended with a final status
  std::string realtime;           // what the agent reports in effect (applyRealtime)
  std::string scheduling;         // what /proc shows for all its threads
  bool mlocked = false;           // VmLck > 0
  std::string cpus;               // affinity
  int64_t ticks = 0, deadline_misses = 0, deadlines_skipped = 0;  // misses counted strictly (LoopStats)
  double tick_rate_hz = 0;        // achieved, as the agent measured it
  double period_mean_us = 0, period_p99_us = 0, period_max_us = 0;
  double lateness_p50_us = 0, lateness_p99_us = 0, lateness_max_us = 0;
  double compute_mean_us = 0, compute_max_us = 0;
  int64_t msgs_received = 0, msgs_sent = 0, msgs_lost = 0, msgs_rejected = 0;
  int64_t msgs_late = 0, msgs_duplicate = 0, msgs_publish_failed = 0;
  double receive_rate_hz = 0;     // messages accepted per second while RUNNING
  std::optional<WindowUse> use;   // CPU and memory over the flying window
};

/// One agent per id (its last process; earlier ones of a restarted agent
/// are left out: their statistics start from zero again).
std::vector<AgentFigures> agentFigures(const RunLog& log, const LaunchResult& run, int64_t from_wall_us,
                                       int64_t to_wall_us);

struct Spread {
  double median = 0, max = 0, mean = 0;
};
Spread spreadOf(std::vector<double> values);

struct FleetFigures {
  int agents = 0;
  int64_t ticks = 0, deadline_misses = 0, deadlines_skipped = 0;
  int64_t deadlines = 0;           // ticks + deadlines_skipped: every deadline that came due
  double miss_rate = 0;            // deadline_misses / deadlines
  Spread tick_rate_hz;             // achieved tick rate over agents (median, max; min in tick_rate_min_hz)
  double tick_rate_min_hz = 0;
  int64_t msgs_lost = 0, msgs_late = 0, msgs_duplicate = 0, msgs_publish_failed = 0;
  double loop_rate_hz = 0;         // mean over agents of 1 / period_mean
  double loop_rate_min_hz = 0;     // the slowest agent's
  Spread period_p99_error_us;      // |p99 period - nominal period| over agents
  double period_max_us = 0;
  Spread lateness_p50_us, lateness_p99_us;
  double lateness_max_us = 0;
  Spread compute_mean_us;
  double compute_max_us = 0;
  Spread receive_rate_hz;
  Spread cpu_cores, wakeups_per_s, vm_rss_mb, rss_anon_mb, pss_mb;
  std::map<std::string, int> realtime_reported, scheduling_seen, cpus_seen;
  int mlocked = 0;
  int not_done = 0;                // agents without a final status
};

FleetFigures fleetFigures(const std::vector<AgentFigures>& agents, double period_us);

}  // namespace swarm::timing
