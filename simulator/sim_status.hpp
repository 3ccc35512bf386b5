// The simulator's status message (SWARM_SIM_STATUS, 1 Hz and while it waits):
// the fleet's counts, the command counters, the tick's cost and lateness and
// the command loop's latency, from what the node measured.
#pragma once

#include <cstdint>
#include <string>

#include "bridge/bus.hpp"
#include "command_latency.hpp"
#include "common/histogram.hpp"
#include "sim_clock.hpp"
#include "simulation/sim_core.hpp"
#include "swarmmsg/sim_status_t.hpp"

namespace swarm::sim {

struct SimFigures {
  const Histogram& tick_cost_us;
  const SimClock& clock;
  const CommandLatency& latency;
  const bridge::BusCounters& bus;
  double wall_s;            // since the first tick
  int64_t wall_utime;       // CLOCK_REALTIME now
  const std::string& realtime;  // the scheduling in effect
};

/// The status of tick k at simulated time t_s; msgs_sent counts this message too.
swarmmsg::sim_status_t simStatus(const simulation::SimCore& core, int64_t k, double t_s, const SimFigures& f);

}  // namespace swarm::sim
