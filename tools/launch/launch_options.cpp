#include "launch_options.hpp"

#include "bridge/lcm_tools.hpp"
#include "bridge/process_cli.hpp"

namespace swarm::launch {

std::string LaunchOptions::hostOf(int id) const {
  if (hosts <= 0) return "";
  return host_prefix + std::to_string((id - 1) % hosts);
}

void addLaunchOptions(CLI::App& app, LaunchOptions& o) {
  o.recorder = bridge::lcm_tools::kLogger;
  app.add_option("scenario", o.scenario, "scenario YAML file")->required();
  bridge::addRunOverrides(app, o.overrides);
  app.add_option("--out", o.out_dir, "run folder (default runs/<name>-<time>)");
  app.add_flag("--render", o.render, "render images after the run (swarm-render)");
  app.add_option("--render-args", o.render_args, "extra arguments for swarm-render, e.g. \"--view chase --video\"");
  app.add_flag("--no-restart", o.no_restart, "do not restart an agent that dies");
  app.add_option("--restart-delay", o.restart_delay_s, "restart a dead agent after this long [s] (default: the scenario's)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_flag("--end-on-agent-death", o.end_on_agent_death, "end the run when an agent dies");
  app.add_flag("--no-report", o.no_report, "skip swarm-report after the run");
  app.add_flag("--no-plots", o.no_plots, "swarm-report without plots (metrics.json and CSV only; for sweeps)");
  app.add_option("--log-scans-every", o.log_scans_every,
                 "lockstep with swarm-record: log the range beams of every N-th tick only (states, message counts and "
                 "the flight unchanged); the scans are ~57% of a log")
      ->check(CLI::PositiveNumber);
  app.add_option("--logger-nice", o.logger_nice,
                 "niceness of lcm-logger (default 5: it yields to the simulator and agents, and catches up in "
                 "batches; negative values need privilege)")
      ->check(CLI::Range(-20, 19));
  app.add_option(
      "--recorder", o.recorder,
      "record with this lcm-logger (absolute path; default in real time: the one of the LCM the build links, " +
          std::string(bridge::lcm_tools::kLogger) +
          "; in lockstep the default is swarm-record in the barrier); it must load that liblcm, or the launch "
          "stops before any process starts")
      ->each([&o](const std::string&) { o.recorder_given = true; });
  app.add_flag("--no-recorder-barrier", o.no_recorder_barrier,
               "lockstep: record with lcm-logger outside the barrier (the simulator does not wait for the log; "
               "for comparison)");
  app.add_flag("--allow-incomplete-log", o.allow_incomplete_log,
               "exit 0 even when the log misses published messages (runs that drop packets on purpose); the run "
               "is still reported incomplete");
  app.add_flag("--quiet", o.quiet, "print only problems and the summary");
  app.add_option("--bin-dir", o.bin_dir, "where swarm-sim, swarm-agent, ... are (default: next to swarm-launch)");
  app.add_option("--sim-arg", o.sim_args, "extra argument for swarm-sim (repeatable)");
  app.add_option("--agent-arg", o.agent_args, "extra argument for every swarm-agent (repeatable)");
  app.add_option("--agent-cmd", o.agent_cmds,
                 "ID=COMMAND: run COMMAND instead of swarm-agent for agent ID, with swarm-agent's arguments "
                 "appended (--id, --scenario, --formation, --lcm-url, --mode, --duration, --publish-report); "
                 "split at whitespace, no shell (repeatable), e.g. 4=\"build/bin/swarm-python "
                 "examples/python_follower.py\"");
  app.add_option("--hosts", o.hosts,
                 "spread the agents over K network namespaces (\"hosts\", made beforehand): agent i runs in "
                 "<host-prefix>((i-1) mod K)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--host-prefix", o.host_prefix, "name prefix of the host namespaces under /run/netns");
  app.add_option("--sim-netns", o.sim_netns, "run the simulator in this network namespace (default: the launcher's)");
  app.add_option("--view", o.view_port,
                 "also serve the run live in the browser: swarm-view on http://127.0.0.1:PORT/ (stops with the run)")
      ->check(CLI::Range(1, 65535));
}

}  // namespace swarm::launch
