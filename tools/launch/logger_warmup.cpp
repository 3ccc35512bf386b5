#include "logger_warmup.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bridge/lcm_url.hpp"
#include "warmup_channel.hpp"

namespace swarm::launch {

int warmUpLoggerPorts(const std::string& lcm_url, const std::vector<std::string>& channels, double settle_s) {
  if (lcm_url.rfind("mpudpm://", 0) != 0) return 0;
  const bridge::LcmGroup group = bridge::parseLcmUrl(lcm_url);
  const int nports = group.nports;
  if (nports <= 1) return 0;
  const auto portIndex = [&](const std::string& channel) {
    return static_cast<size_t>(bridge::portForChannel(group, channel) - group.base_port);
  };
  std::vector<bool> wanted(static_cast<size_t>(nports), false);
  int needed = 0;
  for (const std::string& c : channels) {
    const size_t p = portIndex(c);
    if (!wanted[p]) ++needed;
    wanted[p] = true;
  }
  // One warm-up channel name per wanted port: the first suffix that lands on it.
  std::vector<std::string> channel(static_cast<size_t>(nports));
  int found = 0;
  for (int k = 0; found < needed && k < 1000 * nports; ++k) {
    const std::string name = std::string(swarm::logio::kLoggerWarmupPrefix) + std::to_string(k);
    const size_t p = portIndex(name);
    if (wanted[p] && channel[p].empty()) {
      channel[p] = name;
      ++found;
    }
  }
  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) throw std::runtime_error("LCM could not start on " + lcm_url + " (no multicast route?)");
  for (const std::string& c : channel)
    if (!c.empty()) lcm.publish(c, "", 0);
  std::this_thread::sleep_for(std::chrono::duration<double>(settle_s));
  return found;
}

}  // namespace swarm::launch
