#include "simulation/sim_core.hpp"

#include <algorithm>
#include <cmath>

#include "world/world_spec.hpp"

namespace swarm::simulation {

FleetConfig fleetConfig(const scenario::ScenarioSpec& spec) {
  FleetConfig fc;
  fc.dt_control_s = spec.timing.dt_control_s;
  fc.command_timeout_s = spec.timing.command_timeout_s;
  fc.failsafe_land_after_s = spec.timing.failsafe_land_after_s;
  fc.detect_range_m = spec.sensor.max_range_m;
  fc.disturbance.max_force_N = spec.disturbance.max_force_N;
  fc.disturbance.period_s = spec.disturbance.period_s;
  fc.disturbance.horizontal_only = spec.formation.dimension == 2;
  fc.planar = spec.formation.dimension == 2;
  fc.seed = spec.seed;
  return fc;
}

std::vector<std::pair<int, Eigen::Vector3d>> fleetStarts(const scenario::ScenarioSpec& spec) {
  std::vector<std::pair<int, Eigen::Vector3d>> starts;
  for (int id : spec.physicalIds()) starts.emplace_back(id, spec.start_positions[static_cast<size_t>(id - 1)]);
  return starts;
}

SimCore::SimCore(const scenario::ScenarioSpec& spec)
    : SimCore(spec, std::make_shared<world::World>(world::World::build(world::loadWorldFile(spec.world_path))),
              fleetStarts(spec)) {}

SimCore::SimCore(const scenario::ScenarioSpec& spec, std::shared_ptr<const world::World> world,
                 const std::vector<std::pair<int, Eigen::Vector3d>>& starts)
    : spec_(spec), airframe_(dynamics::loadAirframeFile(spec.airframe_path)), world_(std::move(world)) {
  fleet_ = std::make_unique<Fleet>(fleetConfig(spec_), airframe_, starts, world_, spec_.sensor);
  substeps_ = std::max(1, static_cast<int>(std::lround(spec_.timing.dt_control_s / spec_.timing.dt_physics_s)));
  for (int id : spec_.allIds()) {
    AgentTrack t;
    t.id = id;
    t.physical = spec_.isPhysical(id);
    agents_[id] = t;
  }
}

int64_t SimCore::ticks() const { return static_cast<int64_t>(std::llround(spec_.duration_s / spec_.timing.dt_control_s)); }

void SimCore::beginTick(int64_t k) {
  tick_ = k;
  t_s_ = k * spec_.timing.dt_control_s;
}

void SimCore::sense(int index, DroneSense& out) {
  const DroneView v = fleet_->view(index);
  out.tick = tick_;
  out.t_s = t_s_;
  out.drone_id = v.id;
  out.p_W = v.state.p_W;
  out.v_W = v.state.v_W;
  out.a_W = v.a_W;
  out.q_WB = {v.state.q_WB.w(), v.state.q_WB.x(), v.state.q_WB.y(), v.state.q_WB.z()};
  out.omega_B = v.state.omega_B;
  for (int i = 0; i < 4; ++i) out.motor_rad_s[static_cast<size_t>(i)] = static_cast<float>(v.state.motor_rad_s[i]);
  out.clearance_m = static_cast<float>(v.clearance_m);
  out.mode = static_cast<int>(v.mode);
  out.collided = v.collided;
  out.last_cmd_seq = v.last_cmd_seq;
  out.last_cmd_tick = v.last_cmd_tick;
  out.origin_W = v.state.p_W;
  out.max_range_m = static_cast<float>(fleet_->sensorSpec().max_range_m);
  fleet_->sense(index, out.beams);
  out.detect_range_m = static_cast<float>(fleet_->sensorSpec().max_range_m);
  fleet_->nearby(index, nearby_);
  out.nearby.resize(nearby_.size());
  for (size_t j = 0; j < nearby_.size(); ++j)
    out.nearby[j] = NearbySense{nearby_[j].id, nearby_[j].p_W.cast<float>(), nearby_[j].v_W.cast<float>()};
}

SimCore::Submitted SimCore::submit(int id, const Command& cmd) {
  Submitted r;
  auto it = agents_.find(id);
  r.check = fleet_->submit(id, cmd, tick_, t_s_);
  // Sequence numbers of accepted commands and of those refused for being
  // older than one already applied (late or repeated): a command overtaken by
  // a later one is late, not lost. (A forged jump is another sender: the
  // tracker does not count it lost.)
  const bool older = it != agents_.end() && cmd.tick <= it->second.cmd_tick;
  if (it != agents_.end() && (r.check.accepted || older)) it->second.cmd_seqs.observe(cmd.seq, cmd.tick);
  if (!r.check.accepted) {
    ++commands_rejected_;
    return r;
  }
  ++commands_applied_;
  if (it != agents_.end()) r.rejoined = answered(it->second, cmd.tick);
  return r;
}

bool SimCore::virtualPose(int id, int64_t tick, int64_t seq, bool* rejoined) {
  auto it = agents_.find(id);
  if (it == agents_.end() || it->second.physical) return false;
  AgentTrack& a = it->second;
  if (a.pose_seq >= 0 && (tick < a.pose_tick || (tick == a.pose_tick && seq <= a.pose_seq)))
    return false;  // stale, duplicated or replayed
  a.pose_tick = tick;
  a.pose_seq = seq;
  const bool back = answered(a, tick);
  if (rejoined) *rejoined = back;
  return true;
}

bool SimCore::answered(AgentTrack& a, int64_t tick) {
  a.cmd_tick = std::max(a.cmd_tick, tick);
  a.misses = 0;
  if (a.live) return false;
  a.live = true;
  return true;
}

void SimCore::markReady(int id) {
  auto it = agents_.find(id);
  if (it != agents_.end()) it->second.ready = true;
}

bool SimCore::allReady() const {
  for (const auto& [id, a] : agents_)
    if (!a.ready) return false;
  return true;
}

std::vector<int> SimCore::dropUnready() {
  std::vector<int> out;
  for (auto& [id, a] : agents_)
    if (!a.ready) {
      a.live = false;
      out.push_back(id);
    }
  return out;
}

bool SimCore::agentsIn(int64_t k) const {
  for (const auto& [id, a] : agents_)
    if (a.live && a.cmd_tick < k) return false;
  return true;
}

std::vector<SimCore::LostAgent> SimCore::barrierTimedOut(int64_t k) {
  std::vector<LostAgent> lost;
  for (auto& [id, a] : agents_) {
    if (!a.live || a.cmd_tick >= k) continue;
    ++barrier_timeouts_;
    if (++a.misses >= spec_.timing.lockstep_dead_after) {
      a.live = false;
      lost.push_back(LostAgent{a.id, a.physical, a.misses});
    }
  }
  return lost;
}

void SimCore::physicsStep(int s, std::vector<FleetEvent>& events) {
  const double dt_p = spec_.timing.dt_physics_s;
  fleet_->step(t_s_ + s * dt_p, dt_p, events);
}

void SimCore::endTick(std::vector<FleetEvent>& events) { fleet_->endTick(t_s_ + spec_.timing.dt_control_s, events); }

void SimCore::advance(std::vector<FleetEvent>& events) {
  for (int s = 0; s < substeps_; ++s) physicsStep(s, events);
  endTick(events);
}

SequenceCounts SimCore::commandCounts() const {
  SequenceCounts total;
  for (const auto& [id, a] : agents_) total += a.cmd_seqs.counts();
  return total;
}

}  // namespace swarm::simulation
