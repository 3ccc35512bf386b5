// One agent's tick as a library: what it accepts of the simulator's data,
// its neighbours' poses and the formation's parameters, the short history
// it keeps of them, which of them a tick uses (exactly tick k-1 in lockstep,
// so runs are deterministic; the newest in real time), when the lockstep
// barrier is met, when a neighbour or the simulator counts as stale or lost,
// and the messages a step produces (pose, affine parameters, command) with
// their sequence numbers. swarm-agent translates between this and the bus;
// the in-process swarm drives the very same class without a bus.
//
// Pure: no LCM, no clock. Times of arrival are passed in (now_ns) where a
// decision depends on them.
#pragma once

#include <Eigen/Dense>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autonomy/brain.hpp"
#include "common/sequence_tracker.hpp"
#include "scenario/scenario.hpp"
#include "simulation/drone_sense.hpp"
#include "simulation/fleet.hpp"

namespace swarm::autonomy {

/// agent_pose_t.FLAG_* (tied to the constants in the bridge).
enum PoseFlag : int { kPoseAirborne = 1, kPoseAvoiding = 2, kPoseDegraded = 4, kPoseReconfiguring = 8 };

/// A pose an agent shares with its neighbours (agent_pose_t).
struct PoseMessage {
  int64_t utime = 0;                // [us] t_k
  int64_t tick = -1;
  int64_t seq = 0;
  int agent_id = 0;
  int role = 0;                     // scenario::Role
  int flags = 0;                    // PoseFlag bits
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_cmd_W = Eigen::Vector3d::Zero(), a_W = Eigen::Vector3d::Zero();
};

/// The formation's affine parameters as the acting pilot publishes them (affine_t).
struct AffineMessage {
  int64_t utime = 0;                // [us] time the parameters hold for
  int64_t tick = -1;
  int64_t seq = 0;
  int source_id = 0;
  int dimension = 2;
  formation::AffineState s;
};

/// What one step sends.
struct StepMessages {
  Outputs out;                      // the brain's outputs
  PoseMessage pose;
  bool has_affine = false;
  AffineMessage affine;
  bool has_command = false;
  simulation::Command command;      // for drone id(), computed at utime
  int64_t command_utime = 0;
};

/// [us] of a simulation time, as every message carries it.
int64_t toUtime(double t_s);

class AgentLoop {
 public:
  /// Throws std::invalid_argument if `id` is not in the formation.
  AgentLoop(const scenario::ScenarioSpec& spec, const formation::StressDesign& stress,
            const dynamics::Airframe& airframe, int id);
  ~AgentLoop();

  int id() const { return id_; }
  const AgentBrain& brain() const { return *brain_; }
  bool physical() const { return brain_->physical(); }

  // ---- Inputs. Each returns false when the message is refused.
  /// The simulator's data for this drone (physical agents): refused when it
  /// names another drone, holds a non-finite state, is older than the one
  /// held or has implausibly many beams or nearby drones.
  bool onSense(const simulation::DroneSense& m);
  /// The simulator's tick (the clock of a virtual agent); refused when older.
  bool onSimTick(int64_t tick, bool running);
  /// The formation's parameters: only from affineSources(), newest tick
  /// first, on a tie the better-ranked source. Our own looped back is
  /// accepted and ignored.
  bool onAffine(const AffineMessage& m);
  /// Neighbour j's pose: refused unless finite, from j, and newer than the
  /// last accepted (tick, seq). Counted for lost/late/duplicate either way.
  bool onNeighbourPose(int j, const PoseMessage& m);
  /// A message from the simulator arrived at now_ns (any clock, same as simLost's).
  void simHeard(int64_t now_ns) { last_sim_ns_ = now_ns; }

  // ---- Decisions.
  /// Newest tick of the simulator's data this agent holds (-1: none yet).
  int64_t newestSimTick() const;
  /// The simulator ended the run (its last tick says so).
  bool runEnded() const { return run_ended_; }
  /// Lockstep: tick k may start (the simulator's data of k and the live
  /// neighbours' poses and the formation's parameters of k-1 are in).
  bool lockstepReady(int64_t k) const { return newestSimTick() >= k && neighboursIn(k); }
  /// The live neighbours' poses (and, unless acting pilot, the parameters) of tick k-1 are in.
  bool neighboursIn(int64_t k) const;
  /// The simulator has been silent too long at now_ns (never before it was first heard).
  bool simLost(int64_t now_ns) const;
  int64_t lastSimHeardNs() const { return last_sim_ns_; }
  /// True while a pilot that (re)started mid-run waits (up to pilot_lost_s of
  /// simulated time) for the parameters of a formation someone else flies.
  bool listeningForFormation(int64_t k);
  bool haveAffine() const { return have_affine_; }

  // ---- The step.
  /// The brain's inputs for tick k at t_s (dt_s since the last step).
  Inputs inputsFor(int64_t k, double t_s, double dt_s);
  /// One step for tick k at t_s: inputs, the brain, and the messages it
  /// sends; a command only when `may_command` (not while the simulator is lost).
  StepMessages step(int64_t k, double t_s, bool may_command);
  /// What changed this tick in the stale neighbours or the acted role, as a
  /// status detail ("" when nothing did).
  std::string changes(int64_t k);

  // ---- Counters.
  int64_t lastComputedTick() const { return last_computed_tick_; }
  int staleNeighbours() const { return stale_neighbours_; }
  /// Lost, late and duplicate poses over all neighbours (SequenceTracker's rule).
  SequenceCounts neighbourPoseCounts() const;

 private:
  // The last few messages of one sender: lockstep uses exactly tick k-1 even
  // when tick k has already arrived, so runs are deterministic.
  template <typename M>
  struct History {
    static constexpr int kSize = 4;
    M ring[kSize]{};
    int count = 0;
    void push(const M& m);
    /// Newest with tick <= k (nullptr if none).
    const M* atOrBefore(int64_t k) const;
    const M* newest() const { return count ? &ring[0] : nullptr; }
  };
  struct Neighbour {
    PoseMessage last;
    bool seen = false;
    SequenceTracker seqs;
    History<PoseMessage> history;
  };

  scenario::ScenarioSpec spec_;
  int id_;
  std::unique_ptr<AgentBrain> brain_;
  std::map<int, Neighbour> neighbours_;
  History<AffineMessage> affine_history_;
  AffineMessage affine_;
  bool have_affine_ = false;
  simulation::DroneSense sense_;
  bool have_sense_ = false;
  int64_t sim_tick_ = -1;
  bool have_tick_ = false, run_ended_ = false;
  int64_t last_sim_ns_ = -1;
  int64_t last_computed_tick_ = -1;
  double last_t_s_ = 0;
  int64_t pose_seq_ = 0, cmd_seq_ = 0, affine_seq_ = 0;
  int stale_neighbours_ = 0;
  std::vector<int> stale_ids_, reported_stale_ids_;
  int reported_role_ = -1;
  int64_t first_seen_tick_ = -1;
};

}  // namespace swarm::autonomy
