#include "logger_warmup.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <regex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "warmup_channel.hpp"

namespace swarm::launch {

int mpudpmPortIndex(const std::string& channel, int nports) {
  uint32_t hash = 5381;  // djb2, as mpudpm_str_hash
  for (char c : channel) hash += (hash << 5) + static_cast<uint32_t>(static_cast<signed char>(c));
  return static_cast<int>(hash % static_cast<uint32_t>(nports));
}

int warmUpLoggerPorts(const std::string& lcm_url, const std::vector<std::string>& channels, double settle_s) {
  if (lcm_url.rfind("mpudpm://", 0) != 0) return 0;
  std::smatch m;
  static const std::regex nports_re(R"([?&]nports=([0-9]+))");
  if (!std::regex_search(lcm_url, m, nports_re)) return 0;  // LCM's default: one port, nothing to warm
  const int nports = std::stoi(m[1]);
  if (nports <= 1) return 0;
  std::vector<bool> wanted(static_cast<size_t>(nports), false);
  int needed = 0;
  for (const std::string& c : channels) {
    const size_t p = static_cast<size_t>(mpudpmPortIndex(c, nports));
    if (!wanted[p]) ++needed;
    wanted[p] = true;
  }
  // One warm-up channel name per wanted port: the first suffix that lands on it.
  std::vector<std::string> channel(static_cast<size_t>(nports));
  int found = 0;
  for (int k = 0; found < needed && k < 1000 * nports; ++k) {
    const std::string name = std::string(swarm::logio::kLoggerWarmupPrefix) + std::to_string(k);
    const size_t p = static_cast<size_t>(mpudpmPortIndex(name, nports));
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
