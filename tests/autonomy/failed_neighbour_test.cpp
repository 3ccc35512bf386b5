// A failed drone is an obstacle (issue 14, item 6), in one process with the
// lockstep's one-tick neighbour delay: follower 4 of the paper's formation
// stops (as a killed agent: no commands, its drone goes failsafe; no poses,
// its neighbours see it go stale) while the formation cruises, and follower 6
// flies 1.5 m behind it in the same lane. 6 must go around it, not into it.
#include <gtest/gtest.h>

#include <algorithm>

#include "autonomy/in_process_swarm.hpp"
#include "scenario/scenario.hpp"

namespace swarm::autonomy {
namespace {

constexpr int kFailed = 4, kBehind = 6;
constexpr double kStop_s = 9.0, kEnd_s = 16.0;

struct Flight {
  double closest_m = 1e9;   // between the failed drone and the one behind, after the stop
  int collisions = 0;
  double behind_x_end_m = 0, failed_x_end_m = 0;
};

Flight fly(bool stop) {
  scenario::LoadOptions lo;
  lo.duration_s = kEnd_s;
  const scenario::ScenarioSpec spec =
      scenario::loadScenario(std::string(SWARM_SOURCE_DIR) + "/config/scenarios/paper_free_space.yaml", lo);
  InProcessSwarm swarm(spec);
  Flight f;
  const auto ticks = static_cast<int64_t>(kEnd_s / spec.timing.dt_control_s);
  for (int64_t k = 0; k < ticks; ++k) {
    if (stop && k == static_cast<int64_t>(kStop_s / spec.timing.dt_control_s)) swarm.stopAgent(kFailed);
    f.collisions += swarm.step().collisions;
    if (swarm.time_s() > kStop_s)
      f.closest_m = std::min(f.closest_m, (swarm.position(kFailed) - swarm.position(kBehind)).norm());
  }
  f.behind_x_end_m = swarm.position(kBehind).x();
  f.failed_x_end_m = swarm.position(kFailed).x();
  return f;
}

TEST(FailedNeighbour, TheDroneBehindGoesAroundAFailedDroneInItsLane) {
  const Flight f = fly(true);
  EXPECT_EQ(f.collisions, 0);
  // Bodies 2 x 0.39 m; the obstacle margin keeps 0.3 m between surfaces.
  EXPECT_GT(f.closest_m, 0.78 + 0.3) << "closest approach to the failed drone";
  EXPECT_GT(f.behind_x_end_m, f.failed_x_end_m + 3.0) << "and it flew on past it";
}

TEST(FailedNeighbour, WithoutAFailureTheLaneKeepsItsSpacing) {
  // The same flight with nobody stopped: 4 and 6 stay 1.5 m apart (scale 1.5),
  // so the closeness above is the failure's doing, not the formation's.
  const Flight f = fly(false);
  EXPECT_EQ(f.collisions, 0);
  EXPECT_GT(f.closest_m, 1.35);
}

}  // namespace
}  // namespace swarm::autonomy
