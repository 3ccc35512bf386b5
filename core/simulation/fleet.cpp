#include "simulation/fleet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm::simulation {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// A failsafe hover first brakes, then holds where the drone came to rest
// (below this speed). Why not hold the point where the commands stopped: a
// drone flying at cruise speed overshoots it by a metre or so and then flew
// back, into the drone following it in the formation.
constexpr double kHoldLatchSpeed_mps = 0.1;

std::mt19937_64 sensorRng(uint64_t seed, int id) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(id), 0x5e75u};
  return std::mt19937_64(seq);
}

}  // namespace

const char* toString(DroneMode m) {
  switch (m) {
    case DroneMode::Grounded: return "grounded";
    case DroneMode::Flying: return "flying";
    case DroneMode::FailsafeHover: return "failsafe-hover";
    case DroneMode::FailsafeLand: return "failsafe-land";
    case DroneMode::Landed: return "landed";
  }
  return "?";
}

Fleet::Fleet(const FleetConfig& cfg, const dynamics::Airframe& airframe,
             const std::vector<std::pair<int, Eigen::Vector3d>>& starts, std::shared_ptr<const world::World> world,
             const world::SensorSpec& sensor)
    : cfg_(cfg), airframe_(airframe), world_(std::move(world)), sensor_spec_(sensor) {
  int max_id = 0;
  for (const auto& s : starts) max_id = std::max(max_id, s.first);
  index_of_id_.assign(static_cast<size_t>(max_id) + 1, -1);
  drones_.reserve(starts.size());
  for (const auto& [id, p] : starts) {
    if (id <= 0 || index_of_id_[static_cast<size_t>(id)] >= 0) throw std::invalid_argument("bad or duplicate drone id");
    const bool airborne = p.z() > 1e-3;
    dynamics::VehicleState s0 = airborne ? dynamics::VehicleState::hovering(p, airframe.hover_motor_rad_s())
                                         : dynamics::VehicleState::atRest(p);
    Drone d{id, dynamics::Vehicle(airframe, s0), dynamics::PositionHold(airframe)};
    d.sensor_rng = sensorRng(cfg.seed, id);
    d.disturbance = Disturbance(cfg.disturbance, cfg.seed, id);
    d.hold_p_W = p;
    if (airborne) {
      // A drone that starts in the air holds its position until commanded.
      d.mode = DroneMode::FailsafeHover;
      d.failsafe_since_s = 0;
    }
    index_of_id_[static_cast<size_t>(id)] = static_cast<int>(drones_.size());
    ids_.push_back(id);
    drones_.push_back(std::move(d));
  }
  if (world_) {
    collision_ = std::make_unique<world::CollisionWorld>(*world_);
    sensor_ = std::make_unique<world::RangeSensor>(*world_, sensor_spec_);
  }
}

int Fleet::indexOf(int id) const {
  if (id <= 0 || static_cast<size_t>(id) >= index_of_id_.size()) return -1;
  return index_of_id_[static_cast<size_t>(id)];
}

CommandCheck Fleet::submit(int id, const Command& cmd, int64_t now_tick, double now_s) {
  const int idx = indexOf(id);
  if (idx < 0) return {false, "no physical drone with id " + std::to_string(id)};
  Drone& d = drones_[static_cast<size_t>(idx)];
  if (!std::isfinite(cmd.setpoint.thrust_N) || !std::isfinite(cmd.setpoint.yaw_rate_sp_rad_s) ||
      !cmd.setpoint.q_sp_WB.coeffs().allFinite() || !finite(cmd.a_des_W) || !finite(cmd.v_des_W))
    return {false, "non-finite field"};
  if (cmd.tick > now_tick) return {false, "tick " + std::to_string(cmd.tick) + " is in the future"};
  if (cmd.tick < now_tick - cfg_.max_command_age_ticks) return {false, "stale: computed for tick " + std::to_string(cmd.tick)};
  if (cmd.tick < d.last_tick || (cmd.tick == d.last_tick && cmd.seq <= d.last_seq))
    return {false, "replayed or out of order (tick " + std::to_string(cmd.tick) + ", seq " + std::to_string(cmd.seq) + ")"};
  const bool airborne = !d.vehicle.onGround();
  switch (static_cast<CommandMode>(cmd.mode)) {
    case CommandMode::Fly: {
      std::string why;
      if (!d.vehicle.setSetpoint(cmd.setpoint, &why)) return {false, why};
      break;
    }
    case CommandMode::Idle:
      if (airborne) return {false, "idle requested in the air"};
      d.vehicle.commandIdle();
      break;
    case CommandMode::Land:
      break;  // handled in step(): the simulator's own descent controller
    default:
      return {false, "unknown mode " + std::to_string(cmd.mode)};
  }
  d.last_tick = cmd.tick;
  d.last_seq = cmd.seq;
  d.last_cmd_s = now_s;
  if (static_cast<CommandMode>(cmd.mode) == CommandMode::Land) {
    if (d.mode != DroneMode::FailsafeLand) d.hold.reset();
    d.hold_p_W = d.vehicle.state().p_W;
    d.mode = DroneMode::FailsafeLand;
  } else {
    d.mode = DroneMode::Flying;
  }
  return {true, ""};
}

void Fleet::enterFailsafe(Drone& d, DroneMode mode, double t_s, std::vector<FleetEvent>& events) {
  d.mode = mode;
  d.failsafe_since_s = t_s;
  d.hold_p_W = d.vehicle.state().p_W;
  d.hold_latched = mode != DroneMode::FailsafeHover;
  d.hold.reset();
  FleetEvent e{mode == DroneMode::FailsafeHover ? FleetEvent::Kind::FailsafeHover : FleetEvent::Kind::FailsafeLand, d.id};
  e.p_W = d.hold_p_W;
  e.value = t_s - d.last_cmd_s;
  e.detail = std::string("no fresh command: ") + toString(mode);
  events.push_back(e);
}

Eigen::Vector3d Fleet::asideVelocity(const Drone& d) const {
  const double r = cfg_.failsafe_aside_radius_m;
  const Eigen::Vector3d& p = d.vehicle.state().p_W;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (r <= 0 || cfg_.failsafe_aside_speed_mps <= 0) return v;
  for (const Drone& o : drones_) {
    if (&o == &d || o.mode != DroneMode::Flying) continue;
    Eigen::Vector3d away = p - o.vehicle.state().p_W;
    if (cfg_.planar) away.z() = 0;
    const double dist = away.norm();
    if (dist >= r || dist < 1e-6) continue;
    // Full speed at contact, nothing at the radius.
    v += away / dist * ((r - dist) / r);
  }
  return v.norm() > 1.0 ? v.normalized() * cfg_.failsafe_aside_speed_mps : v * cfg_.failsafe_aside_speed_mps;
}

void Fleet::step(double t_s, double dt_s, std::vector<FleetEvent>& events) {
  for (Drone& d : drones_) {
    const double since_cmd = t_s - d.last_cmd_s;
    switch (d.mode) {
      case DroneMode::Flying:
        if (since_cmd > cfg_.command_timeout_s) enterFailsafe(d, DroneMode::FailsafeHover, t_s, events);
        break;
      case DroneMode::FailsafeHover:
        if (t_s - d.failsafe_since_s > cfg_.failsafe_land_after_s) enterFailsafe(d, DroneMode::FailsafeLand, t_s, events);
        break;
      case DroneMode::FailsafeLand:
        if (d.vehicle.onGround()) {
          d.mode = DroneMode::Landed;
          d.vehicle.commandIdle();
        }
        break;
      case DroneMode::Grounded:
      case DroneMode::Landed:
        break;
    }
    const dynamics::VehicleState& s = d.vehicle.state();
    if (d.mode == DroneMode::FailsafeHover || d.mode == DroneMode::FailsafeLand) {
      // The hold point moves with the step aside, fed forward so that the
      // hold controller follows it without lag.
      const Eigen::Vector3d v_aside = asideVelocity(d);
      d.hold_p_W += v_aside * dt_s;
      if (d.mode == DroneMode::FailsafeHover) {
        if (!d.hold_latched) {
          // Braking: a target at the drone itself leaves only the velocity term, towards rest.
          d.hold_p_W = s.p_W;
          d.hold_latched = s.v_W.norm() < kHoldLatchSpeed_mps;
        }
        d.vehicle.setSetpoint(
            d.hold.update(d.hold_p_W, dynamics::YawSetpoint{dynamics::yawOf(s.q_WB), 0}, s, dt_s, v_aside));
      } else {
        // Descend at land_speed over the hold point: a moving position target
        // keeps the descent rate bounded whatever the gains.
        Eigen::Vector3d target = d.hold_p_W;
        target.z() = std::max(-0.2, s.p_W.z() - cfg_.land_speed_mps * 0.5);
        d.vehicle.setSetpoint(d.hold.update(target, dynamics::YawSetpoint{dynamics::yawOf(s.q_WB), 0}, s, dt_s,
                                            v_aside + Eigen::Vector3d(0, 0, -cfg_.land_speed_mps)));
      }
    }
    d.vehicle.step(dt_s, d.disturbance.force_W(t_s));
  }
}

void Fleet::endTick(double t_s, std::vector<FleetEvent>& events) {
  for (Drone& d : drones_) d.collided = false;
  if (collision_) {
    scratch_p_.clear();
    scratch_r_.clear();
    for (const Drone& d : drones_) {
      scratch_p_.push_back(d.vehicle.state().p_W);
      scratch_r_.push_back(airframe_.body_radius_m);
    }
    scratch_contacts_.clear();
    collision_->check(scratch_p_, scratch_r_, scratch_contacts_);
  } else {
    // Free space: only drone-drone contacts, by direct distance.
    scratch_contacts_.clear();
    for (size_t i = 0; i < drones_.size(); ++i)
      for (size_t j = i + 1; j < drones_.size(); ++j) {
        const Eigen::Vector3d dp = drones_[i].vehicle.state().p_W - drones_[j].vehicle.state().p_W;
        const double depth = 2 * airframe_.body_radius_m - dp.norm();
        if (depth > 0)
          scratch_contacts_.push_back({static_cast<int>(i), static_cast<int>(j),
                                       0.5 * (drones_[i].vehicle.state().p_W + drones_[j].vehicle.state().p_W), depth});
      }
  }
  std::vector<char> touching(drones_.size(), 0);
  std::vector<std::pair<int, int>> pairs;
  for (const auto& c : scratch_contacts_) {
    Drone& d = drones_[static_cast<size_t>(c.drone_index)];
    d.collided = true;
    if (c.other_index < 0) {
      touching[static_cast<size_t>(c.drone_index)] = 1;
      if (!d.obstacle_contact)
        events.push_back({FleetEvent::Kind::CollisionObstacle, d.id, 0, c.point_W, c.depth_m, "touched an obstacle"});
    } else {
      Drone& o = drones_[static_cast<size_t>(c.other_index)];
      o.collided = true;
      const auto key = std::minmax(c.drone_index, c.other_index);
      pairs.emplace_back(key.first, key.second);
      if (std::find(drone_contacts_.begin(), drone_contacts_.end(), std::pair<int, int>(key.first, key.second)) ==
          drone_contacts_.end())
        events.push_back({FleetEvent::Kind::CollisionDrone, drones_[static_cast<size_t>(key.first)].id,
                          drones_[static_cast<size_t>(key.second)].id, c.point_W, c.depth_m, "drones touched"});
    }
  }
  for (size_t i = 0; i < drones_.size(); ++i) drones_[i].obstacle_contact = touching[i];
  drone_contacts_ = pairs;
  for (Drone& d : drones_)
    d.clearance_m = collision_ ? collision_->clearance_m(d.vehicle.state().p_W, 10.0) - airframe_.body_radius_m : 10.0;
  (void)t_s;
}

DroneView Fleet::view(int index) const {
  const Drone& d = drones_[static_cast<size_t>(index)];
  return DroneView{d.id, d.vehicle.state(), d.vehicle.acceleration_W(), d.mode, d.collided, d.clearance_m,
                   d.last_seq, d.last_tick};
}

void Fleet::sense(int index, std::vector<world::BeamReading>& out) {
  Drone& d = drones_[static_cast<size_t>(index)];
  if (sensor_) {
    sensor_->scan(d.vehicle.state().p_W, d.vehicle.state().q_WB, d.sensor_rng, out);
  } else {
    out.clear();
  }
}

void Fleet::nearby(int index, std::vector<NearbyDrone>& out) const {
  out.clear();
  const Eigen::Vector3d& p = drones_[static_cast<size_t>(index)].vehicle.state().p_W;
  const double r2 = cfg_.detect_range_m * cfg_.detect_range_m;
  for (size_t j = 0; j < drones_.size(); ++j) {
    if (static_cast<int>(j) == index) continue;
    const auto& s = drones_[j].vehicle.state();
    if ((s.p_W - p).squaredNorm() <= r2) out.push_back({drones_[j].id, s.p_W, s.v_W});
  }
}

int Fleet::dronesInFailsafe() const {
  int n = 0;
  for (const Drone& d : drones_) n += (d.mode == DroneMode::FailsafeHover || d.mode == DroneMode::FailsafeLand);
  return n;
}

}  // namespace swarm::simulation
