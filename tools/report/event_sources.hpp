// Where raw events come from: a log file (read with the damage-tolerant
// LogReader) or live LCM traffic (through the project's Bus). Both hand every
// event to the same logio::RunTimeline, so a log and its lcm-logplayer replay give
// the same metrics.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "metrics_json.hpp"
#include "run_timeline.hpp"

namespace swarm::report {

/// Reads every readable event of `path` into `timeline`. Throws std::runtime_error
/// naming the file when it cannot be opened or is not a regular file.
/// Returns what the reader saw, including damage (truncated tail, corrupt regions).
LogDamage readLogFile(const std::string& path, logio::RunTimeline& timeline);

struct ListenOptions {
  std::string url;                 // LCM URL
  double until_idle_s = 2.0;       // [s] stop after this long without any message (once one arrived)
  double first_message_s = 60.0;   // [s] give up when nothing arrives at all for this long
};

struct ListenResult {
  int64_t messages = 0;            // raw messages received (any channel)
  bool stopped_by_signal = false;
  bool idle_timeout = false;       // ended because traffic stopped
  bool nothing_heard = false;      // ended because no message ever arrived
};

/// Subscribes to every channel on `options.url` and feeds `ingest` until the
/// bus goes idle, nothing arrives, or SIGINT/SIGTERM (installs the stop handlers).
/// `ready` is called once subscribed (swarm-report prints its "listening" line there).
/// Throws std::runtime_error when LCM cannot start on the URL.
ListenResult listenLive(const ListenOptions& options, logio::RunTimeline& timeline, const std::function<void()>& ready);

}  // namespace swarm::report
