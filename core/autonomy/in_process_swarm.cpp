#include "autonomy/in_process_swarm.hpp"

#include <cmath>

#include "autonomy/agent_loop.hpp"
#include "formation/stress.hpp"
#include "formation/wing_span.hpp"
#include "simulation/sim_core.hpp"

namespace swarm::autonomy {

struct InProcessSwarm::Impl {
  scenario::ScenarioSpec spec;
  std::unique_ptr<simulation::SimCore> sim;
  std::vector<std::unique_ptr<AgentLoop>> loops;  // index id-1
  std::vector<std::vector<int>> readers;          // index id-1: the agents that read its pose
  std::vector<Outputs> last;                      // outputs of the last step, index id-1
  std::vector<bool> stopped;                      // per agent: stopAgent() was called
  AffineInput affine;                             // the newest parameters published
  simulation::DroneSense sense;
  std::vector<simulation::FleetEvent> events;

  static scenario::ScenarioSpec inLockstep(scenario::ScenarioSpec s) {
    // One clock for everyone: the agents use their neighbours' poses of tick
    // k-1, as over LCM in lockstep, whatever mode the scenario names.
    s.lockstep = true;
    return s;
  }

  explicit Impl(const scenario::ScenarioSpec& s) : spec(inLockstep(s)) {
    sim = std::make_unique<simulation::SimCore>(spec);
    const formation::StressDesign stress = formation::designStress(spec.formation);
    for (int id : spec.allIds()) loops.push_back(std::make_unique<AgentLoop>(spec, stress, sim->airframe(), id));
    readers.resize(loops.size());
    for (const auto& l : loops)
      for (int j : l->brain().neighbourIds()) readers[static_cast<size_t>(j - 1)].push_back(l->id());
    last.resize(loops.size());
    stopped.assign(loops.size(), false);
    sim->beginTick(0);
  }

  SwarmSample step() {
    const int64_t k = sim->tick();
    const double t = sim->t_s();
    SwarmSample sample;
    sample.t_s = t;
    // Each agent as its process does: the simulator's data of tick k in, one
    // step, its messages out to those who hear them (they use them from k+1).
    for (size_t i = 0; i < loops.size(); ++i) {
      if (stopped[i]) continue;  // its last pose is what its neighbours hold
      AgentLoop& loop = *loops[i];
      const int id = loop.id();
      if (loop.physical()) {
        sim->sense(sim->fleet().indexOf(id), sense);
        loop.onSense(sense);
      } else {
        loop.onSimTick(k, true);
      }
      const StepMessages m = loop.step(k, t, true);
      for (int r : readers[i]) loops[static_cast<size_t>(r - 1)]->onNeighbourPose(id, m.pose);
      if (m.has_affine) {
        for (const auto& l : loops) l->onAffine(m.affine);
        affine.valid = true;
        affine.source_id = id;
        affine.tick = k;
        affine.t_s = t;
        affine.s = m.affine.s;
      }
      if (m.has_command) sim->submit(id, m.command);
      last[i] = m.out;
      sample.any_avoiding |= m.out.avoiding;
      sample.any_reconfiguring |= m.out.reconfiguring;
    }
    const simulation::Fleet& fleet = sim->fleet();
    // Formation error at this tick, against the parameters of this tick.
    if (affine.valid) {
      double e2 = 0;
      for (int id : spec.allIds()) {
        if (spec.roleOf(id) != scenario::Role::Follower) continue;
        const Eigen::Vector3d p_star = affine.s.A * spec.formation.nominal[static_cast<size_t>(id - 1)] + affine.s.b;
        const Eigen::Vector3d p = fleet.view(fleet.indexOf(id)).state.p_W;
        const Eigen::Vector3d d = p - p_star;
        e2 += spec.formation.dimension == 2 ? d.head<2>().squaredNorm() : d.squaredNorm();
      }
      sample.formation_error_m = std::sqrt(e2);
    }
    std::vector<Eigen::Vector3d> p_drones, v_drones;
    for (int i = 0; i < fleet.size(); ++i) {
      p_drones.push_back(fleet.view(i).state.p_W);
      v_drones.push_back(fleet.view(i).state.v_W);
    }
    sample.wing_span_m = formation::wingSpan(p_drones, v_drones).value_or(0.0);
    for (int i = 0; i < fleet.size(); ++i) {
      const simulation::DroneView v = fleet.view(i);
      sample.min_clearance_m = std::min(sample.min_clearance_m, v.clearance_m);
      for (int j = i + 1; j < fleet.size(); ++j)
        sample.min_interdrone_m = std::min(sample.min_interdrone_m, (v.state.p_W - fleet.view(j).state.p_W).norm());
    }
    sim->advance(events);
    for (const auto& e : events)
      if (e.kind == simulation::FleetEvent::Kind::CollisionObstacle || e.kind == simulation::FleetEvent::Kind::CollisionDrone)
        ++sample.collisions;
    events.clear();
    sim->beginTick(k + 1);
    return sample;
  }
};

InProcessSwarm::InProcessSwarm(const scenario::ScenarioSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
InProcessSwarm::~InProcessSwarm() = default;
SwarmSample InProcessSwarm::step() { return impl_->step(); }
double InProcessSwarm::time_s() const { return impl_->sim->t_s(); }
const simulation::Fleet& InProcessSwarm::fleet() const { return impl_->sim->fleet(); }

Eigen::Vector3d InProcessSwarm::position(int id) const {
  const simulation::Fleet& fleet = impl_->sim->fleet();
  const int idx = fleet.indexOf(id);
  if (idx >= 0) return fleet.view(idx).state.p_W;
  return impl_->last[static_cast<size_t>(id - 1)].p_W;
}

void InProcessSwarm::stopAgent(int id) { impl_->stopped.at(static_cast<size_t>(id - 1)) = true; }

const Outputs& InProcessSwarm::outputs(int id) const { return impl_->last[static_cast<size_t>(id - 1)]; }

Eigen::Vector3d InProcessSwarm::target(int id) const {
  const auto& a = impl_->affine.s;
  return a.A * impl_->spec.formation.nominal[static_cast<size_t>(id - 1)] + a.b;
}

}  // namespace swarm::autonomy
