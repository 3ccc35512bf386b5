#include "supervisor.hpp"

#include <signal.h>
#include <time.h>

#include <cstring>
#include <stdexcept>

#include "child_process.hpp"

namespace swarm::launch {
namespace {

ExitInfo named(const std::string& name, pid_t pid, const process::Exit& e) {
  ExitInfo out;
  out.name = name;
  out.pid = pid;
  out.signaled = e.signaled;
  out.code = e.code;
  return out;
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
  process::SpawnOptions opt;
  opt.output_path = spec.stdout_path;
  opt.append_output = true;
  opt.env = spec.env;
  opt.netns = spec.netns;
  opt.nice = spec.nice;
  pid_t pid;
  try {
    pid = process::spawn(spec.argv, opt);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(spec.name + ": " + e.what());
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
    if (const auto e = process::poll(it->second.pid)) {
      out.push_back(named(it->first, it->second.pid, *e));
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
  const process::Exit e = process::stop(pid, it->second.spec.stop_signal, grace_s);
  children_.erase(it);
  return named(name, pid, e);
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
      if (const auto e = process::poll(it->second.pid)) {
        out.push_back(named(n, it->second.pid, *e));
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
    out.push_back(named(n, it->second.pid, process::stop(it->second.pid, SIGKILL, 0.0)));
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
