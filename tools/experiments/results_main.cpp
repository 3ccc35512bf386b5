// swarm-results: the experiments' results table (README) from the runs of
// tools/swarm-experiments: one row per experiment of config/experiments.yaml
// with what swarm-report measured beside what the paper reports, and the
// command that regenerates the row.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {

std::string fmt(const nlohmann::json& v, int digits, const char* unit) {
  if (v.is_null()) return "never";
  if (!v.is_number()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f%s", digits, v.get<double>(), unit);
  return buf;
}

// Mean formation error from tracking_error.csv (t_s, formation_error_m, ...)
// over t >= from_s; NaN when the file is missing or has no such rows.
double meanErrorAfter(const std::string& csv_path, double from_s) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);  // header
  double sum = 0;
  long n = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, e;
    if (!std::getline(row, t, ',') || !std::getline(row, e, ',') || e.empty()) continue;
    if (std::stod(t) < from_s) continue;
    sum += std::stod(e);
    ++n;
  }
  return n ? sum / n : std::nan("");
}

}  // namespace

int main(int argc, char** argv) {
  std::string experiments = "config/experiments.yaml", runs = "runs/experiments", mode = "lockstep";
  CLI::App app{"swarm-results: the results table of the paper's experiments from their runs."};
  app.add_option("--experiments", experiments, "experiments file");
  app.add_option("--runs", runs, "folder with one run folder per scenario (tools/swarm-experiments)");
  app.add_option("--mode", mode, "mode the runs were made in (for the command column)");
  CLI11_PARSE(app, argc, argv);
  YAML::Node root;
  try {
    root = YAML::LoadFile(experiments);
  } catch (const std::exception& e) {
    std::cerr << "swarm-results: " << experiments << ": " << e.what() << "\n";
    return 2;
  }
  std::cout << "| experiment | paper | formed at | peak error avoiding | back in shape after | mean error once formed | "
               "min clearance | min drone distance | collisions | command |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
  int unusable = 0;  // scenarios without a run, or whose log is incomplete
  for (const YAML::Node& e : root["experiments"]) {
    const std::string s = e["scenario"].as<std::string>();
    const std::string path = runs + "/" + s + "/metrics.json";
    std::ifstream in(path);
    nlohmann::json m;
    if (!(in >> m)) {
      std::cerr << "swarm-results: no run for " << s << " (" << path << ")\n";
      ++unusable;
      continue;
    }
    // Avoidance once the formation has formed (the take-off, where drones
    // also push each other apart, is the convergence column): the peak error
    // while avoiding and the worst time back into shape.
    const nlohmann::json formed = m["convergence_time_s"];
    const double from = formed.is_number() ? formed.get<double>() : 0.0;
    nlohmann::json peak = nullptr, recovery = nullptr;
    bool any = false;
    for (const auto& ep : m["avoidance"]) {
      if (ep["start_s"].get<double>() < from) continue;
      any = true;
      const double p = ep["peak_formation_error_m"].get<double>();
      if (peak.is_null() || p > peak.get<double>()) peak = p;
      if (ep["recovery_time_s"].is_null()) recovery = "never";
      else if (!recovery.is_string() && (recovery.is_null() || ep["recovery_time_s"].get<double>() > recovery.get<double>()))
        recovery = ep["recovery_time_s"];
    }
    const double mean = meanErrorAfter(runs + "/" + s + "/tracking_error.csv", from);
    // A run whose log misses published messages (swarm-launch's audit) is
    // no result: its row says so and the table exits non-zero.
    std::string log_note;
    if (m.contains("log_audit") && !m["log_audit"].value("complete", false)) {
      log_note = " **log incomplete: " + std::to_string(m["log_audit"].value("missing", int64_t{0})) + " of " +
                 std::to_string(m["log_audit"].value("published", int64_t{0})) + " messages missing**";
      ++unusable;
    }
    std::ostringstream row;
    row << "| " << s << " (" << e["section"].as<std::string>() << ")" << log_note << " | " << e["paper"].as<std::string>() << " | "
        << fmt(formed, 1, " s") << " | " << (any ? fmt(peak, 2, " m") : std::string("none")) << " | "
        << (any ? (recovery.is_string() ? std::string("never") : fmt(recovery, 1, " s")) : std::string("-")) << " | "
        << (std::isnan(mean) ? std::string("-") : fmt(mean, 3, " m")) << " | " << fmt(m["min_obstacle_clearance_m"], 2, " m") << " | "
        << fmt(m["min_interdrone_distance_m"], 2, " m") << " | " << m["collisions"].get<int>() << " | `tools/swarm-launch config/scenarios/"
        << s << ".yaml --mode " << mode << "` |";
    std::cout << row.str() << "\n";
  }
  return unusable ? 1 : 0;
}
