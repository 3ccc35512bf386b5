// Lockstep with --recorder-barrier: the simulator also waits until the
// recorder's log (swarm-record's recorder_ack_t) holds tick k and every
// command answering it that the simulator itself received. A recorder that
// never answers at start, or misses lockstep_dead_after ticks in a row, is no
// longer waited for (the log may then fall behind; said on stderr).
#pragma once

#include <cstdint>
#include <map>

#include "simulation/sim_core.hpp"
#include "swarmmsg/recorder_ack_t.hpp"

namespace swarm::sim {

class RecorderBarrier {
 public:
  explicit RecorderBarrier(int dead_after) : dead_after_(dead_after) {}
  void onAck(const swarmmsg::recorder_ack_t& m);
  /// The recorder has answered at least once.
  bool heard() const { return heard_; }
  /// Still waited for.
  bool live() const { return live_; }
  void giveUp() { live_ = false; }
  /// The log holds tick k and every answer to it that `core` holds (always
  /// true once the recorder is no longer waited for).
  bool holds(int64_t k, const simulation::SimCore& core) const;
  /// The barrier timed out on the recorder alone; returns true when that
  /// made it give up on the recorder.
  bool timedOut();
  int64_t timeouts() const { return timeouts_; }

 private:
  const int dead_after_;
  bool heard_ = false;
  bool live_ = true;
  int misses_ = 0;  // consecutive barrier timeouts
  int64_t timeouts_ = 0;
  int64_t sim_tick_ = -1;
  std::map<int, int64_t> answered_;  // agent id -> newest tick the log holds its command for
};

}  // namespace swarm::sim
