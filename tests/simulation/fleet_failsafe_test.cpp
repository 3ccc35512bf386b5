// The fleet's failsafe: without an accepted command a flying drone holds its
// position (failsafe hover) after command_timeout_s, lands after
// failsafe_land_after_s more, and idles on the ground; a fresh command takes
// it back; refused commands do not count as fresh. A drone in failsafe steps
// aside from a drone that still flies and comes within
// failsafe_aside_radius_m, horizontally in a planar run, and holds still
// otherwise.
#include <limits>

#include "fleet_fixture.hpp"

namespace swarm::simulation::test {
namespace {

const Eigen::Vector3d kStart(1, -2, 2);

struct Transition {
  FleetEvent::Kind kind;
  int64_t tick;
};

// Runs ticks [from, to) with no command, recording failsafe events and the
// largest horizontal drift from `hold` while hovering.
std::vector<Transition> runWithoutCommands(Fleet& fleet, int64_t from, int64_t to, double* max_drift_m = nullptr,
                                           const Eigen::Vector3d& hold = Eigen::Vector3d::Zero()) {
  std::vector<Transition> out;
  for (int64_t k = from; k < to; ++k) {
    for (const FleetEvent& e : runTick(fleet, k)) out.push_back({e.kind, k});
    if (max_drift_m && fleet.view(0).mode == DroneMode::FailsafeHover)
      *max_drift_m = std::max(*max_drift_m, (fleet.view(0).state.p_W - hold).norm());
  }
  return out;
}

TEST(FleetFailsafe, CommandLossHoversThenLandsAndIdles) {
  FleetConfig cfg;
  cfg.command_timeout_s = 0.1;
  cfg.failsafe_land_after_s = 3.0;
  cfg.land_speed_mps = 0.5;
  Fleet fleet = makeFleet({{1, kStart}}, cfg);
  int64_t k = 0;
  for (; k < 100; ++k) {  // 1 s of hover commands
    ASSERT_TRUE(fleet.submit(1, flyCommand(k, k), k, k * kDtControl).accepted);
    runTick(fleet, k);
  }
  ASSERT_EQ(fleet.view(0).mode, DroneMode::Flying);
  const double last_cmd_s = (k - 1) * kDtControl;
  const Eigen::Vector3d p_loss = fleet.view(0).state.p_W;

  double drift = 0;
  const auto events = runWithoutCommands(fleet, k, k + 390, &drift, p_loss);
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0].kind, FleetEvent::Kind::FailsafeHover);
  EXPECT_EQ(events[1].kind, FleetEvent::Kind::FailsafeLand);
  // Hover starts once the timeout has passed (within one control tick).
  const double hover_s = events[0].tick * kDtControl;
  EXPECT_GT(hover_s - last_cmd_s, cfg.command_timeout_s - kDtControl);
  EXPECT_LE(hover_s - last_cmd_s, cfg.command_timeout_s + 2 * kDtControl);
  // It holds where the commands stopped.
  EXPECT_LT(drift, 0.15);
  // Landing begins failsafe_land_after_s later.
  EXPECT_NEAR((events[1].tick - events[0].tick) * kDtControl, cfg.failsafe_land_after_s, 2 * kDtControl);
  EXPECT_EQ(fleet.dronesInFailsafe(), 1);

  // A bounded descent, then landed with the rotors idle. (The descent target
  // sits land_speed_mps * 0.5 s below the drone and the hold also feeds
  // forward -land_speed_mps, so the drone sinks at about 1.8 x land_speed_mps:
  // bounded, but faster than the parameter says; reported to the fleet's owner.)
  const double z0 = fleet.view(0).state.p_W.z();
  runWithoutCommands(fleet, k + 390, k + 490);
  const double rate = (z0 - fleet.view(0).state.p_W.z()) / 1.0;
  EXPECT_GT(rate, 0.5 * cfg.land_speed_mps);
  EXPECT_LT(rate, 2.0 * cfg.land_speed_mps);
  runWithoutCommands(fleet, k + 490, k + 1200);
  EXPECT_EQ(fleet.view(0).mode, DroneMode::Landed);
  EXPECT_LT(fleet.view(0).state.p_W.z(), 0.02);
  EXPECT_LT(fleet.view(0).state.motor_rad_s.maxCoeff(), 1.0) << "rotors spun down on the ground";
  EXPECT_LT((fleet.view(0).state.p_W.head<2>() - p_loss.head<2>()).norm(), 0.3) << "landed below the hold point";
  EXPECT_EQ(fleet.dronesInFailsafe(), 0);
}

TEST(FleetFailsafe, RefusedCommandsDoNotKeepTheFailsafeAway) {
  Fleet fleet = makeFleet({{1, kStart}});
  int64_t k = 0;
  for (; k < 50; ++k) {
    ASSERT_TRUE(fleet.submit(1, flyCommand(k, k), k, k * kDtControl).accepted);
    runTick(fleet, k);
  }
  // From now on only bad commands arrive, several per tick.
  std::vector<Transition> events;
  for (; k < 80; ++k) {
    Command nan = flyCommand(k, 1000 + 3 * k);
    nan.setpoint.thrust_N = std::numeric_limits<double>::quiet_NaN();
    Command future = flyCommand(k + 5, 1001 + 3 * k);
    Command replay = flyCommand(49, 49);
    for (const Command& c : {nan, future, replay}) EXPECT_FALSE(fleet.submit(1, c, k, k * kDtControl).accepted);
    for (const FleetEvent& e : runTick(fleet, k)) events.push_back({e.kind, k});
  }
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].kind, FleetEvent::Kind::FailsafeHover);
  EXPECT_LE(events[0].tick, 49 + 12);
  EXPECT_EQ(fleet.view(0).mode, DroneMode::FailsafeHover);
}

TEST(FleetFailsafe, AFreshCommandEndsTheHover) {
  Fleet fleet = makeFleet({{1, kStart}});
  ASSERT_TRUE(fleet.submit(1, flyCommand(0, 0), 0, 0.0).accepted);
  runWithoutCommands(fleet, 0, 30);
  ASSERT_EQ(fleet.view(0).mode, DroneMode::FailsafeHover);
  EXPECT_TRUE(fleet.submit(1, flyCommand(30, 1), 30, 0.3).accepted);
  EXPECT_EQ(fleet.view(0).mode, DroneMode::Flying);
  EXPECT_EQ(fleet.dronesInFailsafe(), 0);
}

TEST(FleetFailsafe, AFastDroneBrakesAndHoldsWhereItStopsWithoutFlyingBack) {
  // Commands stop while the drone flies sideways at a few m/s (tilted 0.3 rad):
  // it must come to rest ahead and stay there, not return to where the
  // commands stopped (it would fly back into the drone following it).
  FleetConfig cfg;
  cfg.command_timeout_s = 0.1;
  cfg.failsafe_land_after_s = 5.0;
  Fleet fleet = makeFleet({{1, kStart}}, cfg);
  int64_t k = 0;
  for (; k < 100; ++k) {
    ASSERT_TRUE(fleet.submit(1, flyCommand(k, k, 0.3), k, k * kDtControl).accepted);
    runTick(fleet, k);
  }
  const Eigen::Vector3d v_loss = fleet.view(0).state.v_W;
  ASSERT_GT(v_loss.head<2>().norm(), 1.5) << "the drone is moving when its commands stop";
  const Eigen::Vector3d dir = Eigen::Vector3d(v_loss.x(), v_loss.y(), 0).normalized();
  const Eigen::Vector3d p_loss = fleet.view(0).state.p_W;
  double furthest_m = 0, back_off_m = 0;
  for (const int64_t end = k + 400; k < end; ++k) {
    runTick(fleet, k);
    ASSERT_NE(fleet.view(0).mode, DroneMode::FailsafeLand);
    const double along_m = (fleet.view(0).state.p_W - p_loss).dot(dir);
    furthest_m = std::max(furthest_m, along_m);
    back_off_m = std::max(back_off_m, furthest_m - along_m);
  }
  EXPECT_GT(furthest_m, 0.3) << "it brakes from speed, so it stops ahead";
  EXPECT_LT(back_off_m, 0.1) << "and never flies back towards the point of loss";
  EXPECT_EQ(fleet.view(0).mode, DroneMode::FailsafeHover);
  EXPECT_LT(fleet.view(0).state.v_W.norm(), 0.05) << "it is holding";
  EXPECT_LT(std::abs(fleet.view(0).state.p_W.z() - kStart.z()), 0.3) << "at its altitude";
}

TEST(FleetFailsafe, AirborneStartHoldsUntilCommandedThenLands) {
  FleetConfig cfg;
  cfg.failsafe_land_after_s = 1.0;
  Fleet fleet = makeFleet({{1, kStart}}, cfg);
  EXPECT_EQ(fleet.view(0).mode, DroneMode::FailsafeHover);
  double drift = 0;
  const auto events = runWithoutCommands(fleet, 0, 150, &drift, kStart);
  EXPECT_LT(drift, 0.1);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, FleetEvent::Kind::FailsafeLand);
  EXPECT_NEAR(events[0].tick * kDtControl, cfg.failsafe_land_after_s, 2 * kDtControl);
}

TEST(FleetFailsafe, LandCommandLandsAndDisarms) {
  Fleet fleet = makeFleet({{1, kStart}});
  for (int64_t k = 0; k < 20; ++k) {
    ASSERT_TRUE(fleet.submit(1, flyCommand(k, k), k, k * kDtControl).accepted);
    runTick(fleet, k);
  }
  Command land = flyCommand(20, 20);
  land.mode = static_cast<int>(CommandMode::Land);
  ASSERT_TRUE(fleet.submit(1, land, 20, 0.2).accepted);
  EXPECT_EQ(fleet.view(0).mode, DroneMode::FailsafeLand);
  runWithoutCommands(fleet, 20, 900);
  EXPECT_EQ(fleet.view(0).mode, DroneMode::Landed);
  EXPECT_LT(fleet.view(0).state.p_W.z(), 0.02);
}

TEST(FleetFailsafe, GroundedDroneStaysGroundedWithoutCommands) {
  Fleet fleet = makeFleet({{1, Eigen::Vector3d(0, 0, 0)}});
  EXPECT_EQ(fleet.view(0).mode, DroneMode::Grounded);
  const auto events = runWithoutCommands(fleet, 0, 300);
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(fleet.view(0).mode, DroneMode::Grounded);
  EXPECT_EQ(fleet.view(0).state.p_W, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(fleet.dronesInFailsafe(), 0);
}

TEST(FleetFailsafe, OneDroneLosingCommandsLeavesTheOthersFlying) {
  Fleet fleet = makeFleet({{1, kStart}, {2, kStart + Eigen::Vector3d(3, 0, 0)}});
  for (int64_t k = 0; k < 60; ++k) {
    ASSERT_TRUE(fleet.submit(2, flyCommand(k, k), k, k * kDtControl).accepted);
    if (k < 10) ASSERT_TRUE(fleet.submit(1, flyCommand(k, k), k, k * kDtControl).accepted);
    runTick(fleet, k);
  }
  EXPECT_EQ(fleet.view(0).mode, DroneMode::FailsafeHover);
  EXPECT_EQ(fleet.view(1).mode, DroneMode::Flying);
  EXPECT_EQ(fleet.dronesInFailsafe(), 1);
}

// Drone 1 loses its commands at tick 10 (failsafe from ~0.1 s); drone 2
// keeps flying on level hover commands `gap` away in y. Returns the distance
// between them and drone 1's height change after `seconds`.
struct AsideResult {
  double distance_m, climb_m;
};
AsideResult flyBeside(double gap_m, FleetConfig cfg, double seconds = 2.0) {
  cfg.planar = true;
  Fleet fleet = makeFleet({{1, kStart}, {2, kStart + Eigen::Vector3d(0, gap_m, 0)}}, cfg);
  const int64_t ticks = static_cast<int64_t>(seconds / kDtControl);
  for (int64_t k = 0; k < ticks; ++k) {
    EXPECT_TRUE(fleet.submit(2, flyCommand(k, k), k, k * kDtControl).accepted);
    if (k < 10) EXPECT_TRUE(fleet.submit(1, flyCommand(k, k), k, k * kDtControl).accepted);
    runTick(fleet, k);
  }
  EXPECT_EQ(fleet.view(0).mode, DroneMode::FailsafeHover);
  return {(fleet.view(0).state.p_W - fleet.view(1).state.p_W).norm(), fleet.view(0).state.p_W.z() - kStart.z()};
}

TEST(FleetFailsafe, AFailsafeDroneStepsAsideFromAFlyingDroneWithinItsRadius) {
  FleetConfig cfg;
  ASSERT_GT(cfg.failsafe_aside_radius_m, 0.9);
  const AsideResult r = flyBeside(0.9, cfg);
  EXPECT_GT(r.distance_m, cfg.failsafe_aside_radius_m - 0.1) << "it moved out to about the radius";
  EXPECT_LT(std::abs(r.climb_m), 0.05) << "planar: it stays at its height";

  // Without the step aside it stays where it was, in the way.
  cfg.failsafe_aside_radius_m = 0;
  EXPECT_LT(flyBeside(0.9, cfg).distance_m, 0.95);
}

TEST(FleetFailsafe, AFailsafeDroneHoldsStillWhenNoDroneIsWithinItsRadius) {
  FleetConfig cfg;
  const AsideResult r = flyBeside(cfg.failsafe_aside_radius_m + 0.3, cfg);
  EXPECT_NEAR(r.distance_m, cfg.failsafe_aside_radius_m + 0.3, 0.05);
}

}  // namespace
}  // namespace swarm::simulation::test
