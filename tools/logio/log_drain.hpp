// Waits for a recorder to catch up before it is stopped.
//
// Why: in lockstep the processes publish many times faster than real time
// and the logger (queue raised by lcm_queue_shim.c) falls behind; SIGINT
// stops it at once, dropping what it had not written yet. Measured: a 150 s
// lockstep flight lost its last 1,453 ticks from the log. What the log must
// hold is the `done` condition (channel_audit.hpp: every published message);
// a log that stops growing for quiet_s is the fallback (what is missing then
// is lost), never the proof: a loaded machine stalled a logger for longer
// than 0.3 s with half a replay still queued.
#pragma once

#include <functional>
#include <string>

namespace swarm::logio {

enum class LogWait { kDone, kSettled, kTimedOut };

/// Polls every poll_s [s] until `done()` holds (when given), the file at
/// `path` has not grown for quiet_s [s], or max_s [s] have passed, and says
/// which came first.
LogWait waitOnLog(const std::string& path, double quiet_s, double max_s, const std::function<bool()>& done,
                  double poll_s);

}  // namespace swarm::logio
