// Starting, waiting for and stopping child processes: the one place the
// tools and the tests fork and exec (swarm-launch's supervisor, swarm-replay,
// swarm-faults, swarm-timing, the report's gnuplot jobs, the test helpers).
//
// Every child dies with its parent (PR_SET_PDEATHSIG SIGKILL), so a tool or
// test killed mid-run leaves no orphan behind, and starts with the default
// signal dispositions and an empty signal mask whatever its parent had.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarm::process {

struct SpawnOptions {
  std::string output_path;      // "": inherit stdout and stderr; else both go to this file
  bool append_output = false;   // append to output_path instead of truncating it
  std::string stderr_path;      // "": stderr goes with stdout; else to this file (truncated)
  std::string working_dir;      // "": the parent's
  std::vector<std::pair<std::string, std::string>> env;  // set in the child before exec
  std::vector<std::string> unset_env;                     // removed in the child before exec
  std::string netns;            // "": the parent's; else /run/netns/<netns> is entered before exec (CAP_SYS_ADMIN)
  int nice = 0;                 // niceness change; negative needs privilege and is skipped without it
};

/// How a child ended.
struct Exit {
  bool signaled = false;
  int code = 0;  // exit code, or the signal number when signaled
  /// As a shell reports it: the exit code, or 128 + the signal.
  int shellCode() const { return signaled ? 128 + code : code; }
  /// "exited with code 3" / "killed by signal 9 (Killed)".
  std::string describe() const;
};

/// Forks and execs argv (argv[0] is searched on PATH when it has no '/').
/// Throws std::runtime_error naming the program when it cannot start (fork
/// fails, exec fails, the output file or the network namespace cannot be opened).
pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& opt = {});

/// The child's exit if it has exited (reaped), nullopt while it runs.
std::optional<Exit> poll(pid_t pid);

/// Blocks until the child exits (retrying after signals).
Exit wait(pid_t pid);

/// Waits up to timeout_s for the child; nullopt if it still runs.
std::optional<Exit> waitFor(pid_t pid, double timeout_s);

/// Blocks until any child of this process exits (retrying after signals);
/// nullopt when there is no child left.
std::optional<std::pair<pid_t, Exit>> waitAny();

/// Sends `signal`, waits up to grace_s, then SIGKILLs; returns how it ended.
Exit stop(pid_t pid, int signal, double grace_s);

/// Spawns argv and waits up to timeout_s; a child still running then is
/// killed (SIGKILL) and nullopt returned.
std::optional<Exit> run(const std::vector<std::string>& argv, const SpawnOptions& opt, double timeout_s);

/// Spawns argv with stdout and stderr on a pipe and returns what it wrote,
/// once it has exited (opt.output_path and opt.stderr_path are ignored).
std::string runCapturing(const std::vector<std::string>& argv, const SpawnOptions& opt = {}, Exit* exit = nullptr);

}  // namespace swarm::process
