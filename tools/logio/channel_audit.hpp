// The run's audit on every channel: what each process says it published
// (its exit report, bridge/publish_report.hpp) against what the log holds.
//
// Per channel: published (summed over the processes' reports), publish
// failures, logged (events in the log), duplicate (a sequence number logged
// again), late (logged after a later message of the same sequence: the
// recorder reordered it), missing = published - (logged - duplicate), and
// unexpected (logged beyond what was published: another program's traffic,
// e.g. injected faults). Sequences: POSE/CMD seq, AFFINE seq per source_id,
// SENSE/TICK tick; STATUS, SIM_STATUS, EVENT and RUN_INFO carry none, so
// their duplicate/late counts are not measured.
//
// A process that left no report (killed, crashed) makes the channels it owns
// unverified: they are listed, never counted as missing or complete. Owners:
// the simulator owns SENSE_*, TICK, EVENT, SIM_STATUS, RUN_INFO; agent i owns
// the other channels with suffix _i and shares SWARM_AFFINE.
//
// Shared by swarm-launch (which writes it into metrics.json) and the tests.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace swarm::logio {

struct ChannelTally {
  int64_t published = 0;
  int64_t publish_failed = 0;
  int64_t logged = 0;
  int64_t duplicate = 0;
  int64_t late = 0;
  bool sequenced = false;  // the channel's messages carry a sequence (duplicate/late measured)
  bool verified = true;    // every process owning it reported
  int64_t missing() const { return verified ? std::max<int64_t>(0, published - (logged - duplicate)) : 0; }
  int64_t unexpected() const { return std::max<int64_t>(0, logged - duplicate - published); }
};

/// A process the launcher started and the report file it was told to write.
struct ExpectedReport {
  std::string process;  // "sim", "agent-3"
  std::string path;
};

struct ChannelAudit {
  std::map<std::string, ChannelTally> channels;
  std::vector<std::string> unreported;     // processes without a report (killed, crashed): "agent-6 (start 1)"
  std::vector<std::string> report_errors;  // unreadable reports: file and reason
  int64_t published = 0, logged = 0, missing = 0, duplicate = 0, late = 0, unexpected = 0;
  // Publishes that failed in the process (e.g. a send refused by a firewall
  // rule): never on the wire, so never in the log; a loss, counted apart.
  int64_t publish_failed = 0;
  int64_t other_messages = 0;  // channels that are not the swarm's (LCM's own "#!..." and foreign)
  int unverified_channels = 0;
  std::string log_damage;  // LogReader::damageReport() ("" for a clean log)
  std::string log_error;   // the log could not be read at all
  bool recorder_still_writing = false;  // set by the caller: the recorder was stopped with a backlog

  /// Every verified channel holds every message published on it, the log is
  /// undamaged, every report could be read and the recorder had caught up.
  bool complete() const {
    return log_error.empty() && missing == 0 && log_damage.empty() && report_errors.empty() && !recorder_still_writing;
  }
  /// "complete", "complete (N channels unverified: ...)" or "incomplete".
  std::string status() const;
  /// One line for the launcher's output, with the worst channels when incomplete.
  std::string summary() const;
  nlohmann::json toJson() const;
};

/// Reads the reports (a missing file: unreported) and the log at `log_path`.
ChannelAudit auditChannels(const std::string& log_path, const std::vector<ExpectedReport>& expected);

/// The audit of a log the recorder may still be writing (every publisher has
/// exited, so its report is final): waits, counting the log's events per
/// channel from their headers as it grows (log_tail.hpp), until every channel
/// holds what was published on it, or the log has not grown for `quiet_s` [s]
/// (what is missing then is lost, not late), or `max_s` [s] have passed (then
/// recorder_still_writing is set); then audits it in full (auditChannels), and
/// when duplicates made the count look complete, repeats the full audit until
/// nothing is missing or the same limits. Waiting for the messages rather than
/// for a quiet file: foreign traffic on the URL keeps a file growing forever.
ChannelAudit auditWhenRecorded(const std::string& log_path, const std::vector<ExpectedReport>& expected,
                               double quiet_s, double max_s);

}  // namespace swarm::logio
