#include "supervisor.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarm::launch {
namespace {

ExitInfo decode(const std::string& name, pid_t pid, int status) {
  ExitInfo e;
  e.name = name;
  e.pid = pid;
  if (WIFSIGNALED(status)) {
    e.signaled = true;
    e.code = WTERMSIG(status);
  } else {
    e.code = WEXITSTATUS(status);
  }
  return e;
}

void sleepMs(int ms) {
  timespec ts{ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&ts, nullptr);
}

}  // namespace

std::string ExitInfo::describe() const {
  if (signaled) return name + " (pid " + std::to_string(pid) + ") killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
  return name + " (pid " + std::to_string(pid) + ") exited with code " + std::to_string(code);
}

Supervisor::~Supervisor() { stopAll(1.0); }

pid_t Supervisor::start(const ChildSpec& spec) {
  if (spec.argv.empty()) throw std::runtime_error("empty command for " + spec.name);
  // A pipe with close-on-exec tells the parent whether exec succeeded.
  int pipefd[2];
  if (pipe2(pipefd, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork: " + std::string(strerror(errno)));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    // Priority changes need privilege; without it the child runs normally.
    if (spec.nice != 0) (void)setpriority(PRIO_PROCESS, 0, spec.nice);
    for (const auto& [key, value] : spec.env) setenv(key.c_str(), value.c_str(), 1);
    if (getppid() != parent) _exit(127);  // parent died between fork and prctl
    // The child must not inherit the launcher's signal mask or ignored signals.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    if (!spec.netns.empty()) {
      // Enter the "host" before exec: the program's sockets live in it.
      const std::string path = "/run/netns/" + spec.netns;
      const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
        const int err = -errno;  // negative: the namespace, not the program, failed
        if (write(pipefd[1], &err, sizeof err) < 0) {
        }
        _exit(127);
      }
      close(fd);
    }
    if (!spec.stdout_path.empty()) {
      const int fd = open(spec.stdout_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
      }
    }
    std::vector<char*> args;
    for (const auto& a : spec.argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    const int err = errno;
    if (write(pipefd[1], &err, sizeof err) < 0) {
    }
    _exit(127);
  }
  close(pipefd[1]);
  int err = 0;
  const ssize_t n = read(pipefd[0], &err, sizeof err);
  close(pipefd[0]);
  if (n == static_cast<ssize_t>(sizeof err)) {
    waitpid(pid, nullptr, 0);
    if (err < 0)
      throw std::runtime_error("cannot start " + spec.name + " in network namespace " + spec.netns + " (/run/netns/" +
                               spec.netns + "): " + strerror(-err));
    throw std::runtime_error("cannot start " + spec.name + " (" + spec.argv[0] + "): " + strerror(err));
  }
  children_[spec.name] = Child{spec, pid};
  return pid;
}

bool Supervisor::running(const std::string& name) const { return children_.count(name) > 0; }

std::optional<pid_t> Supervisor::pidOf(const std::string& name) const {
  auto it = children_.find(name);
  if (it == children_.end()) return std::nullopt;
  return it->second.pid;
}

std::vector<ExitInfo> Supervisor::reap() {
  std::vector<ExitInfo> out;
  for (auto it = children_.begin(); it != children_.end();) {
    int status = 0;
    const pid_t r = waitpid(it->second.pid, &status, WNOHANG);
    if (r == it->second.pid) {
      out.push_back(decode(it->first, r, status));
      it = children_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

std::optional<ExitInfo> Supervisor::stop(const std::string& name, double grace_s) {
  auto it = children_.find(name);
  if (it == children_.end()) return std::nullopt;
  const pid_t pid = it->second.pid;
  kill(pid, it->second.spec.stop_signal);
  const int steps = static_cast<int>(grace_s * 100);
  int status = 0;
  for (int i = 0; i <= steps; ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      children_.erase(it);
      return decode(name, pid, status);
    }
    sleepMs(10);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  children_.erase(it);
  return decode(name, pid, status);
}

std::vector<ExitInfo> Supervisor::stopAll(double grace_s, const std::vector<std::string>& last) {
  std::vector<ExitInfo> out = stopAllBut(grace_s, last);
  for (const auto& n : last)
    if (auto e = stop(n, grace_s)) out.push_back(*e);
  return out;
}

std::vector<ExitInfo> Supervisor::stopAllBut(double grace_s, const std::vector<std::string>& keep) {
  std::vector<ExitInfo> out;
  // Signal every child that is not kept, then wait for them together.
  std::vector<std::string> first;
  for (const auto& kv : children_) {
    bool kept = false;
    for (const auto& l : keep) kept |= (l == kv.first);
    if (!kept) first.push_back(kv.first);
  }
  for (const auto& n : first) kill(children_[n].pid, children_[n].spec.stop_signal);
  const int steps = static_cast<int>(grace_s * 100);
  for (int i = 0; i <= steps; ++i) {
    bool any = false;
    for (const auto& n : first) {
      auto it = children_.find(n);
      if (it == children_.end()) continue;
      int status = 0;
      if (waitpid(it->second.pid, &status, WNOHANG) == it->second.pid) {
        out.push_back(decode(n, it->second.pid, status));
        children_.erase(it);
      } else {
        any = true;
      }
    }
    if (!any) break;
    sleepMs(10);
  }
  for (const auto& n : first) {
    auto it = children_.find(n);
    if (it == children_.end()) continue;
    kill(it->second.pid, SIGKILL);
    int status = 0;
    waitpid(it->second.pid, &status, 0);
    out.push_back(decode(n, it->second.pid, status));
    children_.erase(it);
  }
  return out;
}

std::vector<std::string> Supervisor::names() const {
  std::vector<std::string> out;
  for (const auto& kv : children_) out.push_back(kv.first);
  return out;
}

std::map<std::string, pid_t> Supervisor::pids() const {
  std::map<std::string, pid_t> out;
  for (const auto& kv : children_) out[kv.first] = kv.second.pid;
  return out;
}

}  // namespace swarm::launch
