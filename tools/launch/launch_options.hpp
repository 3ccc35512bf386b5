// swarm-launch's command line: what a user can ask of one run.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace swarm::launch {

struct LaunchOptions {
  std::string scenario;
  scenario::LoadOptions overrides;  // --agents, --mode, --duration, --lcm-url, --auth-key (bridge/process_cli.hpp)
  std::string out_dir;
  bool render = false;
  std::string render_args;
  bool no_restart = false;
  std::optional<double> restart_delay_s;
  bool end_on_agent_death = false;
  bool no_report = false;
  bool no_plots = false;
  int64_t log_scans_every = 1;
  int logger_nice = 5;
  std::string recorder;
  bool recorder_given = false;      // --recorder: record with that lcm-logger, never in the barrier
  bool no_recorder_barrier = false;
  bool allow_incomplete_log = false;
  bool quiet = false;
  std::string bin_dir;
  std::vector<std::string> sim_args, agent_args;
  std::vector<std::string> agent_cmds;  // ID=COMMAND (agent_command.hpp)
  int hosts = 0;                 // > 0: agents spread over this many network namespaces
  std::string host_prefix = "host-";
  std::string sim_netns;
  std::optional<int> view_port;  // --view PORT: swarm-view on the run's URL

  /// The network namespace agent `id` runs in ("" = the launcher's).
  std::string hostOf(int id) const;
};

/// Declares every option on `app`, bound to `o` (recorder_given is set once parsed).
void addLaunchOptions(CLI::App& app, LaunchOptions& o);

}  // namespace swarm::launch
