// What swarm-launch does with a run once it has flown: swarm-report (and
// swarm-render with --render) as child processes, the log audit folded into
// the report's metrics.json, and the summary printed from it.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "event_log.hpp"
#include "launch_options.hpp"

namespace swarm::launch {

/// Runs swarm-report (and swarm-render) from `bin` on o.out_dir's log; 0, or
/// the failing tool's exit code (130 when stopped by a signal).
int runReport(const LaunchOptions& o, const std::string& bin, EventLog& ev);

/// The run's metrics.json, or nothing when swarm-report left none (or a broken one).
std::optional<nlohmann::json> readMetrics(const std::string& dir);

/// Folds the log audit into metrics.json (written by swarm-report) so every
/// table made from the run sees whether its log was complete.
void foldAuditIntoMetrics(const std::string& dir, const nlohmann::json& audit);

/// Prints the run's headline metrics on stdout.
void printSummary(const std::string& dir);

}  // namespace swarm::launch
