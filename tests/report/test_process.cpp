#include "test_process.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "child_process.hpp"

namespace swarm::report::testing {

pid_t startProcess(const std::vector<std::string>& argv, const std::string& stdout_path, const std::string& stderr_path) {
  process::SpawnOptions opt;
  opt.output_path = stdout_path;
  opt.stderr_path = stderr_path;
  try {
    return process::spawn(argv, opt);
  } catch (const std::runtime_error&) {
    return -1;
  }
}

int waitProcess(pid_t pid, double timeout_s) {
  if (pid <= 0) return -1;
  if (const auto e = process::waitFor(pid, timeout_s)) return e->shellCode();
  process::stop(pid, SIGKILL, 0.0);
  return -1;
}

int runProcess(const std::vector<std::string>& argv, const std::string& stdout_path, const std::string& stderr_path,
               double timeout_s) {
  return waitProcess(startProcess(argv, stdout_path, stderr_path), timeout_s);
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readFile(path)); }

TempDir::TempDir(const std::string& tag) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("swarm-report-" + tag + "-" + std::to_string(getpid()) + "-" +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(base);
  path_ = base.string();
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace swarm::report::testing
