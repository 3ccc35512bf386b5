// The whole swarm in one process, without middleware: every agent's loop
// (AgentLoop) and the simulator's (SimCore) stepped together on one clock -
// the very classes swarm-agent and swarm-sim run - so a flight here is the
// lockstep flight over LCM, tick for tick and bit for bit
// (tests/system/two_ways_test.cpp). For closed-loop tests of the
// control stack, for tuning, and as the upper bound in the lockstep benchmark.
// Pure: no LCM, no clock.
#pragma once

#include <memory>
#include <vector>

#include "autonomy/brain.hpp"
#include "scenario/scenario.hpp"
#include "simulation/fleet.hpp"

namespace swarm::autonomy {

struct SwarmSample {
  double t_s = 0;
  double formation_error_m = 0;       // |p_f - p*_f| over the followers
  double min_interdrone_m = 1e9;      // between physical drones' centres
  double min_clearance_m = 1e9;       // body surface to obstacles
  int collisions = 0;                 // new contacts this tick
  bool any_avoiding = false;
  bool any_reconfiguring = false;     // some drone's eq. 17 term acted
  double wing_span_m = 0.0;           // [m] physical drones across the direction of flight (0: not moving)
};

class InProcessSwarm {
 public:
  /// Builds the world, the fleet and one brain per agent from the scenario.
  explicit InProcessSwarm(const scenario::ScenarioSpec& spec);
  ~InProcessSwarm();
  /// One control tick; returns what a metrics tool would see of it.
  SwarmSample step();
  double time_s() const;
  const simulation::Fleet& fleet() const;
  /// Position of agent `id` (physical: the body; virtual: its computed pose).
  Eigen::Vector3d position(int id) const;
  Eigen::Vector3d target(int id) const;
  /// What agent `id`'s brain output at the last step.
  const Outputs& outputs(int id) const;
  /// Agent `id` stops from the next step on, as a killed process: no more
  /// commands (its drone goes failsafe) and no more poses (its neighbours see
  /// its last one go stale after timing.neighbour_stale_s).
  void stopAgent(int id);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::autonomy
