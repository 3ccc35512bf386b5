// Theorem 3's robust term under the paper's bounded disturbance, flown in one
// process with the vehicles' dynamics: every drone feels its own wind-like
// force of up to 3 N (d_max = 0.8 m/s through the velocity loop). With the
// robust gain above d_max (k = 1.2 m/s) the error stays bounded and the drones
// keep their distance; below it (k = 0.2 m/s) the error is larger. Followers
// feed forward only their neighbours' nominal velocity, so each robust term
// answers its own drone's disturbance (brain.cpp, sharedVelocity); fed
// forward through Omega_ff^-1 Gamma the same terms tore the formation
// (5-13 m, collisions in most seeds).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "autonomy/in_process_swarm.hpp"
#include "scenario/scenario.hpp"

namespace swarm::autonomy {
namespace {

struct WindFlight {
  double peak_error_m = 0;   // after take-off
  double mean_error_m = 0;   // once formed (t > kFormed_s)
  double closest_m = 1e9;    // between physical drones' centres, after take-off
  int collisions = 0;
};

constexpr double kFormed_s = 8.0;

WindFlight fly(const std::string& name, uint64_t seed) {
  scenario::LoadOptions lo;
  lo.seed = seed;
  const scenario::ScenarioSpec spec =
      scenario::loadScenario(std::string(SWARM_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", lo);
  InProcessSwarm swarm(spec);
  WindFlight f;
  double sum = 0;
  int n = 0;
  const auto ticks = static_cast<int64_t>(spec.duration_s / spec.timing.dt_control_s);
  for (int64_t k = 0; k < ticks; ++k) {
    const SwarmSample s = swarm.step();
    f.collisions += s.collisions;
    if (s.t_s < spec.mission.takeoff_s) continue;
    f.peak_error_m = std::max(f.peak_error_m, s.formation_error_m);
    f.closest_m = std::min(f.closest_m, s.min_interdrone_m);
    if (s.t_s > kFormed_s) {
      sum += s.formation_error_m;
      ++n;
    }
  }
  f.mean_error_m = n ? sum / n : 1e9;
  return f;
}

TEST(Wind, ARobustGainAboveDmaxKeepsTheFormationWholeInEverySeed) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const WindFlight f = fly("paper_disturbance_high_gain", seed);
    EXPECT_EQ(f.collisions, 0);
    EXPECT_LT(f.peak_error_m, 1.3);
    EXPECT_LT(f.mean_error_m, 0.6);
    EXPECT_GT(f.closest_m, 1.0) << "the collision-avoidance radius";
  }
}

TEST(Wind, BelowDmaxTheErrorIsLargerThanAbove) {
  for (uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const WindFlight low = fly("paper_disturbance_low_gain", seed);
    const WindFlight high = fly("paper_disturbance_high_gain", seed);
    EXPECT_EQ(low.collisions, 0);
    EXPECT_GT(low.mean_error_m, 1.2 * high.mean_error_m);
  }
}

}  // namespace
}  // namespace swarm::autonomy
