// swarm-timing: is the swarm's 100 Hz loop keeping its deadlines here?
//
// Runs the simulator and N agents in real time through swarm-launch (the
// stock lcm-logger, swarm-sim, one swarm-agent per agent) and reports, per
// agent, the loop period, the wake-up lateness against the absolute
// deadline, the compute time and the deadline misses (each agent's own
// statistics, agent_status_t), its CPU and memory (/proc), the end-to-end
// latency from the simulator publishing a drone's state to receiving the
// command computed from it (sim_status_t, measured by the simulator), and
// whether every published message reached the log. In the same run, on its
// own threads, it measures a bare clock_nanosleep 100 Hz loop (SCHED_OTHER,
// and SCHED_FIFO + mlockall when permitted) and a bare LCM round trip on the
// run's URL, and prints the project's figures as ratios to them.
//
// Reads (from the run's log): SWARM_STATUS_<id>, SWARM_SIM_STATUS, SWARM_TICK
// and every channel's message count. Writes on LCM: TIMING_PING/TIMING_PONG.
// Multicast needs a route: run it inside tests/netns_run.sh (a private
// network namespace), or on a host with `ip route add 224.0.0.0/4 dev lo`.
//
// Exit status: 0 figures produced, 1 usage, 2 the run failed.
#include <CLI/CLI.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "timing_output.hpp"
#include "timing_run.hpp"
#include "guarded_main.hpp"

namespace {

std::string stamp() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

int doMain(int argc, char** argv) {
  swarm::timing::TimingOptions o;
  o.scenario = std::string(SWARM_SCENARIOS_DIR) + "/scale_grid.yaml";
  int agents = 0;
  std::string out_json;
  bool per_agent = false, no_report = false;
  CLI::App app{"swarm-timing: real-time loop timing of the simulator and N agents, beside same-run baselines."};
  app.add_option("--agents", agents, "number of agents (default: the scenario's)");
  app.add_option("--duration", o.duration_s, "flight length [s]")->capture_default_str();
  app.add_option("--out", out_json, "write every figure to this JSON file");
  app.add_flag("--fifo", o.fifo, "SCHED_FIFO: simulator priority 50, agents 40 (when permitted)");
  app.add_flag("--sim-fifo", o.sim_fifo, "SCHED_FIFO 50 for the simulator only (the agents stay SCHED_OTHER)");
  app.add_flag("--mlock", o.mlock, "mlockall in the simulator and every agent (when permitted)");
  app.add_flag("--pin", o.pin, "pin the simulator to the last CPU and the agents to CPU 0");
  app.add_option("--scenario", o.scenario, "scenario YAML")->capture_default_str();
  app.add_option("--run-dir", o.run_dir, "swarm-launch run folder (default runs/timing-<N>-<time>)");
  app.add_option("--bin-dir", o.bin_dir, "where swarm-launch is (default: next to swarm-timing)");
  app.add_option("--warmup", o.warmup_s, "seconds after the first tick left out of the figures")->capture_default_str();
  app.add_flag("--per-agent", per_agent, "print one line per agent too");
  app.add_flag("--no-report", no_report, "skip swarm-report after the run (no messages_dropped)");
  CLI11_PARSE(app, argc, argv);

  if (agents > 0) o.agents = agents;
  o.report = !no_report;
  if (o.bin_dir.empty()) o.bin_dir = swarm::timing::selfDir();
  if (o.run_dir.empty()) o.run_dir = "runs/timing-" + (agents > 0 ? std::to_string(agents) : std::string("default")) + "-" + stamp();
  o.run_dir = std::filesystem::absolute(o.run_dir).string();

  const swarm::timing::TimingResult r = swarm::timing::runTiming(o);
  swarm::timing::printTimingTable(r, per_agent, std::cout);
  if (!out_json.empty()) {
    std::ofstream(out_json) << swarm::timing::timingJson(r).dump(2) << "\n";
    std::cout << "  json: " << out_json << "\n";
  }
  std::cout << "  run:  " << o.run_dir << "\n";
  return r.error.empty() ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-timing", 2, doMain, argc, argv); }
