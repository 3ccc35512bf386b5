// When the simulator's tick k and its physics steps run: the one place the
// two clocks differ. Sensing, command submission and integration are the same
// in both (simulation::SimCore).
//
//   lockstep   after tick k is published, wait for every live agent's answer
//              (the node's barrier: commands, virtual poses, the recorder);
//              physics steps run back to back. Deterministic.
//   real time  tick k is due at t0 + k dt_control on CLOCK_MONOTONIC (how late
//              its publication starts is measured); each 1 ms physics step
//              runs on its own deadline with the commands that arrived by
//              then. Sleeping to the deadline and then draining applies the
//              same commands to the same step as handling each on arrival (a
//              command only acts at a step), with one wake-up per step instead
//              of one per command; and a simulator that is behind still takes
//              its commands.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "bridge/bus.hpp"
#include "common/histogram.hpp"
#include "scenario/scenario.hpp"

namespace swarm::sim {

class SimClock {
 public:
  virtual ~SimClock() = default;
  /// The first tick starts now (CLOCK_MONOTONIC).
  void start(int64_t now_ns) { start_ns_ = now_ns; }
  int64_t startNs() const { return start_ns_; }
  /// Tick k's publication starts at now_ns.
  virtual void tickStarts(int64_t k, int64_t now_ns) = 0;
  /// Tick k is published: lockstep waits for its answers here.
  virtual void tickPublished(int64_t k) = 0;
  /// Physics step `step` (0-based over the run) may run once this returns.
  virtual void awaitPhysicsStep(int64_t step) = 0;

  /// Real time: how late each tick's publication started [us], and the ticks
  /// that started a whole period late.
  const Histogram& tickLateUs() const { return tick_late_us_; }
  int64_t ticksOverrun() const { return ticks_overrun_; }

 protected:
  int64_t start_ns_ = 0;
  Histogram tick_late_us_;
  int64_t ticks_overrun_ = 0;
};

/// The scenario's clock; `barrier(k)` is the node's lockstep wait for tick k's answers.
std::unique_ptr<SimClock> makeSimClock(const scenario::ScenarioSpec& spec, int substeps, bridge::Bus& bus,
                                       std::function<void(int64_t)> barrier);

}  // namespace swarm::sim
