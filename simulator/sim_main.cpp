// swarm-sim: the central simulator process. Integrates every physical drone's
// rigid-body dynamics and inner flight-control loop at 1 kHz, raycasts the
// OctoMap world for each drone's 2 m range readings, detects collisions, and
// exchanges states, scans and commands with the agent processes over LCM
// (see sim_node.hpp for channels and the two clocks).
#include <CLI/CLI.hpp>

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "bridge/load_scenario.hpp"
#include "bridge/process_cli.hpp"
#include "bridge/publish_report.hpp"
#include "bridge/runtime.hpp"
#include "sim_node.hpp"
#include "guarded_main.hpp"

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

  swarm::bridge::installStopHandlers();
  swarm::bridge::dieWithParent();
  const swarm::scenario::ScenarioSpec spec = swarm::bridge::loadScenario(args.path, args.overrides);
  swarm::sim::SimNode node(spec, opt);
  malloc_trim(0);  // return the heap that setup (world, formation) freed
  const int rc = node.run();
  swarm::bridge::writePublishReport(publish_report, "sim", node.bus());
  // Leave without LCM's teardown: LCM 1.3.1's mpudpm provider closes its
  // wake-up pipe before unsubscribing its internal channel and prints a
  // spurious "Bad file descriptor". The kernel closes the sockets.
  std::fflush(nullptr);
  _exit(rc);
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-sim", 2, doMain, argc, argv); }
