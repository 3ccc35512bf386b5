#include "run_validation.hpp"

#include "bridge/auth.hpp"
#include "bridge/load_scenario.hpp"
#include "dynamics/airframe.hpp"
#include "formation/stress.hpp"
#include "scenario/scenario.hpp"
#include "world/world_spec.hpp"

namespace swarm::launch {

RunPlan validateRun(const std::string& scenario_path, const scenario::LoadOptions& overrides) {
  const scenario::ScenarioSpec spec = bridge::loadScenario(scenario_path, overrides);
  // The same checks the processes make at start, so they cannot fail later.
  const formation::StressDesign design = formation::designStress(spec.formation);
  dynamics::loadAirframeFile(spec.airframe_path);
  world::loadWorldFile(spec.world_path);
  if (!spec.security.auth_key_file.empty()) bridge::Authenticator::readKeyFile(spec.security.auth_key_file);

  RunPlan plan;
  plan.name = spec.name;
  plan.agent_ids = spec.allIds();
  plan.physical = static_cast<int>(spec.physicalIds().size());
  plan.mode = spec.lockstep ? "lockstep" : "realtime";
  plan.duration_s = spec.duration_s;
  plan.lcm_url = spec.lcm_url;
  plan.start_timeout_s = spec.timing.start_timeout_s;
  plan.restart_delay_s = spec.faults.restart_delay_s;
  plan.restart_dead_agents = spec.faults.restart_dead_agents;
  plan.sim_lost_exit_s = spec.timing.sim_lost_exit_s;
  plan.formation = spec.formation;
  plan.stress = design.omega;
  return plan;
}

}  // namespace swarm::launch
