// The short human-readable summary swarm-report prints on stdout.
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace swarm::report {

/// Prints the headline metrics and one row per agent, from the metrics.json
/// object (so the table can never disagree with the file).
void printSummary(std::ostream& out, const nlohmann::json& metrics);

/// "log size 35.4 MB: SENSE 71.3% (range scans 52.0%), POSE 13.8%, ...":
/// the four largest kinds of metrics.json's log_size, the rest as "other".
std::string logSizeLine(const nlohmann::json& log_size);

}  // namespace swarm::report
