#include "gnuplot_runner.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "child_process.hpp"

namespace swarm::report {

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string full = (dir.empty() ? "." : dir) + "/" + program;
    if (access(full.c_str(), X_OK) == 0) return full;
  }
  return "";
}

int usableCpus() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return 1;
}

GnuplotResult runGnuplot(const std::string& gnuplot, const std::string& dir, const std::vector<std::string>& scripts,
                         int jobs) {
  GnuplotResult r;
  if (gnuplot.empty()) return r;
  r.ran = true;
  const std::string log = dir + "/gnuplot.log";
  std::map<pid_t, std::string> running;  // pid -> script
  auto waitOne = [&] {
    const auto done = process::waitAny();
    const auto it = done ? running.find(done->first) : running.end();
    if (it == running.end()) {  // nothing left to wait for: count what is still listed as failed
      for (const auto& [pid, s] : running) r.failed.push_back(s);
      running.clear();
      return;
    }
    if (done->second.signaled || done->second.code != 0) r.failed.push_back(it->second);
    running.erase(it);
  };
  process::SpawnOptions opt;
  opt.output_path = log;
  opt.append_output = true;
  opt.working_dir = dir;
  for (const std::string& s : scripts) {
    while (static_cast<int>(running.size()) >= std::max(1, jobs)) waitOne();
    try {
      running.emplace(process::spawn({gnuplot, s}, opt), s);
    } catch (const std::runtime_error&) {
      r.failed.push_back(s);
    }
  }
  while (!running.empty()) waitOne();
  // Failures in the order the scripts were given, whatever order they ended in.
  std::vector<std::string> ordered;
  for (const std::string& s : scripts)
    if (std::find(r.failed.begin(), r.failed.end(), s) != r.failed.end()) ordered.push_back(s);
  r.failed = ordered;
  return r;
}

}  // namespace swarm::report
