// One simulator tick as a library: the fleet set up from the scenario, each
// drone's sensing, command submission with the bookkeeping the lockstep
// barrier needs (which agent answered which tick, who is live), and the
// physics of one control tick. swarm-sim translates between this and the
// bus; the in-process swarm drives the very same class without a bus.
//
// Pure: no LCM, no clock. The caller says which tick it is (beginTick) and
// waits for the barrier itself (with whatever clock it has).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/sequence_tracker.hpp"
#include "dynamics/airframe.hpp"
#include "scenario/scenario.hpp"
#include "simulation/drone_sense.hpp"
#include "simulation/fleet.hpp"
#include "world/world.hpp"

namespace swarm::simulation {

/// The fleet's configuration from a scenario (the one rule for every simulator).
FleetConfig fleetConfig(const scenario::ScenarioSpec& spec);
/// (id, start position) of every physical drone of the scenario.
std::vector<std::pair<int, Eigen::Vector3d>> fleetStarts(const scenario::ScenarioSpec& spec);

class SimCore {
 public:
  /// One agent as the barrier sees it.
  struct AgentTrack {
    int id = 0;
    bool physical = false;
    bool ready = false;              // said READY or RUNNING
    bool live = true;                // lockstep: the barrier waits for it
    int misses = 0;                  // consecutive barrier timeouts
    int64_t cmd_tick = -1;           // newest tick answered: an accepted command (physical) or a pose (virtual)
    SequenceTracker cmd_seqs;        // lost, late and duplicate commands of this agent
    int64_t pose_tick = -1, pose_seq = -1;  // virtual agents: newest pose accepted
  };
  /// An agent the barrier stopped waiting for at this timeout.
  struct LostAgent {
    int id = 0;
    bool physical = false;
    int misses = 0;
  };
  struct Submitted {
    CommandCheck check;
    bool rejoined = false;           // the agent was lost to the barrier and answered again
  };

  /// Builds the airframe, the world and the fleet from the scenario.
  explicit SimCore(const scenario::ScenarioSpec& spec);
  /// The same with a world already built (and, if given, other starts).
  SimCore(const scenario::ScenarioSpec& spec, std::shared_ptr<const world::World> world,
          const std::vector<std::pair<int, Eigen::Vector3d>>& starts);

  const scenario::ScenarioSpec& spec() const { return spec_; }
  const Fleet& fleet() const { return *fleet_; }
  const world::World& world() const { return *world_; }
  const dynamics::Airframe& airframe() const { return airframe_; }
  /// Physics steps per control tick (at least one).
  int substeps() const { return substeps_; }
  /// Control ticks in the scenario's duration.
  int64_t ticks() const;

  /// The current control tick is k (t = k dt_control): commands are judged against it.
  void beginTick(int64_t k);
  int64_t tick() const { return tick_; }
  double t_s() const { return t_s_; }

  /// What fleet drone `index` is sent at the current tick (its sensor's own RNG stream advances).
  void sense(int index, DroneSense& out);

  /// A command for drone `id` computed from tick `cmd.tick`, at the current tick.
  Submitted submit(int id, const Command& cmd);
  /// A command refused before it reached the fleet (by the transport: wrong channel).
  void rejectCommand() { ++commands_rejected_; }
  /// A virtual agent's pose of tick `tick` (its answer to the barrier); false
  /// when refused: not a virtual agent, or stale, duplicated or replayed.
  bool virtualPose(int id, int64_t tick, int64_t seq, bool* rejoined = nullptr);
  /// Agent `id` said READY or RUNNING.
  void markReady(int id);
  /// Every agent said it is ready.
  bool allReady() const;
  /// Start without the agents that are not ready (the barrier will not wait for them); their ids.
  std::vector<int> dropUnready();

  /// Every live agent answered tick k.
  bool agentsIn(int64_t k) const;
  /// The barrier for tick k timed out: counts a timeout per live agent that
  /// did not answer and returns those now lost (lockstep_dead_after in a row).
  std::vector<LostAgent> barrierTimedOut(int64_t k);
  const std::map<int, AgentTrack>& agents() const { return agents_; }

  /// Physics step s (0..substeps-1) of the current tick.
  void physicsStep(int s, std::vector<FleetEvent>& events);
  /// End of the current tick: collisions and clearances at t + dt.
  void endTick(std::vector<FleetEvent>& events);
  /// The whole current tick: every physics step, then endTick.
  void advance(std::vector<FleetEvent>& events);

  int64_t commandsApplied() const { return commands_applied_; }
  int64_t commandsRejected() const { return commands_rejected_; }
  int64_t barrierTimeouts() const { return barrier_timeouts_; }
  /// Lost, late and duplicate commands over all agents (SequenceTracker's rule).
  SequenceCounts commandCounts() const;

 private:
  bool answered(AgentTrack& a, int64_t tick);

  scenario::ScenarioSpec spec_;
  dynamics::Airframe airframe_;
  std::shared_ptr<const world::World> world_;
  std::unique_ptr<Fleet> fleet_;
  std::map<int, AgentTrack> agents_;
  int substeps_ = 1;
  int64_t tick_ = 0;
  double t_s_ = 0;
  int64_t commands_applied_ = 0, commands_rejected_ = 0, barrier_timeouts_ = 0;
  std::vector<NearbyDrone> nearby_;  // scratch
};

}  // namespace swarm::simulation
