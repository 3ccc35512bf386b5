#include "bridge/publish_report.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

namespace swarm::bridge {

bool writePublishReport(const std::string& path, const std::string& process, const Bus& bus) {
  if (path.empty()) return true;
  nlohmann::json channels = nlohmann::json::object();
  for (const auto& [ch, n] : bus.publishedPerChannel()) channels[ch] = {{"sent", n.sent}, {"failed", n.failed}};
  nlohmann::json j{{"process", process}, {"pid", static_cast<int>(getpid())}, {"channels", channels}};
  // What the receiving side measured of its own losses: datagrams the
  // kernel dropped because this process's socket buffer was full.
  if (const UdpmCounters* rx = bus.directCounters()) j["kernel_dropped"] = rx->kernel_dropped;
  std::error_code ec;
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << "\n";
    if (!out) {
      std::cerr << process << ": cannot write the publish report " << tmp << "\n";
      return false;
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::cerr << process << ": cannot write the publish report " << path << ": " << ec.message() << "\n";
    return false;
  }
  return true;
}

}  // namespace swarm::bridge
