// The command-line options swarm-launch, swarm-sim, swarm-agent and
// swarm-record share: which scenario, what a run overrides of it, the
// real-time settings. One place, so the launcher's common arguments mean the
// same to every process.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "bridge/runtime.hpp"
#include "scenario/scenario.hpp"

namespace swarm::bridge {

struct ScenarioArgs {
  std::string path;                // --scenario
  scenario::LoadOptions overrides; // --agents, --mode, --duration, --lcm-url, --formation, --auth-key
};

/// What a run may override of its scenario, for the launcher and every
/// process alike: --agents, --mode, --duration, --lcm-url, --auth-key.
inline void addRunOverrides(CLI::App& app, scenario::LoadOptions& o) {
  app.add_option("--agents", o.agents, "number of agents (scenarios with a scale: section)");
  app.add_option("--mode", o.mode, "lockstep or realtime (default: the scenario's)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--duration", o.duration_s, "run length [s of simulated time]");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL of the run (default: the scenario's)");
  app.add_option("--auth-key", o.auth_key_file,
                 "sign and check poses, commands and affine parameters with this shared key file "
                 "(HMAC-SHA256, replay-protected; for runs across a LAN; default: the scenario's "
                 "security.auth_key_file)");
}

inline void addScenarioOptions(CLI::App& app, ScenarioArgs& a) {
  app.add_option("--scenario", a.path, "scenario YAML file")->required();
  addRunOverrides(app, a.overrides);
  app.add_option("--formation", a.overrides.formation_path,
                 "formation file (with its stress) to use instead of the scenario's");
}

/// --publish-report FILE: the process's account of what it published (publish_report.hpp).
inline void addPublishReportOption(CLI::App& app, std::string& path) {
  app.add_option("--publish-report", path,
                 "at exit (also on SIGINT/SIGTERM), write what this process published per channel to this JSON file "
                 "(the launcher audits the log with it)");
}

/// --fifo, --fifo-priority, --mlock, --cpu.
inline void addRealtimeOptions(CLI::App& app, RealtimeOptions& rt, const std::string& priority_help) {
  app.add_flag("--fifo", rt.fifo, "SCHED_FIFO when permitted");
  app.add_option("--fifo-priority", rt.fifo_priority, priority_help);
  app.add_flag("--mlock", rt.lock_memory, "mlockall when permitted");
  app.add_option("--cpu", rt.cpu, "pin to this CPU");
}

}  // namespace swarm::bridge
