// The agent process's node: one drone's (or one virtual leader's) brain
// between the bus and its 100 Hz loop.
//
// Reads:  SWARM_SENSE_<id> (physical agents: state + range scan), SWARM_TICK,
//         SWARM_AFFINE, SWARM_SIM_STATUS (simulator heartbeat) and
//         SWARM_POSE_<j> of its neighbours only.
// Writes: SWARM_POSE_<id>, SWARM_CMD_<id> (physical), SWARM_AFFINE (the
//         acting pilot), SWARM_STATUS_<id> (10 Hz).
//
// Two clocks, one code path: in lockstep a tick starts when the simulator's
// data for tick k and the neighbours' poses of tick k-1 are in (or a timeout,
// counted); in real time a tick starts on an absolute 100 Hz deadline
// (clock_nanosleep TIMER_ABSTIME) with the newest data. Then the same step.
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

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autonomy/brain.hpp"
#include "bridge/bus.hpp"
#include "bridge/runtime.hpp"
#include "common/sequence_tracker.hpp"
#include "loop_stats.hpp"
#include "scenario/scenario.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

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

 private:
  // The last few poses of one neighbour: lockstep uses exactly tick k-1 even
  // when tick k has already arrived, so runs are deterministic.
  struct PoseHistory {
    static constexpr int kSize = 4;
    swarmmsg::agent_pose_t ring[kSize]{};
    int count = 0;
    void push(const swarmmsg::agent_pose_t& p);
    /// Newest pose with tick <= k (nullptr if none).
    const swarmmsg::agent_pose_t* atOrBefore(int64_t k) const;
  };
  // The same for the formation's affine parameters.
  struct AffineHistory {
    static constexpr int kSize = 4;
    swarmmsg::affine_t ring[kSize]{};
    int count = 0;
    void push(const swarmmsg::affine_t& a);
    const swarmmsg::affine_t* atOrBefore(int64_t k) const;
  };
  struct Neighbour {
    int id;
    swarmmsg::agent_pose_t last{};
    bool seen = false;
    int64_t last_seq = -1;
    SequenceTracker seqs;  // lost, late and duplicate poses of this neighbour
  };
  bool waitLockstepInputs(int64_t k);
  bool haveSimData(int64_t k) const;
  bool neighboursIn(int64_t k) const;
  autonomy::Inputs gatherInputs(int64_t k, double t_s, double dt_s);
  void publishOutputs(const autonomy::Outputs& out, int64_t k, double t_s);
  void publishStatus(int8_t state, const std::string& detail);
  /// Lost, late and duplicate poses over all neighbours (SequenceTracker's rule).
  SequenceCounts neighbourPoseCounts() const;
  void maybeStatus(int8_t state);
  bool simLost() const;
  /// True while a pilot that (re)started mid-run waits (up to pilot_lost_s of
  /// simulated time) for the parameters of a formation someone else flies.
  bool listeningForFormation(int64_t k);
  /// Publishes a status (and prints it) when the stale neighbours or the acted role changed this tick.
  void reportChanges(int64_t k);
  int64_t newestSimTick() const;

  scenario::ScenarioSpec spec_;
  int id_;
  AgentOptions opt_;
  std::unique_ptr<autonomy::AgentBrain> brain_;
  std::string realtime_;  // what applyRealtime put in effect
  std::unique_ptr<bridge::Bus> bus_;
  std::vector<std::string> sim_channels_;  // the simulator's message that starts a tick for this agent
  std::map<int, Neighbour> neighbours_;
  std::map<int, PoseHistory> history_;
  AffineHistory affine_history_;
  // Latest inputs.
  swarmmsg::drone_state_t state_{};
  swarmmsg::range_scan_t scan_{};
  swarmmsg::sim_tick_t tick_{};
  swarmmsg::affine_t affine_{};
  bool have_state_ = false, have_scan_ = false, have_tick_ = false, have_affine_ = false;
  bool run_ended_ = false;
  int64_t last_sim_msg_ns_ = -1;   // CLOCK_MONOTONIC of the last message from the simulator
  int64_t last_computed_tick_ = -1;
  double last_t_s_ = 0;             // time of the last step [s]
  int64_t newest_arrival_ns_ = 0;   // CLOCK_MONOTONIC when the newest simulator tick arrived
  // Outputs and counters.
  int64_t pose_seq_ = 0, cmd_seq_ = 0, affine_seq_ = 0;
  int64_t barrier_timeouts_ = 0, stale_inputs_ = 0;
  int stale_neighbours_ = 0;
  std::vector<int> stale_ids_, reported_stale_ids_;  // stale this tick / as last reported
  int reported_role_ = -1;
  int64_t first_seen_tick_ = -1;  // first simulator tick this process saw
  LoopStats stats_;
  int64_t last_status_ns_ = 0;
  int8_t last_state_ = -1;
};

}  // namespace swarm::agent
