#include "bridge/channels.hpp"

#include <cctype>

namespace swarm::bridge {

std::string senseChannel(int id) { return kPrefix + "SENSE_" + std::to_string(id); }
std::string commandChannel(int id) { return kPrefix + "CMD_" + std::to_string(id); }
std::string poseChannel(int id) { return kPrefix + "POSE_" + std::to_string(id); }
std::string statusChannel(int id) { return kPrefix + "STATUS_" + std::to_string(id); }

std::vector<std::string> swarmChannels(int num_agents) {
  std::vector<std::string> out{kAffineChannel, kTickChannel, kEventChannel, kSimStatusChannel, kRunInfoChannel};
  for (int id = 1; id <= num_agents; ++id)
    for (const auto& ch : {senseChannel(id), commandChannel(id), poseChannel(id), statusChannel(id)}) out.push_back(ch);
  return out;
}

std::optional<int> channelId(const std::string& channel) {
  const size_t us = channel.rfind('_');
  if (us == std::string::npos || us + 1 >= channel.size()) return std::nullopt;
  const size_t digits = channel.size() - us - 1;
  if (digits > 6) return std::nullopt;
  int id = 0;
  for (size_t i = us + 1; i < channel.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(channel[i]))) return std::nullopt;
    id = id * 10 + (channel[i] - '0');
  }
  if (id <= 0) return std::nullopt;
  return id;
}

std::string channelKind(const std::string& channel) {
  if (channel.compare(0, kPrefix.size(), kPrefix) != 0) return "";
  std::string rest = channel.substr(kPrefix.size());
  if (channelId(channel)) rest = rest.substr(0, rest.rfind('_'));
  return rest;
}

}  // namespace swarm::bridge
