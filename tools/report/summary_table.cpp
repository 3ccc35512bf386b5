#include "summary_table.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace swarm::report {
namespace {

using nlohmann::json;

std::string fmt(const json& v, const char* spec, const char* unit = "") {
  if (v.is_null()) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v.get<double>());
  return std::string(buf) + unit;
}

std::string cell(const json& v, const char* spec, int width) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%*s", width, fmt(v, spec).c_str());
  return buf;
}

}  // namespace

std::string logSizeLine(const json& size) {
  const double total = size["total_bytes"].get<double>();
  std::vector<std::pair<int64_t, std::string>> kinds;  // largest first
  for (const auto& [kind, s] : size["by_kind"].items()) kinds.emplace_back(s["bytes"].get<int64_t>(), kind);
  std::sort(kinds.rbegin(), kinds.rend());
  char buf[96];
  std::snprintf(buf, sizeof buf, "log size %.1f MB:", total * 1e-6);
  std::string line = buf;
  double rest = 0.0;
  for (size_t i = 0; i < kinds.size(); ++i) {
    const double share = total > 0 ? 100.0 * static_cast<double>(kinds[i].first) / total : 0.0;
    if (i >= 4) {
      rest += share;
      continue;
    }
    std::snprintf(buf, sizeof buf, "%s %s %.1f%%", i ? "," : "", kinds[i].second.c_str(), share);
    line += buf;
    if (kinds[i].second == "SENSE" && size["range_scan_bytes"].get<int64_t>() > 0) {
      std::snprintf(buf, sizeof buf, " (range scans %.1f%%)", 100.0 * size["range_scan_share"].get<double>());
      line += buf;
    }
  }
  if (kinds.size() > 4) {
    std::snprintf(buf, sizeof buf, ", other %.1f%%", rest);
    line += buf;
  }
  return line;
}

void printSummary(std::ostream& out, const json& m) {
  const std::string scenario = m.value("scenario", "");
  out << "swarm-report: " << (scenario.empty() ? "(no run_info)" : scenario) << "  ["
      << m["source"]["kind"].get<std::string>() << "]\n";
  char line[256];
  std::snprintf(line, sizeof line, "  agents %d (physical %d, followers %d)   duration %.2f s   ticks %lld\n",
                m["agents"].get<int>(), m["physical_drones"].get<int>(), m["followers"].get<int>(),
                m["duration_s"].get<double>(), static_cast<long long>(m["ticks"].get<int64_t>()));
  out << line;
  out << "  collisions                 " << m["collisions"] << " (obstacle " << m["collisions_obstacle"] << ", drone "
      << m["collisions_drone"] << ")\n";
  out << "  min inter-drone distance   " << fmt(m["min_interdrone_distance_m"], "%.3f", " m");
  if (!m["min_interdrone_pair"].is_null())
    out << "  (drones " << m["min_interdrone_pair"][0] << "-" << m["min_interdrone_pair"][1] << " at "
        << fmt(m["min_interdrone_time_s"], "%.2f", " s") << ")";
  out << "\n  min obstacle clearance     " << fmt(m["min_obstacle_clearance_m"], "%.3f", " m");
  if (!m["min_obstacle_clearance_drone"].is_null())
    out << "  (drone " << m["min_obstacle_clearance_drone"] << " at " << fmt(m["min_obstacle_clearance_time_s"], "%.2f", " s")
        << ")";
  out << "\n  formation error max/final  " << fmt(m["formation_error_max_m"], "%.3f") << " / "
      << fmt(m["formation_error_final_m"], "%.3f", " m") << "\n";
  out << "  convergence time           " << fmt(m["convergence_time_s"], "%.2f", " s") << "  (tolerance "
      << fmt(m["tolerance_m"], "%.3f", " m") << ", hold " << fmt(m["hold_s"], "%.1f", " s") << ")\n";
  out << "  avoidance episodes         " << m["avoidance_episodes"] << "  peak error "
      << fmt(m["peak_error_during_avoidance_m"], "%.3f", " m") << "  worst recovery "
      << (m["all_recovered"].get<bool>() ? fmt(m["recovery_time_s"], "%.2f", " s") : std::string("never")) << "\n";
  out << "  deadline misses " << m["deadline_misses"] << "   messages dropped " << m["messages_dropped"]
      << "   rejected " << m["messages_rejected"] << "   barrier timeouts " << m["barrier_timeouts"]
      << "   failsafes " << m["failsafe_events"] << "\n";
  const json& dec = m["decode"];
  out << "  decoded " << dec["decoded"] << " message(s), foreign " << dec["foreign_channel"] << ", undecodable "
      << dec["undecodable"];
  if (m.contains("log") && m["log"]["damaged"].get<bool>()) out << "; log damage: " << m["log"]["damage"].get<std::string>();
  out << "\n";
  if (m.contains("log_size")) out << "  " << logSizeLine(m["log_size"]) << "\n";

  if (m["per_drone"].empty()) return;
  out << "   id  role      min clr[m]  min dist[m]  max err[m]  final err[m]  path[m]  vmax[m/s]  misses  lost\n";
  std::vector<std::pair<int, const json*>> rows;  // JSON keys sort "10" before "2": order by id
  for (const auto& [id, d] : m["per_drone"].items()) rows.emplace_back(d["id"].get<int>(), &d);
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [id, dp] : rows) {
    const json& d = *dp;
    std::snprintf(line, sizeof line, "  %3d  %-8s", id, d["role"].get<std::string>().c_str());
    out << line << cell(d["min_clearance_m"], "%.3f", 12) << cell(d["min_distance_to_drone_m"], "%.3f", 13)
        << cell(d["max_tracking_error_m"], "%.3f", 12) << cell(d["final_tracking_error_m"], "%.3f", 14)
        << cell(d["path_length_m"], "%.1f", 9) << cell(d["max_speed_m_s"], "%.2f", 11);
    std::snprintf(line, sizeof line, "%8lld%6lld\n", static_cast<long long>(d["deadline_misses"].get<int64_t>()),
                  static_cast<long long>(d["msgs_lost"].get<int64_t>()));
    out << line;
  }
}

}  // namespace swarm::report
