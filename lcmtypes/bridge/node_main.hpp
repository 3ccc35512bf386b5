// The life of a node process (swarm-sim, swarm-agent) once its command line
// is parsed: stop handlers, death with the parent (no orphans), the scenario
// loaded, the node built, the setup's freed heap given back, the run, the
// publish report written, and an exit without LCM's teardown.
#pragma once

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "bridge/load_scenario.hpp"
#include "bridge/process_cli.hpp"
#include "bridge/publish_report.hpp"
#include "bridge/runtime.hpp"

namespace swarm::bridge {

/// `make_node(spec)` returns the node (a std::unique_ptr to a type with
/// run() and bus()); `process` names it in its publish report ("sim", "agent-3").
template <class MakeNode>
[[noreturn]] void runNodeProcess(const ScenarioArgs& args, const std::string& publish_report,
                                 const std::string& process, MakeNode make_node) {
  installStopHandlers();
  dieWithParent();
  const scenario::ScenarioSpec spec = bridge::loadScenario(args.path, args.overrides);
  const auto node = make_node(spec);
  // Setup (the world, the stress design: dense N x N work for an N-agent
  // formation) leaves freed heap behind that glibc keeps; give it back, so
  // each of 100 agent processes holds only what its loop uses.
  malloc_trim(0);
  const int rc = node->run();
  writePublishReport(publish_report, process, node->bus());
  // Leave without LCM's teardown: LCM 1.3.1's mpudpm provider closes its
  // wake-up pipe before unsubscribing its internal channel and prints a
  // spurious "Bad file descriptor". The kernel closes the sockets.
  std::fflush(nullptr);
  _exit(rc);
}

}  // namespace swarm::bridge
