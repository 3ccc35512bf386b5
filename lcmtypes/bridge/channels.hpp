// Channel names of the swarm. Every per-drone channel carries the 1-based
// agent id as a suffix, so a message can be checked against its channel.
//
//   SWARM_SENSE_<id>   drone_sense_t   simulator -> agent <id>     100 Hz
//                      (its drone_state_t and range_scan_t in one message)
//   SWARM_CMD_<id>     command_t       agent <id> -> simulator     100 Hz
//   SWARM_POSE_<id>    agent_pose_t    agent <id> -> neighbours    100 Hz
//   SWARM_STATUS_<id>  agent_status_t  agent <id> -> tools          10 Hz
//   SWARM_AFFINE       affine_t        pilot -> all agents         100 Hz
//   SWARM_TICK         sim_tick_t      simulator -> all            100 Hz
//   SWARM_EVENT        sim_event_t     simulator -> tools         on event
//   SWARM_SIM_STATUS   sim_status_t    simulator -> tools            1 Hz
//   SWARM_RUN_INFO     run_info_t      simulator -> tools      start + 0.2 Hz
//   SWARM_RECORDER     recorder_ack_t  swarm-record -> simulator  lockstep, per tick
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarm::bridge {

inline const std::string kPrefix = "SWARM_";

std::string senseChannel(int id);
std::string commandChannel(int id);
std::string poseChannel(int id);
std::string statusChannel(int id);
inline const std::string kAffineChannel = "SWARM_AFFINE";
inline const std::string kTickChannel = "SWARM_TICK";
inline const std::string kEventChannel = "SWARM_EVENT";
inline const std::string kSimStatusChannel = "SWARM_SIM_STATUS";
inline const std::string kRunInfoChannel = "SWARM_RUN_INFO";
inline const std::string kRecorderChannel = "SWARM_RECORDER";

/// Every channel of a swarm of `num_agents` agents (ids 1..num_agents).
std::vector<std::string> swarmChannels(int num_agents);

/// The id suffix of a per-drone channel ("SWARM_CMD_12" -> 12), or nullopt
/// when the channel has no valid numeric suffix.
std::optional<int> channelId(const std::string& channel);

/// The kind part of a channel ("SWARM_CMD_12" -> "CMD", "SWARM_TICK" -> "TICK").
std::string channelKind(const std::string& channel);

}  // namespace swarm::bridge
