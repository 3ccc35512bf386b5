// The decision-making of one agent, whatever its role, as a pure function of
// its inputs: the pilot flies the mission path with obstacle avoidance and
// anchors the formation's affine parameters to its own motion; a virtual
// leader places itself from those parameters; a physical leader tracks its
// affine target (Corollary 1); a follower runs the stress-matrix law of the
// scenario (Theorems 1-3 or the double-integrator form) plus the avoidance
// terms of section 3.1. Every role turns its velocity/acceleration command
// into a thrust + attitude setpoint with the outer loop.
//
// A successor leader takes over the pilot role when the pilot's affine
// parameters stop arriving (section 5: another leader replaces a lost host).
//
// Pure: no LCM, no clock. The agent process fills Inputs from messages and
// publishes Outputs.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <optional>
#include <vector>

#include "dynamics/airframe.hpp"
#include "dynamics/state.hpp"
#include "formation/affine.hpp"
#include "formation/avoidance.hpp"
#include "formation/laws.hpp"
#include "formation/stress.hpp"
#include "scenario/scenario.hpp"

namespace swarm::autonomy {

/// The body's state (physical agents), from the vehicle's estimator; in
/// simulation the simulator's ground truth.
struct OwnState {
  bool valid = false;
  int64_t tick = -1;
  dynamics::VehicleState state;
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  bool airborne = false;
};

/// The latest pose a neighbour shared.
struct NeighbourPose {
  int id = 0;
  bool fresh = false;               // recent enough to use (else its affine target stands in)
  int64_t tick = -1;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero(), a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_cmd_W = Eigen::Vector3d::Zero();  // its commanded velocity (the law's p_dot)
};

struct AffineInput {
  bool valid = false;
  int source_id = 0;
  int64_t tick = -1;
  double t_s = 0;                   // time the parameters hold for
  formation::AffineState s;
};

/// Another physical drone seen by relative sensing.
struct SeenDrone {
  int id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero();
};

struct Inputs {
  int64_t tick = 0;
  double t_s = 0;                   // [s] time of this tick
  double dt_s = 0.01;               // [s] since the previous step
  OwnState own;
  std::vector<NeighbourPose> neighbours;   // in neighbourIds() order
  AffineInput affine;
  std::vector<formation::RangeHit> hits;   // range-sensor returns this tick
  std::vector<Eigen::Vector3d> clear_ends_W;  // [m] far ends of the beams that returned nothing (free to there)
  std::vector<SeenDrone> nearby;
};

/// Eq. 17 counts as acting when its term exceeds this speed [m/s] (it is
/// never exactly zero while two same-wing drones are within sensing range).
constexpr double kReconfigurationActive_mps = 0.02;

struct Outputs {
  // The pose shared with neighbours: measured position and velocity, the
  // commanded velocity (what the single-integrator laws call p_dot) and the
  // commanded acceleration.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero(), a_W = Eigen::Vector3d::Zero();
  // For a follower, the nominal part of its law (without its robust term and
  // without the avoidance and safety terms): a neighbour feeds it forward
  // (Theorem 3), and one drone's own corrections must not propagate through
  // Omega_ff^-1 Gamma to the whole formation (brain.cpp, sharedVelocity).
  Eigen::Vector3d v_cmd_W = Eigen::Vector3d::Zero();
  bool avoiding = false;
  bool reconfiguring = false;       // the same-wing term (eq. 17) pushed by more than kReconfigurationActive_mps
  bool degraded = false;            // a neighbour or the affine parameters are stale
  // The flight command (physical agents).
  bool has_command = false;
  int command_mode = 1;             // command_t.MODE_*
  dynamics::AttitudeThrustSetpoint setpoint;
  Eigen::Vector3d v_des_W = Eigen::Vector3d::Zero(), a_des_W = Eigen::Vector3d::Zero();
  // The formation's affine parameters (the acting pilot).
  bool has_affine = false;
  formation::AffineState affine;
};

class AgentBrain {
 public:
  /// Throws std::invalid_argument if `id` is not in the formation.
  AgentBrain(const scenario::ScenarioSpec& spec, const formation::StressDesign& stress, const dynamics::Airframe& airframe,
             int id);
  ~AgentBrain();
  AgentBrain(AgentBrain&&) noexcept;

  /// One control tick.
  Outputs step(const Inputs& in);

  int id() const;
  scenario::Role configuredRole() const;
  /// The role acted this tick (a successor becomes Pilot after a takeover).
  scenario::Role actingRole() const;
  bool physical() const;
  /// Agents whose poses this agent reads, ascending (Inputs::neighbours order).
  const std::vector<int>& neighbourIds() const;
  /// Ids whose affine messages are accepted (the pilot, then successors).
  const std::vector<int>& affineSources() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::autonomy
