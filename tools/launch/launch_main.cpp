// swarm-launch: runs one scenario end to end.
//
// Validates the scenario (and the formation, world and airframe it names)
// and the recorder (the lcm-logger of the LCM the project was built against,
// resolved at configure time, never from PATH: recorder_check.hpp) before
// anything starts, then starts that lcm-logger (DIR/swarm.lcmlog),
// the simulator and one process per agent; waits for the simulator to end the
// run; reports and (by default) restarts an agent that dies; stops everything
// cleanly on completion, Ctrl-C or SIGTERM (no orphans: every child dies with
// the launcher, see supervisor.hpp); audits the log on every channel against
// what each process reports having published at its exit (DIR/published/
// *.json -> DIR/log_audit.json, folded into DIR/metrics.json as "log_audit");
// then writes DIR/metrics.json, CSV series and plots (swarm-report) and, with
// --render, images (swarm-render). At the end it prints the whole command's
// real-time factor (simulated seconds / wall seconds from its start until the
// report is done) beside the simulator's own, and the wall time of each phase
// (launch_timing.hpp; also DIR/launch_timing.json).
//
// Keeping the log small: --log-scans-every N (lockstep, swarm-record) writes
// the range beams of every N-th tick only; --no-plots makes no gnuplot figures.
//
// Multi-host runs: --hosts K places agent i in the network namespace
// <host-prefix>((i-1) mod K) (made beforehand, e.g. tools/netfault/netns.sh lan),
// --sim-netns puts the simulator in one; the logger stays with the launcher.
//
// --view PORT also runs swarm-view on the run's URL (http://127.0.0.1:PORT/),
// a passive subscriber outside the lockstep barrier, at lower priority; if
// it exits the run goes on (a warning), and it stops with the run.
//
// When the simulator dies the agents are given sim_lost_exit_s (+ margin) to
// notice, report STATE_SIM_LOST and exit by themselves (recorded as
// agent_sim_lost in DIR/launch_events.jsonl) before anything left is stopped.
//
// Exit codes: 0 run completed; 1 usage; 2 invalid scenario; 3 simulator died;
// 4 run ended because an agent died (scenario asked for it); 5 logger failed;
// 6 report failed; 7 the log is incomplete (a message a process published is
// missing from it; --allow-incomplete-log for runs that drop on purpose);
// 130 interrupted.
#include <CLI/CLI.hpp>

#include "bridge/runtime.hpp"
#include "guarded_main.hpp"
#include "launch_options.hpp"
#include "launch_run.hpp"
#include "launch_timing.hpp"

namespace {

int doMain(int argc, char** argv) {
  swarm::launch::LaunchTiming timing;  // starts now
  swarm::launch::LaunchOptions o;
  CLI::App app{"Runs a swarm scenario: lcm-logger, swarm-sim and one swarm-agent per agent."};
  swarm::launch::addLaunchOptions(app, o);
  CLI11_PARSE(app, argc, argv);
  swarm::bridge::installStopHandlers();
  return swarm::launch::LaunchRun(o, timing).run();
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-launch", 1, doMain, argc, argv); }
