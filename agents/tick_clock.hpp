// When the agent's next step runs and what time it sees: the one place the
// two clocks differ. The step itself (AgentLoop::step) is the same in both.
//
//   lockstep   a step of tick k runs once the simulator's data of tick k and
//              the neighbours' poses of tick k-1 are in, or after
//              lockstep_timeout_s with the simulator's tick in (a barrier
//              timeout, counted); its time is k dt. No deadlines, no misses.
//   real time  a step runs on each absolute 100 Hz deadline
//              (clock_nanosleep TIMER_ABSTIME), offset by the agent's phase
//              (timing.agent_phase_step_s), with the newest data; its time
//              is the newest tick's plus how long ago that arrived, so time
//              advances every period even without new data. Deadlines are
//              counted strictly (LoopStats).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "autonomy/agent_loop.hpp"
#include "bridge/bus.hpp"
#include "loop_stats.hpp"
#include "scenario/scenario.hpp"

namespace swarm::agent {

class TickClock {
 public:
  struct Tick {
    int64_t k = -1;       // the tick to step; -1: none (stopped, run ended or simulator lost)
    int64_t wake_ns = 0;  // CLOCK_MONOTONIC when the step could start
  };
  virtual ~TickClock() = default;
  /// Blocks until the next step may run.
  virtual Tick next() = 0;
  /// The time [s] a step of tick k sees.
  virtual double stepTime(int64_t k) const = 0;
  /// Records the step that woke at wake_ns and had published its output at done_ns.
  virtual void stepDone(int64_t wake_ns, int64_t done_ns) = 0;
  /// Lets one control period pass without a step (handling messages, until `until` holds).
  virtual void idle(const std::function<bool()>& until) = 0;
  /// A newer simulator tick arrived now (CLOCK_MONOTONIC).
  void newestTickArrived(int64_t now_ns) { newest_arrival_ns_ = now_ns; }

  const LoopStats& stats() const { return stats_; }
  int64_t barrierTimeouts() const { return barrier_timeouts_; }
  /// Real time: periods stepped without new simulator data.
  int64_t staleInputs() const { return stale_inputs_; }

 protected:
  LoopStats stats_;
  int64_t newest_arrival_ns_ = 0;
  int64_t barrier_timeouts_ = 0;
  int64_t stale_inputs_ = 0;
};

/// The scenario's clock around the agent's loop and bus. `sim_channels` carry
/// the simulator's message that starts a tick for this agent; `while_waiting`
/// runs about once a period while lockstep waits (the agent's status).
std::unique_ptr<TickClock> makeTickClock(const scenario::ScenarioSpec& spec, autonomy::AgentLoop& loop,
                                         bridge::Bus& bus, std::vector<std::string> sim_channels,
                                         std::function<void()> while_waiting);

}  // namespace swarm::agent
