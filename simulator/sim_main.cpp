// swarm-sim: the central simulator process. Integrates every physical drone's
// rigid-body dynamics and inner flight-control loop at 1 kHz, raycasts the
// OctoMap world for each drone's 2 m range readings, detects collisions, and
// exchanges states, scans and commands with the agent processes over LCM
// (see sim_node.hpp for channels and the two clocks).
#include <CLI/CLI.hpp>

#include <memory>

#include "bridge/node_main.hpp"
#include "bridge/process_cli.hpp"
#include "guarded_main.hpp"
#include "sim_node.hpp"

namespace {

int doMain(int argc, char** argv) {
  swarm::bridge::ScenarioArgs args;
  swarm::sim::SimOptions opt;
  CLI::App app{"swarm-sim: quadrotor swarm simulator (physics, sensing, collisions) over LCM."};
  swarm::bridge::addScenarioOptions(app, args);
  app.add_option("--out", opt.out_dir, "run folder: the world is saved there as world.bt for the tools");
  swarm::bridge::addRealtimeOptions(app, opt.realtime,
                                    "SCHED_FIFO priority (above the agents' so the 1 kHz physics is never preempted by them)");
  app.add_flag("--verbose", opt.verbose, "print every rejected command and event");
  app.add_flag("--recorder-barrier", opt.recorder_barrier,
               "lockstep: do not start tick k+1 before the recorder (swarm-record --barrier) holds tick k");
  std::string publish_report;
  swarm::bridge::addPublishReportOption(app, publish_report);
  CLI11_PARSE(app, argc, argv);

  swarm::bridge::runNodeProcess(args, publish_report, "sim", [&](const swarm::scenario::ScenarioSpec& spec) {
    return std::make_unique<swarm::sim::SimNode>(spec, opt);
  });
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-sim", 2, doMain, argc, argv); }
