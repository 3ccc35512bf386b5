// The agent process's node: one drone's (or one virtual leader's) brain
// between the bus and its 100 Hz loop.
//
// Reads:  SWARM_SENSE_<id> (physical agents: state + range scan), SWARM_TICK,
//         SWARM_AFFINE, SWARM_SIM_STATUS (simulator heartbeat) and
//         SWARM_POSE_<j> of its neighbours only.
// Writes: SWARM_POSE_<id>, SWARM_CMD_<id> (physical), SWARM_AFFINE (the
//         acting pilot), SWARM_STATUS_<id> (10 Hz).
//
// Two clocks, one code path: the TickClock (tick_clock.hpp) says when a step
// runs and what time it sees, lockstep or real time; the step is the same.
//
// Faults: the simulator counts as lost when it has been silent for
// sim_lost_timeout_s less three control periods (the loop checks once a
// period, so it notices within sim_lost_timeout_s of the simulator's last
// message, with a period to spare for a late wake-up);
// the agent then stops commanding, publishes STATE_SIM_LOST and exits after
// sim_lost_exit_s. A neighbour whose newest pose is older than
// neighbour_stale_s is stale; every change of the set of stale neighbours and
// of the acted role is published at once as a status with a detail (and
// printed), so the moment of detection is in the log.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "autonomy/agent_loop.hpp"
#include "bridge/bus.hpp"
#include "bridge/runtime.hpp"
#include "tick_clock.hpp"
#include "scenario/scenario.hpp"

namespace swarm::agent {

struct AgentOptions {
  bridge::RealtimeOptions realtime;
  bool verbose = false;
};

class AgentNode {
 public:
  AgentNode(const scenario::ScenarioSpec& spec, int id, const AgentOptions& opt);
  ~AgentNode();
  /// Runs until the simulator ends the run (0), a signal (130) or the
  /// simulator is gone for sim_lost_exit_s (3).
  int run();
  /// The process's bus (its per-channel publish counts for the exit report).
  const bridge::Bus& bus() const { return *bus_; }
  bridge::Bus& bus() { return *bus_; }
  /// The agent's tick (what it accepted, its histories, its decisions).
  autonomy::AgentLoop& loop() { return *loop_; }
  /// Publishes what one step sends (the pose, the acting pilot's parameters, a command).
  void publish(const autonomy::StepMessages& m);

 private:
  void publishStatus(int8_t state, const std::string& detail);
  void maybeStatus(int8_t state);
  bool simLost() const { return loop_->simLost(bridge::monoNowNs()); }
  /// Publishes a status (and prints it) when the stale neighbours or the acted role changed this tick.
  void reportChanges(int64_t k);

  scenario::ScenarioSpec spec_;
  int id_;
  AgentOptions opt_;
  std::unique_ptr<autonomy::AgentLoop> loop_;
  std::string realtime_;  // what applyRealtime put in effect
  std::unique_ptr<bridge::Bus> bus_;
  std::unique_ptr<TickClock> clock_;  // when steps run: lockstep or real time (tick_clock.hpp)
  int64_t last_status_ns_ = 0;
  int8_t last_state_ = -1;
};

}  // namespace swarm::agent
