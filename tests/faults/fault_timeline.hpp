// A run's LCM log (the stock lcm-logger's DIR/swarm.lcmlog) read back as the
// timeline the fault tests judge: when each process last spoke, what every
// agent reported, who published the affine parameters, which commands went
// out. Times are the logger's wall-clock receive times [us] (one observer,
// one clock for every process), and simulated ticks where a message has one.
// Read through logio::RunTimeline, as every tool reads runs.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/sim_event_t.hpp"

namespace swarm::faulttest {

struct Stamp {
  int64_t log_utime = 0;  // [us] logger receive time
  int64_t tick = 0;
  int64_t seq = 0;
};

struct StatusStamp {
  int64_t log_utime = 0;
  swarmmsg::agent_status_t msg;
};

struct EventStamp {
  int64_t log_utime = 0;
  swarmmsg::sim_event_t msg;
};

struct ModeChange {
  int64_t tick = 0;
  int8_t mode = 0;  // drone_state_t.MODE_*
};

struct AffineStamp {
  int64_t log_utime = 0;
  int64_t tick = 0;
  int source_id = 0;
};

struct FaultTimeline {
  std::map<int, std::vector<Stamp>> poses;     // agent id -> SWARM_POSE_<id>
  std::map<int, std::vector<Stamp>> commands;  // drone id -> SWARM_CMD_<id>
  std::vector<AffineStamp> affines;
  std::map<int, std::vector<ModeChange>> modes;  // drone id -> drone_state_t.mode changes (first state included)
  std::vector<StatusStamp> statuses;
  std::vector<EventStamp> events;
  int64_t last_sim_log_utime = -1;   // newest message of the simulator (SENSE, TICK, SIM_STATUS, EVENT, RUN_INFO)
  int64_t last_sim_tick = -1;        // newest tick of a SWARM_TICK
  double dt_s = 0.01;
  std::vector<std::pair<int, int>> edges;  // from run_info_t (1-based ids)
  std::map<int, int8_t> roles;             // configured agent_pose_t.ROLE_* per id

  static FaultTimeline read(const std::string& log_path);

  /// First status of `agent` after `after_log_utime` that satisfies `pred`.
  std::optional<StatusStamp> firstStatus(int agent, int64_t after_log_utime,
                                         const std::function<bool(const swarmmsg::agent_status_t&)>& pred) const;
  /// Sim events of `kind` for `drone` (all drones when 0).
  std::vector<EventStamp> eventsOf(int8_t kind, int drone = 0) const;
  /// The tick at which `agent`'s pose sequence restarted (a new process), or -1.
  int64_t restartTick(int agent) const;
  /// The last pose of `agent` before its process was killed (before a restart), or nullopt.
  std::optional<Stamp> lastPoseBeforeRestart(int agent) const;
  /// First tick >= from_tick at which `drone` is in `mode` (-1: never).
  int64_t firstModeAt(int drone, int8_t mode, int64_t from_tick) const;
  /// Followers that share an edge with `agent`: the agents that read its pose.
  std::vector<int> followersNextTo(int agent) const;
  /// First status of `agent` after `after_log_utime` whose detail lists `neighbour` as stale.
  std::optional<StatusStamp> staleReport(int agent, int neighbour, int64_t after_log_utime) const;
};

}  // namespace swarm::faulttest
