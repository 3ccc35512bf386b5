#include "launch_timing.hpp"

#include <cstdio>
#include <fstream>

namespace swarm::launch {
namespace {

std::optional<nlohmann::json> readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    nlohmann::json j;
    in >> j;
    return j;
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace

void readReportFigures(const std::string& run_dir, LaunchTiming& t) {
  if (const auto m = readJson(run_dir + "/metrics.json")) {
    const nlohmann::json& s = (*m)["sim_status"];
    if (s.is_object() && s.contains("realtime_factor") && s["realtime_factor"].is_number())
      t.sim_realtime_factor = s["realtime_factor"].get<double>();
  }
  if (const auto r = readJson(run_dir + "/report_timing.json"))
    if (r->contains("plots_s") && (*r)["plots_s"].is_number()) t.report_plots_s = (*r)["plots_s"].get<double>();
}

nlohmann::json LaunchTiming::toJson() const {
  const double report_s = seconds(report_start, end), plots_s = report_plots_s.value_or(0.0);
  return {{"simulated_s", simulated_s},
          {"wall_s", wallS()},
          {"realtime_factor", realtimeFactor()},
          {"sim_realtime_factor", sim_realtime_factor ? nlohmann::json(*sim_realtime_factor) : nlohmann::json(nullptr)},
          {"phases_s",
           {{"start_up", seconds(start, flight_start)},
            {"flight", seconds(flight_start, flight_end)},
            {"shutdown_and_audit", seconds(flight_end, report_start)},
            {"report", report_s - plots_s},
            {"plots", plots_s}}}};
}

std::string LaunchTiming::summary() const {
  const nlohmann::json j = toJson();
  const nlohmann::json& p = j["phases_s"];
  char sim[48] = "n/a";
  if (sim_realtime_factor) std::snprintf(sim, sizeof sim, "%.1fx", *sim_realtime_factor);
  char buf[384];
  std::snprintf(buf, sizeof buf,
                "whole command: %.1f s flown in %.2f s wall = %.1fx real time (simulator's own %s); start-up %.2f s, "
                "flight %.2f s, shutdown and log audit %.2f s, report %.2f s, plots %.2f s",
                simulated_s, wallS(), realtimeFactor(), sim, p["start_up"].get<double>(), p["flight"].get<double>(),
                p["shutdown_and_audit"].get<double>(), p["report"].get<double>(), p["plots"].get<double>());
  return buf;
}

}  // namespace swarm::launch
