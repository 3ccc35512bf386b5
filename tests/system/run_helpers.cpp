#include "run_helpers.hpp"

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "child_process.hpp"
#include "log_reader.hpp"

namespace fs = std::filesystem;

namespace swarm::systest {

std::string bin(const std::string& name) { return std::string(SWARM_BIN_DIR) + "/" + name; }
std::string source(const std::string& relative) { return std::string(SWARM_SOURCE_DIR) + "/" + relative; }

std::string freshDir(const std::string& test_name) {
  const std::string dir = std::string(SWARM_TEST_OUT_DIR) + "/" + test_name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

pid_t startLaunch(const std::vector<std::string>& args, const std::string& out_dir, const std::string& log_path) {
  std::vector<std::string> with_out = args;
  with_out.push_back("--out");
  with_out.push_back(out_dir);
  return startBinary("swarm-launch", with_out, log_path);
}

pid_t startBinary(const std::string& binary, const std::vector<std::string>& args, const std::string& log_path) {
  std::vector<std::string> argv{bin(binary)};
  argv.insert(argv.end(), args.begin(), args.end());
  process::SpawnOptions opt;
  opt.output_path = log_path;
  return process::spawn(argv, opt);
}

int waitChild(pid_t pid, double timeout_s) {
  if (const auto e = process::waitFor(pid, timeout_s)) return e->shellCode();
  process::stop(pid, SIGKILL, 0.0);
  return -1;
}

RunResult runLaunch(const std::vector<std::string>& args, const std::string& out_dir, double timeout_s) {
  RunResult r;
  r.out_dir = out_dir;
  const std::string log = out_dir + ".launch.txt";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = startLaunch(args, out_dir, log);
  r.exit_code = waitChild(pid, timeout_s);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  nlohmann::json j;
  in >> j;
  return j;
}

std::map<std::string, int64_t> channelCounts(const std::string& log_path) {
  std::map<std::string, int64_t> out;
  logio::LogReader reader(log_path);
  logio::LogEvent ev;
  while (reader.next(ev)) ++out[ev.channel];
  return out;
}

std::map<std::string, std::vector<std::vector<uint8_t>>> channelPayloads(const std::string& log_path) {
  std::map<std::string, std::vector<std::vector<uint8_t>>> out;
  logio::LogReader reader(log_path);
  logio::LogEvent ev;
  while (reader.next(ev)) out[ev.channel].push_back(ev.data);
  return out;
}

std::vector<pid_t> processesMatching(const std::string& needle) {
  std::vector<pid_t> out;
  const pid_t self = getpid();
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == self) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    // Zombies have an empty command line and are not "running".
    if (!cmd.empty() && cmd.find(needle) != std::string::npos) out.push_back(pid);
  }
  return out;
}

bool waitNoProcesses(const std::string& needle, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (processesMatching(needle).empty()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return processesMatching(needle).empty();
}

std::map<std::string, pid_t> launcherProcesses(const std::string& out_dir) {
  std::map<std::string, pid_t> out;
  try {
    const nlohmann::json j = readJson(out_dir + "/processes.json");
    for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = it.value().get<pid_t>();
  } catch (...) {
  }
  return out;
}

pid_t waitForProcess(const std::string& out_dir, const std::string& name, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    const auto p = launcherProcesses(out_dir);
    auto it = p.find(name);
    if (it != p.end()) return it->second;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace swarm::systest
