// The faults table: one row per JSON result file that a fault test wrote
// (tests/faults, and any other test that writes rows of the same shape):
//
//   {"test", "fault", "injected", "behaviour", "collisions", "messages_rejected",
//    "messages_dropped" (numbers never received), "messages_late", "messages_duplicate",
//    "publish_failed", "formation_error_final_m", "min_interdrone_distance_m",
//    "passed", ...}
//
// Missing or null values print as "-". Pure: reads files, returns text.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace swarm::faults {

/// Every *.json row in `dir`, in test order (ordered by "test", then file name).
/// A file that is not a JSON object is returned as a row whose fault names it
/// and whose "passed" is false, so a broken row never goes unseen.
std::vector<nlohmann::json> readRows(const std::string& dir);

/// The markdown table: fault | injected | what the swarm did | collisions |
/// messages rejected | messages lost | messages late | messages duplicate | publish failures |
/// final formation error | closest pair | result (resultCell).
std::string markdownTable(const std::vector<nlohmann::json>& rows);

/// The result column: "FAIL"; "converged: no" for a passed flight row whose
/// convergence_time_s is null (it passed on safety alone); else "pass".
std::string resultCell(const nlohmann::json& row);

/// A cell: '|' escaped, newlines as spaces, null/missing as "-".
std::string cell(const nlohmann::json& row, const std::string& key, int decimals = -1);

}  // namespace swarm::faults
