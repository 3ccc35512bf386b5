// What a run's LCM log (the stock lcm-logger's) says about timing and
// completeness: the statuses every agent process and the simulator published
// (their own timing statistics and message counters), the wall time of every
// tick, and for every publisher how many of its messages are in the log and
// where its sequence numbers jump.
//
// Publishers: the simulator owns SWARM_SENSE_*, SWARM_TICK, SWARM_EVENT,
// SWARM_SIM_STATUS and SWARM_RUN_INFO; agent i owns every other channel with
// suffix _i and the SWARM_AFFINE messages whose source_id is i. Anything else
// (LCM's own "#!" channels, TIMING_PING/PONG, foreign traffic) is counted
// apart.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/sim_status_t.hpp"

namespace swarm::timing {

/// One agent process (a restarted agent has several).
struct AgentProcessLog {
  int agent_id = 0;
  int32_t pid = 0;
  std::string realtime;                              // detail of its READY status: what applyRealtime put in effect
  std::optional<swarmmsg::agent_status_t> first_running;  // first RUNNING status
  std::optional<swarmmsg::agent_status_t> last_running;   // last RUNNING status
  std::optional<swarmmsg::agent_status_t> last;           // last status of any state
  bool done() const { return last && last->state == swarmmsg::agent_status_t::STATE_DONE; }
};

/// Messages of one publisher found in the log.
struct PublisherLog {
  int64_t logged = 0;
  // Its per-channel sequences (POSE/CMD/AFFINE seq, SENSE/TICK tick) as the
  // log holds them, by SequenceTracker's rule: numbers never logged (holes),
  // logged after a later one (late, not missing), logged twice (duplicate).
  int64_t seq_gaps = 0, seq_late = 0, seq_duplicate = 0;
  std::map<std::string, int64_t> per_kind;  // "POSE" -> count
};

struct RunLog {
  std::map<std::pair<int, int32_t>, AgentProcessLog> agents;  // (agent id, pid)
  std::optional<swarmmsg::sim_status_t> sim_last;              // the simulator's last status
  PublisherLog sim;
  std::map<int, PublisherLog> agent_publishers;                // agent id
  int64_t other_messages = 0;       // channels of no swarm publisher
  int64_t unattributed = 0;         // swarm channels that did not decode (no publisher known)
  int64_t first_tick_wall_us = 0;   // sim_tick_t.wall_utime of tick 0 (0: none)
  int64_t last_tick_wall_us = 0;    // of the last running tick
  int64_t running_ticks = 0;        // SWARM_TICK messages with running = 1
  int64_t events = 0;               // log events read
  std::string damage;               // LogReader::damageReport() ("" for a clean log)
};

/// Reads the log at `path`; throws std::runtime_error when it cannot be opened.
RunLog readRunLog(const std::string& path);

}  // namespace swarm::timing
