#include "bridge/lcm_url.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <algorithm>
#include <regex>
#include <stdexcept>

#include "bridge/channels.hpp"

namespace swarm::bridge {
namespace {
const std::regex& urlRegex() {
  static const std::regex re(R"(^(udpm|mpudpm)://([0-9.]+):([0-9]+)(\?(.*))?$)");
  return re;
}
}  // namespace

bool isMulticastUrl(const std::string& url) { return std::regex_match(url, urlRegex()); }

LcmGroup parseLcmUrl(const std::string& url) {
  std::smatch m;
  if (!std::regex_match(url, m, urlRegex())) throw std::invalid_argument("not a udpm:// or mpudpm:// URL: " + url);
  LcmGroup g;
  g.address = m[2];
  g.base_port = std::stoi(m[3]);
  g.multiport = m[1] == "mpudpm";
  in_addr a{};
  if (inet_aton(g.address.c_str(), &a) == 0 || !IN_MULTICAST(ntohl(a.s_addr)))
    throw std::invalid_argument("not a multicast address: " + g.address);
  bool have_nports = false;
  const std::string query = m[5];
  static const std::regex kv(R"(([a-z_]+)=([^&]*))");
  for (auto it = std::sregex_iterator(query.begin(), query.end(), kv); it != std::sregex_iterator(); ++it) {
    const std::string key = (*it)[1], value = (*it)[2];
    try {
      if (key == "nports") {
        g.nports = std::stoi(value);
        have_nports = true;
      } else if (key == "recv_buf_size") {
        g.recv_buf_bytes = std::stoi(value);
      }
    } catch (const std::exception&) {
      throw std::invalid_argument("bad value for " + key + " in " + url);
    }
  }
  if (g.multiport && !have_nports) throw std::invalid_argument("mpudpm URL without nports=: " + url);
  if (!g.multiport) g.nports = 1;
  if (g.nports < 1 || g.base_port < 1 || g.base_port + g.nports - 1 > 65535)
    throw std::invalid_argument("port range out of bounds: " + url);
  return g;
}

namespace {
// djb2 exactly as lcm_mpudpm.c computes it (over `char`, which is signed
// here: only bytes >= 0x80 would tell the difference).
uint32_t lcmChannelHash(const std::string& channel) {
  uint32_t hash = 5381;
  for (const char c : channel) hash += (hash << 5) + static_cast<uint32_t>(static_cast<int>(c));
  return hash;
}
}  // namespace

int portForChannel(const LcmGroup& group, const std::string& channel) {
  if (!group.multiport) return group.base_port;
  return group.base_port + static_cast<int>(lcmChannelHash(channel) % static_cast<uint32_t>(group.nports));
}

const std::vector<std::string>& lcmInternalChannels() {
  static const std::vector<std::string> kChannels{"#!mpudpm_SELF_TEST", "#!mpudpm_CH2PRT_UPD", "#!mpudpm_CH2PRT_REQ"};
  return kChannels;
}

int choosePortCount(const std::vector<std::string>& channels, int min_ports, int max_ports) {
  if (min_ports < 1 || max_ports < min_ports) throw std::invalid_argument("choosePortCount: bad port range");
  std::vector<uint32_t> hashes, internal;
  for (const auto& c : channels) hashes.push_back(lcmChannelHash(c));
  for (const auto& c : lcmInternalChannels()) internal.push_back(lcmChannelHash(c));
  int best = min_ports;
  long best_cost = -1;
  std::vector<int> load;
  for (int n = min_ports; n <= max_ports; ++n) {
    load.assign(static_cast<size_t>(n), 0);
    // Ports no channel should share: the internal channels' and the base
    // port, which every lcm::LCM's reader thread also listens on.
    load[0] = 1000000;
    for (uint32_t h : internal) load[h % n] = 1000000;
    long cost = 0;
    for (uint32_t h : hashes) cost += load[h % n]++;
    if (best_cost < 0 || cost < best_cost) {
      best = n;
      best_cost = cost;
      if (cost == 0) break;
    }
  }
  return best;
}

std::string defaultLcmUrl(int num_agents) {
  // mpudpm maps every channel onto one of nports ports (by a hash of its
  // name), so a process only wakes for the ports of the channels it
  // subscribes to. ~4 ports per channel, and of those counts the one that
  // keeps the swarm's channels off LCM's internal ports and apart from each
  // other (choosePortCount). The stock lcm-logger joins every port it
  // learns of through select(), so stay well under FD_SETSIZE (1024).
  const std::vector<std::string> channels = swarmChannels(num_agents);
  const int lo = std::clamp(4 * static_cast<int>(channels.size()), 64, 900);
  const int nports = choosePortCount(channels, lo, std::min(lo + 100, 1000));
  return "mpudpm://239.255.76.67:7667?ttl=0&nports=" + std::to_string(nports) + "&recv_buf_size=4194304";
}

}  // namespace swarm::bridge
