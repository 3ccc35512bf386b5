// Waits for the stock lcm-logger to catch up before it is stopped.
//
// Why: in lockstep the processes publish many times faster than real time
// and the logger (queue raised by lcm_queue_shim.c) falls behind; SIGINT
// stops it at once, dropping what it had not written yet. Measured: a 150 s
// lockstep flight lost its last 1,453 ticks from the log. The logger writes
// as long as it has a backlog, so a log file that has stopped growing means
// the logger has written everything it received.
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

/// Blocks until the file at `path` has not grown for `quiet_s` [s], or for
/// at most `max_s` [s]. Returns whether the file settled (false: timed out).
bool waitForLogToSettle(const std::string& path, double quiet_s, double max_s);

}  // namespace swarm::logio
