#include "gnuplot_runner.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <map>
#include <cstdlib>
#include <sstream>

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
    int status = 0;
    pid_t waited = -1;
    do waited = waitpid(-1, &status, 0);
    while (waited < 0 && errno == EINTR);  // a stop signal must not orphan a plot
    const auto it = running.find(waited);
    if (it == running.end()) {  // nothing left to wait for: count what is still listed as failed
      for (const auto& [pid, s] : running) r.failed.push_back(s);
      running.clear();
      return;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) r.failed.push_back(it->second);
    running.erase(it);
  };
  for (const std::string& s : scripts) {
    while (static_cast<int>(running.size()) >= std::max(1, jobs)) waitOne();
    const pid_t pid = fork();
    if (pid == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
      }
      if (chdir(dir.c_str()) != 0) _exit(127);
      execl(gnuplot.c_str(), "gnuplot", s.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    if (pid < 0)
      r.failed.push_back(s);
    else
      running.emplace(pid, s);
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
