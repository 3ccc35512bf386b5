// The simulated fleet: every physical drone's vehicle (rigid body + inner
// loop), the command checks that keep bad commands out of the physics, the
// failsafe (hold position when commands stop, then land), a bounded
// wind-like disturbance, collision detection against the obstacles and
// between drones, and the drones' sensors.
//
// Pure: the simulator process calls submit() with decoded commands and
// step()/endTick() with the simulation time; nothing here reads a clock or
// knows about LCM.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "dynamics/airframe.hpp"
#include "dynamics/outer_loop.hpp"
#include "dynamics/vehicle.hpp"
#include "simulation/disturbance.hpp"
#include "world/collision.hpp"
#include "world/range_sensor.hpp"
#include "world/world.hpp"

namespace swarm::simulation {

/// Same numbering as drone_state_t.MODE_*.
enum class DroneMode { Grounded = 0, Flying = 1, FailsafeHover = 2, FailsafeLand = 3, Landed = 4 };
const char* toString(DroneMode m);

/// Same numbering as command_t.MODE_*.
enum class CommandMode { Fly = 1, Land = 2, Idle = 3 };

struct FleetConfig {
  double dt_control_s = 0.01;          // [s] control tick (commands carry tick indices)
  double command_timeout_s = 0.1;      // [s] without an accepted command -> failsafe hover
  double failsafe_land_after_s = 3.0;  // [s] of failsafe hover before landing
  double land_speed_mps = 0.5;         // [m/s] failsafe descent speed
  int max_command_age_ticks = 50;      // a command computed for an older tick is stale
  double detect_range_m = 2.0;         // [m] relative sensing of other drones
  // A drone in failsafe steps aside from drones that come closer than this
  // (its own relative sensing), at most at aside_speed: it no longer flies
  // itself, but it need not stand in the way of those that still do.
  double failsafe_aside_radius_m = 1.2;  // [m] centre to centre
  double failsafe_aside_speed_mps = 1.0; // [m/s]
  bool planar = false;                 // a 2D formation: failsafe moves stay horizontal
  DisturbanceConfig disturbance;
  uint64_t seed = 1;
};

/// A decoded command before any check.
struct Command {
  int64_t seq = 0;
  int64_t tick = 0;                    // the state tick it was computed from
  int mode = 1;                        // CommandMode
  dynamics::AttitudeThrustSetpoint setpoint;
  Eigen::Vector3d a_des_W = Eigen::Vector3d::Zero();  // informational, must be finite
  Eigen::Vector3d v_des_W = Eigen::Vector3d::Zero();
};

struct CommandCheck {
  bool accepted = false;
  std::string reason;                  // why it was rejected
};

struct FleetEvent {
  enum class Kind { CollisionObstacle = 1, CollisionDrone = 2, FailsafeHover = 3, FailsafeLand = 4, CommandResumed = 5 };
  Kind kind;
  int drone_id = 0;
  int other_id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double value = 0;                    // penetration depth [m] for collisions
  std::string detail;
};

struct NearbyDrone {
  int id;
  Eigen::Vector3d p_W, v_W;
};

struct DroneView {
  int id;
  const dynamics::VehicleState& state;
  Eigen::Vector3d a_W;
  DroneMode mode;
  bool collided;                       // in contact during the last tick
  double clearance_m;                  // body surface to the nearest obstacle (capped)
  int64_t last_cmd_seq, last_cmd_tick;
};

class Fleet {
 public:
  /// `starts`: (id, position) of every physical drone, on the ground or in
  /// the air (z > 0 starts hovering). `world` may be empty (free space).
  Fleet(const FleetConfig& cfg, const dynamics::Airframe& airframe, const std::vector<std::pair<int, Eigen::Vector3d>>& starts,
        std::shared_ptr<const world::World> world, const world::SensorSpec& sensor);

  int size() const { return static_cast<int>(drones_.size()); }
  /// Index of drone `id`, -1 if there is no such physical drone.
  int indexOf(int id) const;
  const std::vector<int>& ids() const { return ids_; }

  /// Checks a command for drone `id` at control tick `now_tick` and, if it
  /// passes, makes it the drone's active command. Rejected: unknown drone,
  /// any non-finite field, thrust or attitude out of range (the vehicle's own
  /// checks), idle in the air, a tick from the future, a tick older than
  /// max_command_age_ticks, or not newer than the last accepted (tick, seq).
  CommandCheck submit(int id, const Command& cmd, int64_t now_tick, double now_s);

  /// One physics step of every drone, dt_s after t_s: failsafe transitions,
  /// inner loop, rigid body, disturbance.
  void step(double t_s, double dt_s, std::vector<FleetEvent>& events);
  /// End of a control tick: collisions (edge-triggered events) and clearances.
  void endTick(double t_s, std::vector<FleetEvent>& events);

  DroneView view(int index) const;
  /// Range readings of drone `index` (its own seeded RNG stream).
  void sense(int index, std::vector<world::BeamReading>& out);
  /// Other physical drones within detect_range_m of drone `index`.
  void nearby(int index, std::vector<NearbyDrone>& out) const;
  int dronesInFailsafe() const;
  const world::SensorSpec& sensorSpec() const { return sensor_spec_; }

 private:
  struct Drone {
    int id;
    dynamics::Vehicle vehicle;
    dynamics::PositionHold hold;
    DroneMode mode = DroneMode::Grounded;
    double last_cmd_s = -1e9;
    int64_t last_seq = -1, last_tick = -1;
    Eigen::Vector3d hold_p_W = Eigen::Vector3d::Zero();
    bool hold_latched = true;  // false while a failsafe hover is still braking (see kHoldLatchSpeed_mps)
    double failsafe_since_s = 0;
    bool obstacle_contact = false, collided = false;
    double clearance_m = 10.0;
    std::mt19937_64 sensor_rng;
    Disturbance disturbance;
  };
  void enterFailsafe(Drone& d, DroneMode mode, double t_s, std::vector<FleetEvent>& events);
  /// The velocity with which failsafe drone `d` steps aside from the drones
  /// still flying within failsafe_aside_radius_m (zero when none).
  Eigen::Vector3d asideVelocity(const Drone& d) const;

  FleetConfig cfg_;
  dynamics::Airframe airframe_;
  std::vector<Drone> drones_;
  std::vector<int> ids_;
  std::vector<int> index_of_id_;
  std::shared_ptr<const world::World> world_;
  std::unique_ptr<world::CollisionWorld> collision_;
  std::unique_ptr<world::RangeSensor> sensor_;
  world::SensorSpec sensor_spec_;
  std::vector<std::pair<int, int>> drone_contacts_;  // current drone-drone contacts (index pairs)
  std::vector<Eigen::Vector3d> scratch_p_;
  std::vector<double> scratch_r_;
  std::vector<world::CollisionWorld::Contact> scratch_contacts_;
};

}  // namespace swarm::simulation
