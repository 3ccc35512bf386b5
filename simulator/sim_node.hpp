// The simulator process's node: owns the fleet and the bus and runs the
// control-tick loop in one of two clocks with one code path (sim_clock.hpp).
//
//   lockstep  publish tick k, wait until every live agent's answer to tick k
//             has arrived (a physical drone's command, a virtual leader's
//             pose; or a timeout, counted), and with --recorder-barrier until
//             the recorder's log holds the tick and those answers
//             (recorder_barrier.hpp), integrate 10 ms, k+1. Deterministic; as
//             fast as the processes allow.
//   realtime  publish tick k at t0 + k dt on the wall clock, integrate each
//             1 ms physics step on its own wall deadline, applying commands as
//             they arrive.
//
// Reads:  SWARM_CMD_<id> (physical drones), SWARM_STATUS_<id> (every agent),
//         SWARM_RECORDER (lockstep with --recorder-barrier).
// Writes: SWARM_SENSE_<id> (state + range scan), SWARM_TICK, SWARM_EVENT,
//         SWARM_SIM_STATUS, SWARM_RUN_INFO.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bridge/bus.hpp"
#include "bridge/runtime.hpp"
#include "command_latency.hpp"
#include "recorder_barrier.hpp"
#include "sim_clock.hpp"
#include "common/histogram.hpp"
#include "scenario/scenario.hpp"
#include "simulation/sim_core.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"

namespace swarm::sim {

struct SimOptions {
  std::string out_dir;               // writes world.bt here (for tools); "" = none
  bridge::RealtimeOptions realtime;
  bool verbose = false;
  bool recorder_barrier = false;     // lockstep: also wait until swarm-record holds each tick
};

class SimNode {
 public:
  SimNode(const scenario::ScenarioSpec& spec, const SimOptions& opt);
  /// The same around a simulator core built elsewhere (a test's fleet, starts or world).
  SimNode(const scenario::ScenarioSpec& spec, const SimOptions& opt, std::unique_ptr<simulation::SimCore> core);
  /// Runs the whole scenario. Returns the process exit code (0: completed,
  /// 130: stopped by a signal).
  int run();
  /// The process's bus (its per-channel publish counts for the exit report).
  const bridge::Bus& bus() const { return *bus_; }
  bridge::Bus& bus() { return *bus_; }
  /// The simulator's tick (fleet, barrier bookkeeping, counters).
  simulation::SimCore& core() { return *core_; }

 private:
  void onCommand(const swarmmsg::command_t& m, const bridge::RxInfo& rx);
  void publishRejoined(int id);
  /// A virtual agent's pose (lockstep barrier); false when refused (other id, non-finite, stale or replayed).
  bool onVirtualPose(const swarmmsg::agent_pose_t& m, const bridge::RxInfo& rx);
  bool waitForAgents();
  void publishTick(int64_t k, double t_s, bool running);
  void publishRunEnd(int64_t k, double t_s, bool interrupted);
  void lockstepBarrier(int64_t k, double t_s);
  void publishEvents(int64_t k, double t_s);
  void publishSimStatus(int64_t k, double t_s);
  std::string chooseWorldPath();

  const scenario::ScenarioSpec spec_;
  SimOptions opt_;
  std::string realtime_;             // what applyRealtime put in effect
  std::unique_ptr<simulation::SimCore> core_;
  std::unique_ptr<bridge::Bus> bus_;
  std::string world_path_;
  std::optional<RecorderBarrier> recorder_;  // set with --recorder-barrier in lockstep
  std::unique_ptr<SimClock> clock_;          // when ticks and physics steps run (sim_clock.hpp)
  std::vector<simulation::FleetEvent> events_;
  // counters
  Histogram tick_cost_us_;
  std::unique_ptr<CommandLatency> latency_;
  int64_t last_publish_wall_ns_ = 0;
  // scratch buffers reused every tick
  simulation::DroneSense sense_;
  swarmmsg::drone_sense_t sense_msg_;
};

}  // namespace swarm::sim
