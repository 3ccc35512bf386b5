#include "launch_run.hpp"

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "bridge/runtime.hpp"
#include "child_process.hpp"

namespace fs = std::filesystem;

namespace swarm::timing {
namespace {

std::map<std::string, pid_t> readProcesses(const std::string& path) {
  std::map<std::string, pid_t> out;
  std::ifstream in(path);
  if (!in) return out;
  try {
    nlohmann::json j;
    in >> j;
    for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = it.value().get<pid_t>();
  } catch (const std::exception&) {
    // Written with a rename, so a read sees a whole file; anything else is not ours.
  }
  return out;
}

}  // namespace

std::string selfDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

LaunchResult runLaunch(const LaunchOptions& opt, double timeout_s) {
  LaunchResult r;
  fs::create_directories(opt.out_dir);
  std::vector<std::string> argv{opt.bin_dir + "/swarm-launch", opt.scenario, "--mode", opt.mode, "--duration",
                                std::to_string(opt.duration_s), "--out", opt.out_dir, "--quiet", "--no-restart"};
  if (opt.agents) {
    argv.push_back("--agents");
    argv.push_back(std::to_string(*opt.agents));
  }
  if (!opt.report) argv.push_back("--no-report");
  for (const auto& a : opt.sim_args) argv.push_back("--sim-arg=" + a);
  for (const auto& a : opt.agent_args) argv.push_back("--agent-arg=" + a);
  r.launcher_output = opt.out_dir + ".launch.txt";
  r.udp_before = readUdpCounters();
  const auto t0 = std::chrono::steady_clock::now();
  process::SpawnOptions spawn_opt;
  spawn_opt.output_path = r.launcher_output;
  pid_t launcher;
  try {
    launcher = process::spawn(argv, spawn_opt);
  } catch (const std::runtime_error& e) {
    std::ofstream(r.launcher_output) << e.what() << "\n";
    return r;
  }

  const std::string processes = opt.out_dir + "/processes.json";
  auto next = std::chrono::steady_clock::now();
  constexpr double kDetailPeriodS = 2.0;
  double next_detail_s = kDetailPeriodS;
  while (true) {
    if (const auto e = process::poll(launcher)) {
      r.exit_code = e->shellCode();
      break;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed > timeout_s) {
      // The launcher stops its own children on SIGTERM; give it the time it needs.
      process::stop(launcher, SIGTERM, 30.0);
      r.exit_code = -2;
      break;
    }
    // processes.json exists from the moment every process is started until
    // the launcher stops them.
    for (const auto& [name, pid] : readProcesses(processes)) {
      ProcessTrace& t = r.processes[name];
      if (t.pid != pid) {  // new (or restarted) process
        t = ProcessTrace{name, pid, {}, {}};
      }
      ProcSample s = sampleProc(pid, false);
      if (!s.alive) continue;
      t.samples.push_back(s);
    }
    // A detailed sample (threads, Pss) every few seconds, the latest kept:
    // how long start-up takes is not known here, so the one kept is the last
    // taken while the process was alive, near the end of the flight.
    if (elapsed >= next_detail_s) {
      for (auto& [name, t] : r.processes) {
        ProcSample d = sampleProc(t.pid, true);
        if (d.alive) t.detail = d;
      }
      next_detail_s = elapsed + kDetailPeriodS;
    }
    next += std::chrono::microseconds(static_cast<int64_t>(opt.sample_period_s * 1e6));
    std::this_thread::sleep_until(next);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.udp_after = readUdpCounters();
  return r;
}

std::optional<WindowUse> useIn(const ProcessTrace& t, int64_t from_wall_us, int64_t to_wall_us) {
  const ProcSample* first = nullptr;
  const ProcSample* last = nullptr;
  WindowUse u;
  for (const ProcSample& s : t.samples) {
    if (s.wall_us < from_wall_us || s.wall_us > to_wall_us) continue;
    if (!first) first = &s;
    last = &s;
    u.vm_rss_kb = std::max(u.vm_rss_kb, s.vm_rss_kb);
    u.rss_anon_kb = std::max(u.rss_anon_kb, s.rss_anon_kb);
  }
  if (!first || first == last || last->wall_us <= first->wall_us) return std::nullopt;
  const double span_s = (last->wall_us - first->wall_us) * 1e-6;
  u.cpu_cores = (last->cpu_s - first->cpu_s) / span_s;
  u.wakeups_per_s = static_cast<double>(last->voluntary_switches - first->voluntary_switches) / span_s;
  u.pss_kb = t.detail.pss_kb;
  return u;
}

}  // namespace swarm::timing
