#include "after_flight.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "bridge/runtime.hpp"
#include "supervisor.hpp"

namespace fs = std::filesystem;

namespace swarm::launch {

int runReport(const LaunchOptions& o, const std::string& bin, EventLog& ev) {
  if (o.no_report) return 0;
  const std::string log = o.out_dir + "/swarm.lcmlog";
  Supervisor sup;
  std::vector<std::string> rep_argv{bin + "/swarm-report", log, "--out", o.out_dir};
  if (o.no_plots) rep_argv.push_back("--no-plots");
  ChildSpec rep{"report", rep_argv, o.out_dir + "/logs/report.log"};
  int rc = 0;
  auto wait_child = [&](const ChildSpec& spec) -> int {
    try {
      sup.start(spec);
    } catch (const std::exception& e) {
      ev.note("error", e.what());
      return 1;
    }
    while (true) {
      for (const ExitInfo& e : sup.reap()) return e.signaled ? 128 + e.code : e.code;
      if (bridge::stopRequested()) {
        sup.stopAll(2.0);
        return 130;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  rc = wait_child(rep);
  if (rc != 0) {
    ev.note("error", "swarm-report failed (exit " + std::to_string(rc) + "), see " + o.out_dir + "/logs/report.log");
    return rc;
  }
  if (o.render) {
    std::vector<std::string> argv{bin + "/swarm-render", log, "--out", o.out_dir + "/images"};
    std::istringstream extra(o.render_args);
    for (std::string a; extra >> a;) argv.push_back(a);
    const int rr = wait_child(ChildSpec{"render", argv, o.out_dir + "/logs/render.log"});
    if (rr != 0) {
      ev.note("error", "swarm-render failed (exit " + std::to_string(rr) + "), see " + o.out_dir + "/logs/render.log");
      return rr;
    }
  }
  return 0;
}

std::optional<nlohmann::json> readMetrics(const std::string& dir) {
  std::ifstream in(dir + "/metrics.json");
  if (!in) return std::nullopt;
  nlohmann::json m;
  try {
    in >> m;
  } catch (...) {
    return std::nullopt;
  }
  return m;
}

void foldAuditIntoMetrics(const std::string& dir, const nlohmann::json& audit) {
  const std::string path = dir + "/metrics.json";
  std::optional<nlohmann::json> m = readMetrics(dir);
  if (!m) return;
  (*m)["log_audit"] = audit;
  std::ofstream(path + ".tmp") << m->dump(2) << "\n";
  fs::rename(path + ".tmp", path);
}

void printSummary(const std::string& dir) {
  const std::optional<nlohmann::json> loaded = readMetrics(dir);
  if (!loaded) return;
  const nlohmann::json& m = *loaded;
  std::cout << "run: " << dir << "\n";
  for (const char* k : {"agents", "physical_drones", "duration_s", "collisions", "min_interdrone_distance_m",
                        "min_obstacle_clearance_m", "formation_error_max_m", "formation_error_final_m",
                        "convergence_time_s", "deadline_misses", "messages_dropped"})
    if (m.contains(k)) std::cout << "  " << k << ": " << m[k].dump() << "\n";
}

}  // namespace swarm::launch
