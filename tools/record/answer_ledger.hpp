// What the log holds of the lockstep barrier: the newest SWARM_TICK written
// and, per participant, the newest tick it has answered (a physical drone
// with its command on SWARM_CMD_<id>, a virtual leader with its pose on
// SWARM_POSE_<id>: the answers the simulator waits for, sim_node.cpp).
// Pure bookkeeping, no LCM and no clock: the recorder feeds it the ticks it
// decodes from what it writes, and publishes it in a recorder_ack_t.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace swarm::record {

class AnswerLedger {
 public:
  AnswerLedger(const std::vector<int>& physical_ids, const std::vector<int>& virtual_ids);

  /// Which message kind answers a tick on `channel`, if any: "CMD" for a
  /// physical drone's command channel, "POSE" for a virtual leader's pose
  /// channel, "TICK" for SWARM_TICK; nullopt for every other channel.
  std::optional<std::string> answerKind(const std::string& channel) const;

  /// Records that the log holds `tick` on `channel` (a channel answerKind
  /// accepts). Returns true when the newest tick it stands for advanced. An
  /// answer more than one tick ahead of the newest SWARM_TICK written is
  /// ignored (no true answer can be: the simulator waits for this log).
  bool written(const std::string& channel, int64_t tick);

  int64_t simTick() const { return sim_tick_; }
  /// Participant id -> newest tick answered in the log (-1: none yet).
  const std::map<int, int64_t>& answered() const { return answered_; }

 private:
  std::map<std::string, int> cmd_channels_, pose_channels_;  // channel -> participant id
  std::map<int, int64_t> answered_;
  int64_t sim_tick_ = -1;
};

}  // namespace swarm::record
