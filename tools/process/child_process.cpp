#include "child_process.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace swarm::process {
namespace {

// What the child reports through the close-on-exec pipe when it fails before
// or at exec: which step, and errno.
enum class Step : int { kExec = 1, kNetns, kOutput, kWorkingDir };

struct Failure {
  Step step;
  int err;
};

Exit decode(int status) {
  Exit e;
  if (WIFSIGNALED(status)) {
    e.signaled = true;
    e.code = WTERMSIG(status);
  } else {
    e.code = WEXITSTATUS(status);
  }
  return e;
}

[[noreturn]] void fail(int report_fd, Step step) {
  const Failure f{step, errno};
  if (write(report_fd, &f, sizeof f) < 0) {
  }
  _exit(127);
}

bool redirect(const std::string& path, int flags, std::initializer_list<int> targets) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | flags, 0644);
  if (fd < 0) return false;
  for (int t : targets) dup2(fd, t);  // dup2 clears close-on-exec on the copy
  close(fd);
  return true;
}

// The child's environment, built in the parent: after fork only
// async-signal-safe calls are allowed (the parent may have threads holding
// the allocator's lock), so the child does not call setenv.
std::vector<std::string> childEnvironment(const SpawnOptions& opt) {
  std::vector<std::string> out;
  const auto replaced = [&](const std::string& entry) {
    const std::string key = entry.substr(0, entry.find('='));
    for (const auto& k : opt.unset_env)
      if (k == key) return true;
    for (const auto& kv : opt.env)
      if (kv.first == key) return true;
    return false;
  };
  for (char** e = environ; *e; ++e)
    if (!replaced(*e)) out.emplace_back(*e);
  for (const auto& [key, value] : opt.env) out.push_back(key + "=" + value);
  return out;
}

// Runs in the child between fork and exec: only async-signal-safe calls, on
// data the parent prepared.
[[noreturn]] void becomeChild(const std::vector<char*>& args, char* const* envp, const char* netns_path,
                              const SpawnOptions& opt, pid_t parent, int report_fd, int capture_fd) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGCHLD}) signal(s, SIG_DFL);
  // Priority changes need privilege; without it the child runs normally.
  if (opt.nice != 0) (void)setpriority(PRIO_PROCESS, 0, opt.nice);
  if (netns_path) {
    // Enter the "host" before exec: the program's sockets live in it.
    const int fd = open(netns_path, O_RDONLY | O_CLOEXEC);
    if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) fail(report_fd, Step::kNetns);
    close(fd);
  }
  if (capture_fd >= 0) {
    dup2(capture_fd, STDOUT_FILENO);
    dup2(capture_fd, STDERR_FILENO);
  } else {
    if (!opt.output_path.empty() &&
        !redirect(opt.output_path, opt.append_output ? O_APPEND : O_TRUNC, {STDOUT_FILENO, STDERR_FILENO}))
      fail(report_fd, Step::kOutput);
    if (!opt.stderr_path.empty() && !redirect(opt.stderr_path, O_TRUNC, {STDERR_FILENO})) fail(report_fd, Step::kOutput);
  }
  if (!opt.working_dir.empty() && chdir(opt.working_dir.c_str()) != 0) fail(report_fd, Step::kWorkingDir);
  execvpe(args[0], args.data(), envp);
  fail(report_fd, Step::kExec);
}

pid_t spawnWith(const std::vector<std::string>& argv, const SpawnOptions& opt, int capture_fd) {
  if (argv.empty() || argv[0].empty()) throw std::runtime_error("cannot start a process: empty command");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::vector<std::string> env = childEnvironment(opt);
  std::vector<char*> envp;
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const std::string netns_path = "/run/netns/" + opt.netns;
  // A pipe with close-on-exec tells the parent whether exec succeeded.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    close(report[0]);
    close(report[1]);
    throw std::runtime_error("cannot start " + argv[0] + ": fork: " + strerror(err));
  }
  if (pid == 0) becomeChild(args, envp.data(), opt.netns.empty() ? nullptr : netns_path.c_str(), opt, parent, report[1], capture_fd);
  close(report[1]);
  Failure f{};
  ssize_t n;
  do n = read(report[0], &f, sizeof f);
  while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n != static_cast<ssize_t>(sizeof f)) return pid;  // exec succeeded: the pipe closed empty
  waitpid(pid, nullptr, 0);
  const std::string why = strerror(f.err);
  switch (f.step) {
    case Step::kNetns:
      throw std::runtime_error("cannot start " + argv[0] + " in network namespace " + opt.netns + " (/run/netns/" +
                               opt.netns + "): " + why);
    case Step::kOutput:
      throw std::runtime_error("cannot start " + argv[0] + ": cannot open its output file " +
                               (opt.stderr_path.empty() ? opt.output_path : opt.output_path + " / " + opt.stderr_path) +
                               ": " + why);
    case Step::kWorkingDir:
      throw std::runtime_error("cannot start " + argv[0] + " in " + opt.working_dir + ": " + why);
    case Step::kExec:
      break;
  }
  throw std::runtime_error("cannot start " + argv[0] + ": " + why);
}

void sleepMs(int ms) {
  timespec ts{ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&ts, nullptr);
}

}  // namespace

std::string Exit::describe() const {
  if (signaled) return "killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
  return "exited with code " + std::to_string(code);
}

pid_t spawn(const std::vector<std::string>& argv, const SpawnOptions& opt) { return spawnWith(argv, opt, -1); }

std::optional<Exit> poll(pid_t pid) {
  int status = 0;
  pid_t r;
  do r = waitpid(pid, &status, WNOHANG);
  while (r < 0 && errno == EINTR);
  if (r == pid) return decode(status);
  return std::nullopt;
}

Exit wait(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return decode(status);
}

std::optional<Exit> waitFor(pid_t pid, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    if (auto e = poll(pid)) return e;
    if (std::chrono::steady_clock::now() >= end) return std::nullopt;
    sleepMs(10);
  }
}

std::optional<std::pair<pid_t, Exit>> waitAny() {
  int status = 0;
  pid_t r;
  do r = waitpid(-1, &status, 0);
  while (r < 0 && errno == EINTR);  // a stop signal must not orphan a child
  if (r < 0) return std::nullopt;
  return std::make_pair(r, decode(status));
}

Exit stop(pid_t pid, int signal, double grace_s) {
  kill(pid, signal);
  if (auto e = waitFor(pid, grace_s)) return *e;
  kill(pid, SIGKILL);
  return wait(pid);
}

std::optional<Exit> run(const std::vector<std::string>& argv, const SpawnOptions& opt, double timeout_s) {
  const pid_t pid = spawn(argv, opt);
  if (auto e = waitFor(pid, timeout_s)) return e;
  stop(pid, SIGKILL, 0.0);
  return std::nullopt;
}

std::string runCapturing(const std::vector<std::string>& argv, const SpawnOptions& opt, Exit* exit) {
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  pid_t pid;
  try {
    pid = spawnWith(argv, opt, out[1]);
  } catch (...) {
    close(out[0]);
    close(out[1]);
    throw;
  }
  close(out[1]);
  std::string text;
  std::array<char, 4096> buf;
  for (ssize_t n; (n = read(out[0], buf.data(), buf.size())) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    text.append(buf.data(), static_cast<size_t>(n));
  }
  close(out[0]);
  const Exit e = wait(pid);
  if (exit) *exit = e;
  return text;
}

}  // namespace swarm::process
