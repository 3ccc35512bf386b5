// swarm-agent: one drone's (or one virtual leader's) control process. Runs the
// agent's role from the scenario at 100 Hz against the simulator or real
// hardware timing, exchanging poses with its neighbours over LCM multicast
// (channels and clocks: agent_node.hpp).
#include <CLI/CLI.hpp>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "agent_node.hpp"
#include "bridge/load_scenario.hpp"
#include "bridge/process_cli.hpp"
#include "bridge/publish_report.hpp"
#include "bridge/runtime.hpp"
#include "guarded_main.hpp"

namespace {

int doMain(int argc, char** argv) {
  swarm::bridge::ScenarioArgs args;
  int id = 0;
  swarm::agent::AgentOptions opt;
  CLI::App app{"swarm-agent: one swarm agent (pilot, virtual leader, leader or follower) over LCM."};
  swarm::bridge::addScenarioOptions(app, args);
  app.add_option("--id", id, "1-based agent id in the formation")->required();
  swarm::bridge::addRealtimeOptions(app, opt.realtime, "SCHED_FIFO priority");
  app.add_flag("--verbose", opt.verbose, "print the role and a summary");
  std::string publish_report;
  swarm::bridge::addPublishReportOption(app, publish_report);
  CLI11_PARSE(app, argc, argv);

  swarm::bridge::installStopHandlers();
  swarm::bridge::dieWithParent();
  const swarm::scenario::ScenarioSpec spec = swarm::bridge::loadScenario(args.path, args.overrides);
  swarm::agent::AgentNode node(spec, id, opt);
  // Setup (the scenario, the stress design: dense N x N work for an
  // N-agent formation) leaves freed heap behind that glibc keeps; give it
  // back, so each of 100 agent processes holds only what its loop uses.
  malloc_trim(0);
  const int rc = node.run();
  swarm::bridge::writePublishReport(publish_report, "agent-" + std::to_string(id), node.bus());
  // Leave without LCM's teardown: LCM 1.3.1's mpudpm provider closes its
  // wake-up pipe before unsubscribing its internal channel and prints a
  // spurious "Bad file descriptor". The kernel closes the sockets.
  std::fflush(nullptr);
  _exit(rc);
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-agent", 2, doMain, argc, argv); }
