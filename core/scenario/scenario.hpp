// A scenario: everything one run needs, from one strict YAML file that names
// its formation, world and airframe files (paths relative to the scenario).
// Loaded identically by the launcher (to validate before anything starts), the
// simulator and every agent, so all processes agree without talking.
//
// Pure library: no LCM, no clock.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "formation/affine.hpp"
#include "formation/avoidance.hpp"
#include "formation/formation_spec.hpp"
#include "formation/safety_filter.hpp"
#include "formation/laws.hpp"
#include "formation/shape_planner.hpp"
#include "world/range_sensor.hpp"

namespace swarm::scenario {

enum class Role { Pilot, Virtual, Leader, Follower };
const char* toString(Role r);

struct Timing {
  double dt_control_s = 0.01;         // [s] agent loop and publication period (100 Hz)
  double dt_physics_s = 0.001;        // [s] physics and inner-loop step (1 kHz)
  // [s] real time: agent i's deadlines lie (i x this) mod dt_control_s after
  // the grid it joined, so that the agents of one host do not all wake at
  // the same instant and queue for its cores (0: every agent on one grid).
  double agent_phase_step_s = 0.0003;
  double lockstep_timeout_s = 1.0;    // [s wall] sim waits this long for one tick's commands
  int lockstep_dead_after = 3;        // consecutive timeouts before the sim stops waiting for an agent
  double start_timeout_s = 30.0;      // [s wall] wait for every agent to be ready
  double command_timeout_s = 0.1;     // [s sim] no fresh command -> failsafe hover
  double failsafe_land_after_s = 3.0; // [s sim] failsafe hover this long, then land
  double sim_lost_timeout_s = 0.1;    // [s wall] agents: no simulator data -> stop commanding
  double sim_lost_exit_s = 2.0;       // [s wall] agents exit after the simulator is gone this long
  double neighbour_stale_s = 0.2;     // [s sim] a neighbour pose older than this is stale
  double pilot_lost_s = 0.5;          // [s sim] successor takes over after this long without the pilot
};

struct Roles {
  int pilot_id = 1;
  std::vector<int> virtual_ids;       // leaders without a body
  std::vector<int> successor_ids;     // leaders that take over the pilot role, in order
};

struct Mission {
  double altitude_m = 2.0;            // [m] flight altitude of a 2D formation (3D: offset of z)
  double takeoff_s = 4.0;             // [s] the pilot holds its start while the swarm climbs and forms
  double cruise_speed_mps = 2.0;      // [m/s] pilot speed along the path (paper max 5)
  double cruise_accel_mps2 = 0.5;     // [m/s^2] how fast the pilot changes its route velocity
  double waypoint_radius_m = 0.5;     // [m] a waypoint counts as reached inside this radius
  std::vector<Eigen::Vector3d> waypoints;  // pilot path in W (2D: z = altitude_m)
  formation::AffineTrajectory shape{{formation::AffineKeyframe{}}, 2};  // A(t) keyframes; b comes from the pilot
  bool land_at_end = false;           // land after the last waypoint (else hover)
};

struct PilotGains {
  double position_gain = 1.0;         // [1/s] approach gain toward the current waypoint
  double hold_gain = 1.0;             // [1/s] position hold gain at the start and at the end
};

struct VehicleGains {
  double velocity_gain = 2.5;         // [1/s] a_des = k_v (v_cmd - v) + a_ff
  double altitude_gain = 2.0;         // [1/s^2] 2D formations: z hold stiffness
  double altitude_damping = 2.5;      // [1/s]
  double max_accel_mps2 = 6.0;        // [m/s^2] horizontal acceleration limit
  double yaw_rad = 0.0;               // [rad] held yaw
  double feed_forward_smoothing = 1.0; // per-tick weight of the newest acceleration feed-forward (1: none)
};

struct Control {
  formation::FollowerGains follower;
  formation::AvoidanceGains avoidance;
  PilotGains pilot;
  VehicleGains vehicle;
  double leader_gain = 1.5;           // [1/s] physical leaders: Corollary-1 tracking gain
  double theorem3_relaxation = 0.0;   // Jacobi relaxation of the implicit Theorem-3 law (0: automatic)
  formation::SafetyGains safety;      // closing-speed cap towards obstacles and drones
  formation::ShapePlannerConfig planner;  // the pilot's choice of A(t) and route offset from what it senses
};

struct Disturbance {
  double max_force_N = 0.0;           // [N] bound on |d_i| (0: none)
  double period_s = 6.0;              // [s] main gust period
  bool random_direction = true;       // seeded per drone
};

struct Metrics {
  double tolerance_m = 0.2;           // [m] formation error counted as converged
  double hold_s = 2.0;                // [s] it must stay below for this long
  double clearance_margin_m = 0.05;   // [m] clearance must stay above body radius + this
};

struct Faults {
  bool restart_dead_agents = true;    // launcher restarts an agent that dies
  double restart_delay_s = 1.0;       // [s wall]
};

struct Security {
  std::string auth_key_file;          // "" = no signing (ttl=0 keeps traffic on the host)
  std::vector<std::string> signed_kinds{"POSE", "CMD", "AFFINE"};
  double max_age_s = 2.0;
};

struct Scale {
  bool enabled = false;
  std::string generator = "grid2d";   // grid2d | lattice3d
  double spacing_m = 2.0;             // [m]
  double start_jitter_m = 0.5;        // [m]
  int default_agents = 0;
  int leader_spacing = 0;             // > 0: also make every n-th grid node a physical leader
};

struct ScenarioSpec {
  std::string path, name, description;
  std::string formation_path, world_path, airframe_path;
  formation::FormationSpec formation;
  double duration_s = 30.0;
  uint64_t seed = 1;
  std::string lcm_url;              // "" when the file names none: the bridge's default (bridge::loadScenario)
  bool lockstep = true;
  Timing timing;
  Roles roles;
  std::vector<Eigen::Vector3d> start_positions;  // index id-1, physical agents (virtual entries unused)
  Mission mission;
  Control control;
  world::SensorSpec sensor;
  Disturbance disturbance;
  Metrics metrics;
  Faults faults;
  Security security;
  Scale scale;

  int numAgents() const { return formation.numAgents(); }
  Role roleOf(int id) const;
  bool isPhysical(int id) const { return roleOf(id) != Role::Virtual; }
  std::vector<int> physicalIds() const;
  std::vector<int> allIds() const;
  /// Real time: agent `id`'s deadlines lie this far [ns] after the grid it
  /// joins, ((id - 1) x timing.agent_phase_step_s) mod dt_control_s.
  int64_t agentPhaseNs(int id) const;
};

struct LoadOptions {
  std::optional<int> agents;          // --agents N (needs a `scale:` section)
  std::optional<std::string> mode;    // "lockstep" | "realtime"
  std::optional<double> duration_s;
  /// Instead of the scenario's `seed` (start jitter, sensor noise, wind).
  std::optional<uint64_t> seed;
  std::optional<std::string> lcm_url;
  /// A formation file to use instead of the scenario's (the launcher writes
  /// the resolved formation with its designed stress once, so N processes
  /// do not each design it). For a generated formation it must describe the
  /// same agents and graph.
  std::optional<std::string> formation_path;
  /// --auth-key FILE: sign with this key (security.auth_key_file of the scenario).
  std::optional<std::string> auth_key_file;
};

/// Loads and validates a scenario file and the files it names. Throws
/// config::ConfigError (file, key, reason) for anything malformed or
/// inconsistent: a missing file, an unknown key, an id not in the formation,
/// a role on a follower, a start position list of the wrong length.
ScenarioSpec loadScenario(const std::string& path, const LoadOptions& opt = {});

}  // namespace swarm::scenario
