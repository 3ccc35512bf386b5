// One swarm-timing measurement: the baselines (a bare 100 Hz sleep loop,
// SCHED_OTHER and SCHED_FIFO + mlockall, and a bare LCM round trip on the
// run's URL) run on their own threads while swarm-launch runs the simulator
// and N agents in real time; afterwards the run's log, metrics.json and the
// /proc samples give every figure over the same window: from one second
// after the first tick to the last.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "agent_figures.hpp"
#include "launch_run.hpp"
#include "log_audit.hpp"
#include "run_log.hpp"
#include "samples.hpp"

namespace swarm::timing {

struct TimingOptions {
  std::string bin_dir;             // swarm-launch and the processes
  std::string scenario;            // scenario YAML
  std::optional<int> agents;       // --agents N
  std::string mode = "realtime";
  double duration_s = 20;          // [s]
  std::string run_dir;             // swarm-launch --out
  bool fifo = false;               // SCHED_FIFO for the simulator (priority 50) and agents (40)
  bool sim_fifo = false;           // SCHED_FIFO 50 for the simulator only
  bool mlock = false;              // mlockall in every process
  bool pin = false;                // simulator on the last CPU, agents on the others
  bool report = true;              // swarm-report after the run (metrics.json: messages_dropped)
  bool baselines = true;
  double warmup_s = 1.0;           // [s] left out after the first tick
};

struct LoopFigures {
  std::string in_effect;
  Percentiles lateness_us, period_us;
  double period_p99_error_us = 0;  // |p99 period - nominal|
  int64_t misses = 0;              // wake-ups later than the next deadline
};

struct RoundTripFigures {
  std::string in_effect;
  Percentiles rtt_us;
  int64_t sent = 0, answered = 0;
};

struct SimFigures {
  bool seen = false;               // a sim_status_t was in the log
  swarmmsg::sim_status_t last{};   // its final status
  std::optional<WindowUse> use;
  std::string scheduling, cpus;
  bool mlocked = false;
};

struct TimingResult {
  TimingOptions opt;
  std::string scenario_name, lcm_url;
  std::vector<int> agent_ids;
  int physical = 0;
  double period_us = 10000;        // nominal control period [us]
  LaunchResult launch;
  RunLog log;
  int64_t from_wall_us = 0, to_wall_us = 0;  // the window the figures cover
  std::vector<AgentFigures> agents;
  FleetFigures fleet;
  SimFigures sim;
  std::optional<WindowUse> logger;
  std::optional<LoopFigures> loop_other, loop_fifo;
  std::optional<RoundTripFigures> round_trip;
  LogAudit audit;
  nlohmann::json metrics;          // swarm-report's metrics.json (null when absent)
  nlohmann::json channel_audit;    // swarm-launch's log_audit.json: per channel (null when absent)
  std::string error;               // why the run gave no figures ("" when it did): "not measured"
};

/// Why the run's figures cannot stand ("" when they can): no simulator or
/// agent status in the log, an incomplete log (swarm-launch's log_audit.json),
/// no audit at all, or processes without a final status. The tool then says
/// "not measured" and exits non-zero instead of printing zeros.
std::string notMeasuredReason(const TimingResult& r);

/// Runs the measurement; the result holds the error when the run failed.
TimingResult runTiming(const TimingOptions& opt);

}  // namespace swarm::timing
