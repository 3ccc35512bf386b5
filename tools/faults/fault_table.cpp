#include "fault_table.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace fs = std::filesystem;

namespace swarm::faults {

std::vector<nlohmann::json> readRows(const std::string& dir) {
  std::vector<std::pair<std::string, nlohmann::json>> rows;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".json") continue;
    nlohmann::json j;
    try {
      std::ifstream in(entry.path());
      in >> j;
    } catch (const std::exception&) {
      j = nullptr;
    }
    if (!j.is_object()) {
      j = nlohmann::json{{"test", entry.path().stem().string()},
                         {"fault", "unreadable result " + entry.path().filename().string()},
                         {"passed", false}};
    }
    const std::string key = j.value("test", entry.path().stem().string());
    rows.emplace_back(key, j);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<nlohmann::json> out;
  for (auto& r : rows) out.push_back(std::move(r.second));
  return out;
}

std::string cell(const nlohmann::json& row, const std::string& key, int decimals) {
  if (!row.contains(key) || row[key].is_null()) return "-";
  const nlohmann::json& v = row[key];
  std::string s;
  if (v.is_string()) {
    s = v.get<std::string>();
  } else if (v.is_boolean()) {
    s = v.get<bool>() ? "yes" : "no";
  } else if (v.is_number_float() && decimals >= 0) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(decimals) << v.get<double>();
    s = o.str();
  } else {
    s = v.dump();
  }
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out.empty() ? "-" : out;
}

std::string resultCell(const nlohmann::json& row) {
  if (!row.value("passed", false)) return "FAIL";
  // A flight row carries convergence_time_s (null: the formation never
  // settled within tolerance). A row that passes without converging passed
  // what was asked of it (safety), and the table says it did not converge.
  if (row.contains("convergence_time_s") && row["convergence_time_s"].is_null()) return "converged: no";
  return "pass";
}

std::string markdownTable(const std::vector<nlohmann::json>& rows) {
  std::ostringstream o;
  // Lost, late and duplicate are three counts (SequenceTracker): a message
  // overtaken by a later one is late, not lost.
  o << "| fault | injected | what the swarm did | collisions | messages rejected | messages lost | messages late | "
       "messages duplicate | publish failures | final formation error [m] | closest pair [m] | result |\n";
  o << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  for (const nlohmann::json& r : rows) {
    const bool passed = r.value("passed", false);
    o << "| " << cell(r, "fault") << " | " << cell(r, "injected") << " | " << cell(r, "behaviour") << " | "
      << cell(r, "collisions") << " | " << cell(r, "messages_rejected") << " | " << cell(r, "messages_dropped") << " | "
      << cell(r, "messages_late") << " | " << cell(r, "messages_duplicate") << " | " << cell(r, "publish_failed") << " | "
      << cell(r, "formation_error_final_m", 3) << " | " << cell(r, "min_interdrone_distance_m", 2) << " | "
      << resultCell(r) << " |\n";
  }
  return o.str();
}

}  // namespace swarm::faults
