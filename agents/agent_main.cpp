// swarm-agent: one drone's (or one virtual leader's) control process. Runs the
// agent's role from the scenario at 100 Hz against the simulator or real
// hardware timing, exchanging poses with its neighbours over LCM multicast
// (channels and clocks: agent_node.hpp).
#include <CLI/CLI.hpp>

#include <memory>

#include "agent_node.hpp"
#include "bridge/node_main.hpp"
#include "bridge/process_cli.hpp"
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

  swarm::bridge::runNodeProcess(args, publish_report, "agent-" + std::to_string(id),
                                [&](const swarm::scenario::ScenarioSpec& spec) {
                                  return std::make_unique<swarm::agent::AgentNode>(spec, id, opt);
                                });
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-agent", 2, doMain, argc, argv); }
