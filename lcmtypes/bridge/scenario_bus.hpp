// The bus of a scenario's process (simulator or agent): on the scenario's
// LCM URL, signing and verifying the kinds its security section names with
// its key. The one place a process turns `security:` into an Authenticator.
#pragma once

#include <memory>

#include "bridge/bus.hpp"
#include "scenario/scenario.hpp"

namespace swarm::bridge {

/// Key id of the scenario's shared key (one key per run).
constexpr int32_t kScenarioKeyId = 1;

/// Opens the bus on spec.lcm_url; with security.auth_key_file set, signs and
/// verifies security.signed_kinds (throws std::runtime_error naming a key
/// file that cannot be read or is too short).
std::unique_ptr<Bus> openScenarioBus(const scenario::ScenarioSpec& spec, ReceivePath path);

}  // namespace swarm::bridge
