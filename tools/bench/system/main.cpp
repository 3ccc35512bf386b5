// swarm-bench-system: how many drones, how fast? The scale sweep.
//
// For each N (default 5, 25, 50, 100) it flies config/scenarios/scale_grid.yaml
// --agents N in real time with range sensing on (swarm-launch: the stock
// lcm-logger, swarm-sim, N swarm-agent processes) and reports the real-time
// factor, the deadline-miss rate, per-agent CPU, memory, receive rate and
// wake-ups, the simulator's tick cost, CPU and memory, and the end-to-end
// latency; then flies the same N in lockstep for the simulated seconds per
// wall second. Prints one table; --json writes every figure.
//
// LCM multicast needs a route: run it inside tests/netns_run.sh (as
// tools/swarm-bench does), or on a host with `ip route add 224.0.0.0/4 dev lo`.
// Exit status: 0 every real-time point gave figures, 1 usage, 2 otherwise.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "launch_run.hpp"
#include "sweep.hpp"
#include "sweep_table.hpp"
#include "guarded_main.hpp"

namespace {

int doMain(int argc, char** argv) {
  swarm::bench::SweepOptions o;
  o.scenario = std::string(SWARM_SCENARIOS_DIR) + "/scale_grid.yaml";
  o.run_root = "runs/bench-system";
  std::string json_path;
  CLI::App app{"swarm-bench-system: scale sweep of N agent processes, real time and lockstep."};
  app.add_option("--agents", o.agents, "agent counts to sweep")->delimiter(',')->capture_default_str();
  app.add_option("--duration", o.duration_s, "real-time flight per point [s]")->capture_default_str();
  app.add_option("--lockstep-duration", o.lockstep_duration_s, "simulated seconds per lockstep point (0: none)")
      ->capture_default_str();
  app.add_option("--scenario", o.scenario, "scenario that --agents resizes")->capture_default_str();
  app.add_option("--run-root", o.run_root, "folder for the runs")->capture_default_str();
  app.add_option("--bin-dir", o.bin_dir, "where swarm-launch is (default: next to this program)");
  app.add_flag("--sim-fifo", o.sim_fifo, "real time: SCHED_FIFO 50 for the simulator (agents stay SCHED_OTHER)");
  app.add_option("--json", json_path, "write every figure to this file");
  CLI11_PARSE(app, argc, argv);
  if (o.bin_dir.empty()) o.bin_dir = swarm::timing::selfDir();
  o.run_root = std::filesystem::absolute(o.run_root).string();

  std::vector<swarm::bench::SweepPoint> points;
  nlohmann::json j = nlohmann::json::array();
  bool ok = true;
  for (int n : o.agents) {
    std::cerr << "swarm-bench-system: N = " << n << " (real time " << o.duration_s << " s";
    if (o.lockstep_duration_s > 0) std::cerr << ", lockstep " << o.lockstep_duration_s << " s";
    std::cerr << ")\n";
    points.push_back(swarm::bench::runPoint(o, n));
    ok &= points.back().error.empty();
    j.push_back(swarm::bench::pointJson(points.back()));
  }
  swarm::bench::printSweepTable(points, std::cout);
  if (!json_path.empty()) std::ofstream(json_path) << nlohmann::json{{"schema", "swarm-bench-system/1"}, {"points", j}}.dump(2) << "\n";
  return ok ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-bench-system", 2, doMain, argc, argv); }
