#include "scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "scenario/lattice.hpp"

namespace swarm::scenario {
namespace {

using config::ConfigError;
using config::Node;

void checkFileExists(const Node& n, const std::string& key, const std::string& path) {
  if (!std::filesystem::exists(path)) n.fail(key, "file not found: " + path);
}

Eigen::Vector3d pointFrom(const Node& where, const std::vector<double>& v, int dim, double default_z) {
  if (dim == 2 && (v.size() == 2 || v.size() == 3)) return {v[0], v[1], v.size() == 3 ? v[2] : default_z};
  if (dim == 3 && v.size() == 3) return {v[0], v[1], v[2]};
  where.fail("", "expected " + std::string(dim == 2 ? "2 (or 3)" : "3") + " numbers, found " + std::to_string(v.size()));
}

void loadTiming(const Node& n, Timing& t) {
  t.dt_control_s = n.getPositive("dt_control_s", t.dt_control_s);
  t.dt_physics_s = n.getPositive("dt_physics_s", t.dt_physics_s);
  if (t.dt_physics_s > t.dt_control_s) n.fail("dt_physics_s", "must not exceed dt_control_s");
  const double ratio = t.dt_control_s / t.dt_physics_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6) n.fail("dt_physics_s", "dt_control_s must be a whole multiple of it");
  t.agent_phase_step_s = n.getInRange("agent_phase_step_s", 0.0, t.dt_control_s, t.agent_phase_step_s);
  t.lockstep_timeout_s = n.getPositive("lockstep_timeout_s", t.lockstep_timeout_s);
  t.lockstep_dead_after = static_cast<int>(n.getInt("lockstep_dead_after", t.lockstep_dead_after));
  if (t.lockstep_dead_after < 1) n.fail("lockstep_dead_after", "must be >= 1");
  t.start_timeout_s = n.getPositive("start_timeout_s", t.start_timeout_s);
  t.command_timeout_s = n.getPositive("command_timeout_s", t.command_timeout_s);
  t.failsafe_land_after_s = n.getNonNegative("failsafe_land_after_s", t.failsafe_land_after_s);
  t.sim_lost_timeout_s = n.getPositive("sim_lost_timeout_s", t.sim_lost_timeout_s);
  t.sim_lost_exit_s = n.getPositive("sim_lost_exit_s", t.sim_lost_exit_s);
  t.neighbour_stale_s = n.getPositive("neighbour_stale_s", t.neighbour_stale_s);
  t.pilot_lost_s = n.getPositive("pilot_lost_s", t.pilot_lost_s);
}

std::vector<int> idList(const Node& n, const std::string& key, int num_agents) {
  std::vector<int> out;
  if (!n.has(key)) return out;
  const Node list = n.child(key);
  for (const Node& e : list.elements()) {
    const int64_t id = e.asInt();
    if (id < 1 || id > num_agents)
      e.fail("", "agent id " + std::to_string(id) + " is not in the formation (1.." + std::to_string(num_agents) + ")");
    if (std::find(out.begin(), out.end(), id) != out.end()) e.fail("", "agent id " + std::to_string(id) + " listed twice");
    out.push_back(static_cast<int>(id));
  }
  return out;
}

void loadRoles(const Node& n, ScenarioSpec& s) {
  const int N = s.numAgents();
  s.roles.pilot_id = static_cast<int>(n.getInt("pilot", s.roles.pilot_id));
  if (s.roles.pilot_id < 1 || s.roles.pilot_id > N)
    n.fail("pilot", "agent id " + std::to_string(s.roles.pilot_id) + " is not in the formation (1.." + std::to_string(N) + ")");
  if (!s.formation.isLeader(s.roles.pilot_id)) n.fail("pilot", "agent " + std::to_string(s.roles.pilot_id) + " is not a leader");
  if (n.has("virtual")) s.roles.virtual_ids = idList(n, "virtual", N);
  for (int id : s.roles.virtual_ids) {
    if (!s.formation.isLeader(id)) n.fail("virtual", "agent " + std::to_string(id) + " is not a leader: only leaders can be virtual");
    if (id == s.roles.pilot_id) n.fail("virtual", "the pilot cannot be virtual");
  }
  s.roles.successor_ids = idList(n, "successors", N);
  for (int id : s.roles.successor_ids)
    if (!s.formation.isLeader(id) || id == s.roles.pilot_id)
      n.fail("successors", "agent " + std::to_string(id) + " must be a leader other than the pilot");
}

void loadStart(const Node& n, ScenarioSpec& s) {
  const int N = s.numAgents();
  const int dim = s.formation.dimension;
  s.start_positions.assign(static_cast<size_t>(N), Eigen::Vector3d::Zero());
  if (n.has("positions")) {
    const Node list = n.child("positions");
    const auto rows = list.elements();
    if (static_cast<int>(rows.size()) != N)
      list.fail("", "expected one position per agent (" + std::to_string(N) + "), found " + std::to_string(rows.size()));
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::vector<double> v = rows[i].asVector();
      if (v.size() != 2 && v.size() != 3) rows[i].fail("", "expected [x, y] or [x, y, z]");
      s.start_positions[i] = Eigen::Vector3d(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
    }
  } else {
    // An irregular start: the nominal shape spread out and jittered (seeded).
    const Node g = n.child("from_nominal");
    const double scale = g.getPositive("scale", 1.4);
    const double jitter = g.getNonNegative("jitter_m", 0.5);
    const std::vector<double> off = g.getVector("offset", -1, {0.0, 0.0});
    if (off.size() != 2 && off.size() != 3) g.fail("offset", "expected [x, y] or [x, y, z]");
    std::mt19937_64 rng(s.seed ^ 0x57a27ULL);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int i = 0; i < N; ++i) {
      const Eigen::Vector3d& r = s.formation.nominal[static_cast<size_t>(i)];
      s.start_positions[static_cast<size_t>(i)] =
          Eigen::Vector3d(off[0] + scale * r.x() + u(rng), off[1] + scale * r.y() + u(rng), off.size() == 3 ? off[2] : 0.0);
    }
  }
  (void)dim;
  // Physical drones must not start inside each other.
  const auto phys = s.physicalIds();
  for (size_t a = 0; a < phys.size(); ++a)
    for (size_t b = a + 1; b < phys.size(); ++b) {
      const double dist = (s.start_positions[static_cast<size_t>(phys[a] - 1)] - s.start_positions[static_cast<size_t>(phys[b] - 1)]).norm();
      if (dist < 0.5)
        n.fail("", "agents " + std::to_string(phys[a]) + " and " + std::to_string(phys[b]) + " start " +
                       std::to_string(dist) + " m apart (need >= 0.5 m)");
    }
}

void loadMission(const Node& n, ScenarioSpec& s) {
  Mission& m = s.mission;
  const int dim = s.formation.dimension;
  m.altitude_m = n.getPositive("altitude_m", m.altitude_m);
  m.takeoff_s = n.getNonNegative("takeoff_s", m.takeoff_s);
  m.cruise_speed_mps = n.getInRange("cruise_speed_mps", 0.0, 5.0, m.cruise_speed_mps);
  m.cruise_accel_mps2 = n.getPositive("cruise_accel_mps2", m.cruise_accel_mps2);
  m.waypoint_radius_m = n.getPositive("waypoint_radius_m", m.waypoint_radius_m);
  m.land_at_end = n.getBool("land_at_end", m.land_at_end);
  const Node wps = n.child("waypoints");
  for (const Node& w : wps.elements()) m.waypoints.push_back(pointFrom(w, w.asVector(), dim, m.altitude_m));
  if (m.waypoints.empty()) wps.fail("", "at least one waypoint is needed");
  if (n.has("shape"))
    m.shape = formation::loadAffineTrajectory(n.child("shape"), dim);
  else
    m.shape = formation::AffineTrajectory({formation::AffineKeyframe{}}, dim);
}

void loadControl(const Node& n, ScenarioSpec& s) {
  Control& c = s.control;
  if (n.has("follower")) c.follower = formation::loadFollowerGains(n.child("follower"));
  if (n.has("avoidance")) c.avoidance = formation::loadAvoidanceGains(n.child("avoidance"));
  if (n.has("pilot")) {
    const Node p = n.child("pilot");
    c.pilot.position_gain = p.getPositive("position_gain", c.pilot.position_gain);
    c.pilot.hold_gain = p.getPositive("hold_gain", c.pilot.hold_gain);
  }
  if (n.has("vehicle")) {
    const Node v = n.child("vehicle");
    c.vehicle.velocity_gain = v.getPositive("velocity_gain", c.vehicle.velocity_gain);
    c.vehicle.altitude_gain = v.getPositive("altitude_gain", c.vehicle.altitude_gain);
    c.vehicle.altitude_damping = v.getPositive("altitude_damping", c.vehicle.altitude_damping);
    c.vehicle.max_accel_mps2 = v.getPositive("max_accel_mps2", c.vehicle.max_accel_mps2);
    c.vehicle.yaw_rad = v.getDouble("yaw_deg", c.vehicle.yaw_rad * 180.0 / M_PI) * M_PI / 180.0;
    c.vehicle.feed_forward_smoothing = v.getInRange("feed_forward_smoothing", 0.01, 1.0, c.vehicle.feed_forward_smoothing);
  }
  c.leader_gain = n.getPositive("leader_gain", c.leader_gain);
  c.theorem3_relaxation = n.getInRange("theorem3_relaxation", 0.0, 1.0, c.theorem3_relaxation);
  if (n.has("safety")) {
    const Node sf = n.child("safety");
    c.safety.enabled = sf.getBool("enabled", c.safety.enabled);
    c.safety.obstacle_margin_m = sf.getNonNegative("obstacle_margin_m", c.safety.obstacle_margin_m);
    c.safety.obstacle_gain_per_s = sf.getPositive("obstacle_gain_per_s", c.safety.obstacle_gain_per_s);
    c.safety.drone_margin_m = sf.getNonNegative("drone_margin_m", c.safety.drone_margin_m);
    c.safety.drone_gain_per_s = sf.getPositive("drone_gain_per_s", c.safety.drone_gain_per_s);
  }
  if (n.has("planner")) c.planner = formation::loadShapePlannerConfig(n.child("planner"));
}

}  // namespace

const char* toString(Role r) {
  switch (r) {
    case Role::Pilot: return "pilot";
    case Role::Virtual: return "virtual";
    case Role::Leader: return "leader";
    case Role::Follower: return "follower";
  }
  return "?";
}

Role ScenarioSpec::roleOf(int id) const {
  if (id == roles.pilot_id) return Role::Pilot;
  if (std::find(roles.virtual_ids.begin(), roles.virtual_ids.end(), id) != roles.virtual_ids.end()) return Role::Virtual;
  if (formation.isLeader(id)) return Role::Leader;
  return Role::Follower;
}

std::vector<int> ScenarioSpec::physicalIds() const {
  std::vector<int> out;
  for (int id = 1; id <= numAgents(); ++id)
    if (isPhysical(id)) out.push_back(id);
  return out;
}

std::vector<int> ScenarioSpec::allIds() const {
  std::vector<int> out;
  for (int id = 1; id <= numAgents(); ++id) out.push_back(id);
  return out;
}

int64_t ScenarioSpec::agentPhaseNs(int id) const {
  const int64_t period_ns = std::llround(timing.dt_control_s * 1e9);
  const int64_t step_ns = std::llround(timing.agent_phase_step_s * 1e9);
  return (static_cast<int64_t>(id - 1) * step_ns) % period_ns;
}

namespace {

void loadScale(const Node& sc, Scale& scale) {
  scale.enabled = true;
  scale.generator = sc.getEnum("generator", {"grid2d", "lattice3d"}, scale.generator);
  scale.spacing_m = sc.getPositive("spacing_m", scale.spacing_m);
  scale.start_jitter_m = sc.getNonNegative("start_jitter_m", scale.start_jitter_m);
  scale.default_agents = static_cast<int>(sc.getInt("default_agents", 9));
  scale.leader_spacing = static_cast<int>(sc.getInt("leader_spacing", 0));
  if (scale.leader_spacing < 0) sc.fail("leader_spacing", "must be >= 0");
}

// The formation from its generator (a scale: section, --agents N): its
// formation, pilot, virtual leaders and start positions.
void generateFormation(const Node& n, int agents, ScenarioSpec& s) {
  Lattice lat;
  try {
    lat = generateLattice(s.scale.generator, agents, s.scale.spacing_m, s.scale.start_jitter_m, s.seed,
                          s.scale.leader_spacing);
  } catch (const std::invalid_argument& e) {
    n.fail("scale", e.what());
  }
  s.formation = lat.formation;
  s.formation_path = "";
  s.roles.pilot_id = lat.pilot_id;
  s.roles.virtual_ids = lat.virtual_ids;
  s.start_positions = lat.start_positions;
  if (n.has("formation")) (void)n.getString("formation");  // replaced by the generated one
}

// The sections that only set numbers: disturbance, metrics, faults, security.
void loadSettings(const Node& n, ScenarioSpec& s) {
  if (n.has("disturbance")) {
    const Node d = n.child("disturbance");
    s.disturbance.max_force_N = d.getNonNegative("max_force_N", s.disturbance.max_force_N);
    s.disturbance.period_s = d.getPositive("period_s", s.disturbance.period_s);
  }
  if (n.has("metrics")) {
    const Node m = n.child("metrics");
    s.metrics.tolerance_m = m.getPositive("tolerance_m", s.metrics.tolerance_m);
    s.metrics.hold_s = m.getNonNegative("hold_s", s.metrics.hold_s);
    s.metrics.clearance_margin_m = m.getNonNegative("clearance_margin_m", s.metrics.clearance_margin_m);
  }
  if (n.has("faults")) {
    const Node f = n.child("faults");
    s.faults.restart_dead_agents = f.getEnum("on_agent_death", {"restart", "continue"}, "restart") == "restart";
    s.faults.restart_delay_s = f.getNonNegative("restart_delay_s", s.faults.restart_delay_s);
  }
  if (n.has("security")) {
    const Node sec = n.child("security");
    const std::string key = sec.getString("auth_key_file", "");
    if (!key.empty()) {
      s.security.auth_key_file = sec.resolvePath(key);
      checkFileExists(sec, "auth_key_file", s.security.auth_key_file);
    }
    s.security.max_age_s = sec.getPositive("max_age_s", s.security.max_age_s);
  }
}

// What the command line overrides (the processes get the launcher's choices).
void applyOverrides(const std::string& path, const LoadOptions& opt, ScenarioSpec& s) {
  if (opt.formation_path) {
    formation::FormationSpec f = formation::loadFormationFile(*opt.formation_path);
    const bool same = f.numAgents() == s.formation.numAgents() && f.dimension == s.formation.dimension &&
                      f.leader_ids == s.formation.leader_ids && f.edges == s.formation.edges;
    if (!same)
      throw ConfigError(*opt.formation_path, "formation",
                        "does not describe the scenario's formation (agents, dimension, leaders or edges differ)");
    for (size_t i = 0; i < f.nominal.size(); ++i)
      if ((f.nominal[i] - s.formation.nominal[i]).norm() > 1e-9)
        throw ConfigError(*opt.formation_path, "formation.nominal", "differs from the scenario's formation");
    s.formation = f;
    s.formation_path = *opt.formation_path;
  }
  if (opt.mode) s.lockstep = *opt.mode == "lockstep";
  if (opt.duration_s) {
    if (!(*opt.duration_s > 0)) throw ConfigError(path, "duration", "--duration must be > 0");
    s.duration_s = *opt.duration_s;
  }
  if (opt.lcm_url) s.lcm_url = *opt.lcm_url;
  if (opt.auth_key_file) {
    if (!std::filesystem::is_regular_file(*opt.auth_key_file))
      throw ConfigError(*opt.auth_key_file, "--auth-key", "no such key file");
    s.security.auth_key_file = *opt.auth_key_file;
  }
}

}  // namespace

ScenarioSpec loadScenario(const std::string& path, const LoadOptions& opt) {
  const Node root = Node::loadFile(path);
  const Node n = root.child("scenario");
  ScenarioSpec s;
  s.path = path;
  s.name = n.getString("name", std::filesystem::path(path).stem().string());
  s.description = n.getString("description", "");
  s.seed = static_cast<uint64_t>(n.getInt("seed", 1));
  if (opt.seed) s.seed = *opt.seed;
  s.duration_s = n.getPositive("duration_s", s.duration_s);
  s.lockstep = n.getEnum("mode", {"lockstep", "realtime"}, "lockstep") == "lockstep";
  if (n.has("timing")) loadTiming(n.child("timing"), s.timing);

  if (n.has("scale")) loadScale(n.child("scale"), s.scale);
  const bool generated = s.scale.enabled && (opt.agents || !n.has("formation"));
  if (opt.agents && !s.scale.enabled)
    n.fail("", "--agents needs a 'scale:' section in the scenario (this formation has a fixed size)");
  if (generated) {
    generateFormation(n, opt.agents.value_or(s.scale.default_agents), s);
  } else {
    s.formation_path = n.resolvePath(n.getString("formation"));
    checkFileExists(n, "formation", s.formation_path);
    s.formation = formation::loadFormationFile(s.formation_path);
  }
  s.world_path = n.resolvePath(n.getString("world"));
  checkFileExists(n, "world", s.world_path);
  s.airframe_path = n.resolvePath(n.getString("airframe"));
  checkFileExists(n, "airframe", s.airframe_path);
  // Left out: the bridge chooses (bridge::defaultLcmUrl, for this many agents).
  if (n.has("lcm_url")) {
    s.lcm_url = n.getString("lcm_url");
    if (s.lcm_url.empty()) n.fail("lcm_url", "must not be empty (leave it out for the default)");
  }

  if (n.has("roles")) {
    if (generated) n.fail("roles", "roles of a generated formation are set by its generator; remove this section");
    loadRoles(n.child("roles"), s);
  } else if (!generated) {
    s.roles.pilot_id = s.formation.leader_ids.front();
  }
  if (generated) {
    if (n.has("start")) n.fail("start", "the start of a generated formation is set by its generator; remove this section");
  } else {
    loadStart(n.child("start"), s);
  }
  loadMission(n.child("mission"), s);
  if (n.has("control")) loadControl(n.child("control"), s);
  if (n.has("sensor")) s.sensor = world::loadSensor(n.child("sensor"));
  loadSettings(n, s);
  root.finish();
  applyOverrides(path, opt, s);
  return s;
}

}  // namespace swarm::scenario
