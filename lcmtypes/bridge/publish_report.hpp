// A process's account of what it published, written when it exits (also when
// stopped by SIGINT/SIGTERM), so the launcher can audit the run's log on
// every channel (tools/logio/channel_audit.hpp). A file, not a message: the
// count must not depend on the log it is checked against.
//
// Format (JSON): {"process": "agent-3", "pid": 1234,
//   "channels": {"SWARM_POSE_3": {"sent": 1500, "failed": 0}, ...},
//   "kernel_dropped": 0}   (receive buffer overflows; only with the direct receive path)
// Every publish goes through the Bus, so the counts are exact whenever the
// file exists; a process that was killed or crashed leaves none.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "bridge/bus.hpp"

namespace swarm::bridge {

struct PublishReport {
  struct Channel {
    int64_t sent = 0, failed = 0;
  };
  std::string process;
  int64_t pid = 0;
  std::map<std::string, Channel> channels;
  int64_t kernel_dropped = 0;  // 0 also when the process did not use the direct receive path
};

/// Writes the report of `bus` to `path` (atomically: a temporary file, then
/// rename, so a reader never sees half a report). Does nothing for an empty
/// path. Returns false (and says why on stderr) when the file cannot be written.
bool writePublishReport(const std::string& path, const std::string& process, const Bus& bus);

/// Reads a report that writePublishReport wrote; throws std::runtime_error
/// naming the file and what is wrong with it.
PublishReport readPublishReport(const std::string& path);

}  // namespace swarm::bridge
