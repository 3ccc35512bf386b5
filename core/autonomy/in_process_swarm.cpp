#include "autonomy/in_process_swarm.hpp"

#include <cmath>

#include "dynamics/airframe.hpp"
#include "formation/stress.hpp"
#include "formation/wing_span.hpp"
#include "world/world.hpp"
#include "world/world_spec.hpp"

namespace swarm::autonomy {

struct InProcessSwarm::Impl {
  scenario::ScenarioSpec spec;
  formation::StressDesign stress;
  dynamics::Airframe airframe;
  std::shared_ptr<world::World> world;
  std::unique_ptr<simulation::Fleet> fleet;
  std::vector<std::unique_ptr<AgentBrain>> brains;  // index id-1
  std::vector<Outputs> last;                        // outputs of the previous tick, index id-1
  std::vector<bool> has_last;
  std::vector<int64_t> last_tick;  // per agent: the tick of its last pose
  std::vector<bool> stopped;       // per agent: stopAgent() was called
  AffineInput affine;
  int64_t k = 0;
  std::vector<world::BeamReading> beams;
  std::vector<simulation::NearbyDrone> nearby;
  std::vector<simulation::FleetEvent> events;

  explicit Impl(const scenario::ScenarioSpec& s) : spec(s) {
    stress = formation::designStress(spec.formation);
    airframe = dynamics::loadAirframeFile(spec.airframe_path);
    world = std::make_shared<world::World>(world::World::build(world::loadWorldFile(spec.world_path)));
    std::vector<std::pair<int, Eigen::Vector3d>> starts;
    for (int id : spec.physicalIds()) starts.emplace_back(id, spec.start_positions[static_cast<size_t>(id - 1)]);
    simulation::FleetConfig fc;
    fc.dt_control_s = spec.timing.dt_control_s;
    fc.command_timeout_s = spec.timing.command_timeout_s;
    fc.failsafe_land_after_s = spec.timing.failsafe_land_after_s;
    fc.detect_range_m = spec.sensor.max_range_m;
    fc.disturbance.max_force_N = spec.disturbance.max_force_N;
    fc.disturbance.period_s = spec.disturbance.period_s;
    fc.disturbance.horizontal_only = spec.formation.dimension == 2;
    fc.planar = spec.formation.dimension == 2;
    fc.seed = spec.seed;
    fleet = std::make_unique<simulation::Fleet>(fc, airframe, starts, world, spec.sensor);
    for (int id : spec.allIds()) brains.push_back(std::make_unique<AgentBrain>(spec, stress, airframe, id));
    last.resize(brains.size());
    has_last.assign(brains.size(), false);
    last_tick.assign(brains.size(), -1);
    stopped.assign(brains.size(), false);
  }

  SwarmSample step() {
    const double dt = spec.timing.dt_control_s;
    const double t = k * dt;
    SwarmSample sample;
    sample.t_s = t;
    std::vector<Outputs> now(brains.size());
    AffineInput next_affine = affine;
    for (size_t i = 0; i < brains.size(); ++i) {
      AgentBrain& b = *brains[i];
      const int id = static_cast<int>(i) + 1;
      if (stopped[i]) {
        now[i] = last[i];  // its last pose is what its neighbours hold
        now[i].has_affine = now[i].has_command = false;
        continue;
      }
      Inputs in;
      in.tick = k;
      in.t_s = t;
      in.dt_s = dt;
      in.affine = affine;
      if (b.physical()) {
        const int idx = fleet->indexOf(id);
        const simulation::DroneView v = fleet->view(idx);
        in.own.valid = true;
        in.own.tick = k;
        in.own.state = v.state;
        in.own.a_W = v.a_W;
        in.own.airborne = v.state.p_W.z() > 0.05;
        fleet->sense(idx, beams);
        for (size_t bi = 0; bi < beams.size(); ++bi)
          if (beams[bi].status == world::beam_status::kHit)
            in.hits.push_back(formation::RangeHit{beams[bi].hit_W.cast<double>(), static_cast<int>(bi)});
          else if (beams[bi].status == world::beam_status::kNoReturn)
            in.clear_ends_W.push_back(beams[bi].hit_W.cast<double>());
        fleet->nearby(idx, nearby);
        for (const auto& n : nearby) in.nearby.push_back(SeenDrone{n.id, n.p_W, n.v_W});
      }
      for (int j : b.neighbourIds()) {
        NeighbourPose np;
        np.id = j;
        if (has_last[static_cast<size_t>(j - 1)]) {
          const Outputs& o = last[static_cast<size_t>(j - 1)];
          np.tick = last_tick[static_cast<size_t>(j - 1)];
          np.fresh = (k - np.tick) * dt <= spec.timing.neighbour_stale_s;
          np.p_W = o.p_W;
          np.v_W = o.v_W;
          np.v_cmd_W = o.v_cmd_W;
          np.a_W = o.a_W;
        }
        in.neighbours.push_back(np);
      }
      now[i] = b.step(in);
      if (now[i].has_affine) {
        next_affine.valid = true;
        next_affine.source_id = id;
        next_affine.tick = k;
        next_affine.t_s = t;
        next_affine.s = now[i].affine;
      }
      if (now[i].has_command) {
        simulation::Command c;
        c.seq = k;
        c.tick = k;
        c.mode = now[i].command_mode;
        c.setpoint = now[i].setpoint;
        c.a_des_W = now[i].a_des_W;
        c.v_des_W = now[i].v_des_W;
        fleet->submit(id, c, k, t);
      }
      sample.any_avoiding |= now[i].avoiding;
      sample.any_reconfiguring |= now[i].reconfiguring;
    }
    // Formation error at this tick, against the parameters of this tick.
    if (next_affine.valid) {
      double e2 = 0;
      for (int id : spec.allIds()) {
        if (spec.roleOf(id) != scenario::Role::Follower) continue;
        const Eigen::Vector3d p_star = next_affine.s.A * spec.formation.nominal[static_cast<size_t>(id - 1)] + next_affine.s.b;
        const Eigen::Vector3d p = fleet->view(fleet->indexOf(id)).state.p_W;
        const Eigen::Vector3d d = p - p_star;
        e2 += spec.formation.dimension == 2 ? d.head<2>().squaredNorm() : d.squaredNorm();
      }
      sample.formation_error_m = std::sqrt(e2);
    }
    std::vector<Eigen::Vector3d> p_drones, v_drones;
    for (int i = 0; i < fleet->size(); ++i) {
      p_drones.push_back(fleet->view(i).state.p_W);
      v_drones.push_back(fleet->view(i).state.v_W);
    }
    sample.wing_span_m = formation::wingSpan(p_drones, v_drones).value_or(0.0);
    for (int i = 0; i < fleet->size(); ++i) {
      const simulation::DroneView v = fleet->view(i);
      sample.min_clearance_m = std::min(sample.min_clearance_m, v.clearance_m);
      for (int j = i + 1; j < fleet->size(); ++j)
        sample.min_interdrone_m = std::min(sample.min_interdrone_m, (v.state.p_W - fleet->view(j).state.p_W).norm());
    }
    const int substeps = static_cast<int>(std::lround(dt / spec.timing.dt_physics_s));
    for (int s = 0; s < substeps; ++s) fleet->step(t + s * spec.timing.dt_physics_s, spec.timing.dt_physics_s, events);
    fleet->endTick(t + dt, events);
    for (const auto& e : events)
      if (e.kind == simulation::FleetEvent::Kind::CollisionObstacle || e.kind == simulation::FleetEvent::Kind::CollisionDrone)
        ++sample.collisions;
    events.clear();
    last = now;
    has_last.assign(brains.size(), true);
    for (size_t i = 0; i < brains.size(); ++i)
      if (!stopped[i]) last_tick[i] = k;
    affine = next_affine;
    ++k;
    return sample;
  }
};

InProcessSwarm::InProcessSwarm(const scenario::ScenarioSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
InProcessSwarm::~InProcessSwarm() = default;
SwarmSample InProcessSwarm::step() { return impl_->step(); }
double InProcessSwarm::time_s() const { return impl_->k * impl_->spec.timing.dt_control_s; }
const simulation::Fleet& InProcessSwarm::fleet() const { return *impl_->fleet; }

Eigen::Vector3d InProcessSwarm::position(int id) const {
  const int idx = impl_->fleet->indexOf(id);
  if (idx >= 0) return impl_->fleet->view(idx).state.p_W;
  return impl_->last[static_cast<size_t>(id - 1)].p_W;
}

void InProcessSwarm::stopAgent(int id) { impl_->stopped.at(static_cast<size_t>(id - 1)) = true; }

const Outputs& InProcessSwarm::outputs(int id) const { return impl_->last[static_cast<size_t>(id - 1)]; }

Eigen::Vector3d InProcessSwarm::target(int id) const {
  const auto& a = impl_->affine.s;
  return a.A * impl_->spec.formation.nominal[static_cast<size_t>(id - 1)] + a.b;
}

}  // namespace swarm::autonomy
