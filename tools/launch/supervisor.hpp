// Starts, watches and stops the run's child processes (lcm-logger, the
// simulator, the agents). Every child gets PR_SET_PDEATHSIG so that even a
// launcher killed with SIGKILL leaves no orphan behind; stopping sends
// SIGTERM (SIGINT to lcm-logger, which flushes on it), waits, then SIGKILLs.
#pragma once

#include <sys/types.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarm::launch {

struct ChildSpec {
  std::string name;               // "sim", "agent-4", "logger"
  std::vector<std::string> argv;  // argv[0] is the program path
  std::string stdout_path;        // "" inherits; otherwise appended to this file
  int stop_signal = 15;           // SIGTERM; lcm-logger wants SIGINT (2)
  int nice = 0;                   // scheduling niceness change (negative: more CPU; needs privilege)
  std::vector<std::pair<std::string, std::string>> env;  // set in the child before exec
  std::string netns;              // "" inherits; else the child enters /run/netns/<netns> before exec
                                  // (one "host" of a multi-host run; needs CAP_SYS_ADMIN)
};

struct ExitInfo {
  std::string name;
  pid_t pid = -1;
  bool signaled = false;
  int code = 0;  // exit code, or signal number when signaled
  std::string describe() const;
};

class Supervisor {
 public:
  ~Supervisor();
  /// Forks and execs; throws std::runtime_error when the program cannot start
  /// (or its network namespace cannot be entered).
  pid_t start(const ChildSpec& spec);
  bool running(const std::string& name) const;
  std::optional<pid_t> pidOf(const std::string& name) const;
  /// Reaps children that exited, without blocking.
  std::vector<ExitInfo> reap();
  /// Sends the child's stop signal, waits up to `grace_s`, then SIGKILL.
  /// Returns the exit info (nullopt if it was not running).
  std::optional<ExitInfo> stop(const std::string& name, double grace_s);
  /// Stops every child (agents first, the simulator, the logger last).
  std::vector<ExitInfo> stopAll(double grace_s, const std::vector<std::string>& last = {});
  /// Stops every child except `keep` (SIGTERM, then SIGKILL after grace_s).
  std::vector<ExitInfo> stopAllBut(double grace_s, const std::vector<std::string>& keep);
  std::vector<std::string> names() const;
  std::map<std::string, pid_t> pids() const;

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid;
  };
  std::map<std::string, Child> children_;
};

}  // namespace swarm::launch
