// The scenario as a process on the bus loads it: the pure loader's
// (core/scenario), with the LCM URL the bridge chooses when neither the file
// nor --lcm-url names one. The default URL is a transport rule, so it lives
// here and not in the scenario.
#pragma once

#include <string>

#include "bridge/lcm_url.hpp"
#include "scenario/scenario.hpp"

namespace swarm::bridge {

inline scenario::ScenarioSpec loadScenario(const std::string& path, const scenario::LoadOptions& opt = {}) {
  scenario::ScenarioSpec s = scenario::loadScenario(path, opt);
  if (s.lcm_url.empty()) s.lcm_url = defaultLcmUrl(s.numAgents());
  return s;
}

}  // namespace swarm::bridge
