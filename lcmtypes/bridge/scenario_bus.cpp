#include "bridge/scenario_bus.hpp"

#include <set>
#include <string>

#include "bridge/auth.hpp"

namespace swarm::bridge {

std::unique_ptr<Bus> openScenarioBus(const scenario::ScenarioSpec& spec, ReceivePath path) {
  auto bus = std::make_unique<Bus>(spec.lcm_url, path);
  const scenario::Security& sec = spec.security;
  if (!sec.auth_key_file.empty()) {
    std::set<std::string> kinds(sec.signed_kinds.begin(), sec.signed_kinds.end());
    bus->enableAuth(
        std::make_shared<Authenticator>(Authenticator::readKeyFile(sec.auth_key_file), kScenarioKeyId, sec.max_age_s),
        kinds);
  }
  return bus;
}

}  // namespace swarm::bridge
