// One run of swarm-launch, phase by phase:
//   prepare      validate the scenario, the agent commands and the recorder
//                before anything starts; make the run folder
//   recorder     start it (swarm-record in the lockstep barrier, else the
//                stock lcm-logger with the queue shim) and warm up its ports
//   view         swarm-view on the run's URL (--view), outside the barrier
//   flight       the simulator and one process per agent
//   supervise    until the simulator ends the run: restart (or end on) a
//                dead agent, stop on a signal or the wall-clock limit
//   shutdown     agents end by themselves (or are stopped), the log audit
//                waits for the recorder, the recorder stops last
//   report       swarm-report (and swarm-render), the audit into
//                metrics.json, the summary and the whole command's timing
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "channel_audit.hpp"
#include "event_log.hpp"
#include "launch_options.hpp"
#include "launch_timing.hpp"
#include "recorder_check.hpp"
#include "run_validation.hpp"
#include "supervisor.hpp"

namespace swarm::launch {

class LaunchRun {
 public:
  LaunchRun(LaunchOptions o, LaunchTiming& timing);
  /// The whole run; returns swarm-launch's exit code (see launch_main.cpp).
  int run();

 private:
  int prepare();
  int startRecorder();
  void warmUpRecorder();
  void startView();
  int startFlight();
  int supervise();
  void awaitAgentsAfterSimDied();
  void awaitAgentsAtEnd();
  logio::ChannelAudit stopAndAudit(bool asked_to_stop);
  int finish(int rc, const logio::ChannelAudit& audit);

  /// Where `process` writes what it published, each start its own file.
  std::string reportFor(const std::string& process);
  ChildSpec agentSpec(int id);
  ChildSpec simSpec();
  void writeProcesses() const;

  LaunchOptions o_;
  LaunchTiming& timing_;
  std::string bin_;
  RunPlan plan_;
  std::map<int, std::vector<std::string>> agent_cmds_;
  bool recorder_barrier_ = false;
  std::string shim_, view_exe_, reports_dir_, processes_path_, log_path_;
  RecorderCheck recorder_;
  std::unique_ptr<EventLog> ev_;
  bool restart_ = false;
  std::vector<std::string> common_;  // every process's arguments: the same scenario and formation
  std::vector<logio::ExpectedReport> reports_;
  bool sim_died_ = false;
  Supervisor sup_;                   // last: its children are stopped before the rest goes
};

}  // namespace swarm::launch
