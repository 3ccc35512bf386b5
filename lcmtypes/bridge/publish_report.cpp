#include "bridge/publish_report.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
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

PublishReport readPublishReport(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the publish report");
  try {
    nlohmann::json j;
    in >> j;
    PublishReport r;
    r.process = j.at("process").get<std::string>();
    r.pid = j.at("pid").get<int64_t>();
    for (const auto& [ch, n] : j.at("channels").items())
      r.channels[ch] = PublishReport::Channel{n.at("sent").get<int64_t>(), n.at("failed").get<int64_t>()};
    r.kernel_dropped = j.value("kernel_dropped", int64_t{0});
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace swarm::bridge
