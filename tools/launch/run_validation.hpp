// Everything the launcher checks before it starts a single process: the
// scenario and the formation, world and airframe files it names, and that the
// formation admits a stress matrix. Any problem throws with file, key and reason.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "formation/formation_spec.hpp"
#include "scenario/scenario.hpp"

namespace swarm::launch {

struct RunPlan {
  std::string name;
  std::vector<int> agent_ids;  // every agent process to start (physical and virtual)
  int physical = 0;
  std::string mode;            // "lockstep" | "realtime"
  double duration_s = 0;
  std::string lcm_url;
  double start_timeout_s = 30;
  double restart_delay_s = 1;
  bool restart_dead_agents = true;
  double sim_lost_exit_s = 2;          // agents exit this long after the simulator is gone
  formation::FormationSpec formation;  // as resolved (generated for --agents N)
  Eigen::MatrixXd stress;              // its designed stress, written for the processes
};

/// `overrides`: what the command line overrides (--agents, --mode, --duration, --lcm-url, --auth-key).
RunPlan validateRun(const std::string& scenario_path, const scenario::LoadOptions& overrides);

}  // namespace swarm::launch
