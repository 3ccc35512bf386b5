// More than one host: the agents run on three "machines" (network namespaces
// host-0..2, each with its own eth0) joined by a virtual bridge, the ground
// station (this namespace: simulator and logger) on the bridge too; LCM with
// ttl=1 and the multicast route on the LAN interfaces, as on a real LAN
// (docs/MULTI_HOST.md). Agent i runs on host-((i-1) mod 3).
//
// The shipped scenario flies and converges across the hosts; then host-2
// (virtual leader 3 and follower 6, at the back of its row) loses its cable:
// drone 6 goes to failsafe (hover, then land), the agents on host-2 report
// the simulator lost and stop, the followers next to them flag them stale,
// the rest keep flying in formation without a collision; the cable is
// plugged back, the launcher's restarted agents on host-2 pick the simulator
// up again, and drone 6 rejoins.
#include <algorithm>
#include <filesystem>

#include "fault_support.hpp"
#include "run_helpers.hpp"
#include "fault_timeline.hpp"

namespace fs = std::filesystem;
using namespace swarm::faulttest;
using namespace swarm::systest;  // freshDir, runLaunch, startLaunch, waitChild, ...

namespace {


class MultiHost : public FaultTest {};

TEST_F(MultiHost, ThreeHostsFlyPartitionAndHeal) {
  constexpr int kHosts = 3;
  constexpr int kCutDrone = 6, kCutVirtual = 3;  // on host-2: ids 3 and 6
  const std::string kCutHost = "host-2";
  constexpr double kCut_s = 9.0, kHeal_s = 13.0, kDuration_s = 25.0;
  describe("host partitioned (3 hosts on a LAN)",
           "agents on 3 namespaces bridged, LCM ttl=1; host-2 (agents 3, 6) cut off at t=" + fmt(kCut_s, 0) +
               " s (link down), back at t=" + fmt(kHeal_s, 0) + " s");
  ASSERT_EQ(sh(netnsScript() + " lan br-swarm 10.77.0 host-0 host-1 host-2"), 0);
  const std::string dir = freshDir("fault_multi_host"), url = lcmUrl(1);
  row_["lcm_url"] = url;
  const pid_t launcher = startLaunch({source(kScenario), "--mode", "realtime", "--duration", fmt(kDuration_s, 0),
                                      "--lcm-url", url, "--hosts", std::to_string(kHosts), "--quiet",
                                      // the cut host's messages never reach the logger: incomplete by design
                                      "--allow-incomplete-log"},
                                     dir, dir + ".launch.txt");
  SimClock clock(url);
  ASSERT_GT(waitForProcess(dir, "agent-7", 60.0), 0);
  ASSERT_TRUE(clock.waitFor(kCut_s, 90.0)) << "the run started across the hosts";
  ASSERT_EQ(sh(netnsScript() + " partition " + kCutHost), 0);
  const double cut_at = clock.now_s();
  ASSERT_TRUE(clock.waitFor(kHeal_s, 30.0)) << "the rest keeps flying while host-2 is away";
  ASSERT_EQ(sh(netnsScript() + " heal " + kCutHost), 0);
  const double healed_at = clock.now_s();
  ASSERT_EQ(waitChild(launcher, 180.0), 0);
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
  row_["partition_s"] = nlohmann::json::array({cut_at, healed_at});

  // Every agent really ran in its host's namespace.
  const auto events = launchEvents(dir);
  const auto placement = eventsOfKind(events, "placement");
  ASSERT_EQ(placement.size(), 1u);
  for (int id = 1; id <= kAgents; ++id)
    EXPECT_EQ(placement[0]["agent_netns"][std::to_string(id)], "host-" + std::to_string((id - 1) % kHosts));

  const nlohmann::json m = readJson(dir + "/metrics.json");
  takeMetrics(m);
  const FaultTimeline tl = FaultTimeline::read(dir + "/swarm.lcmlog");
  const ErrorSeries err = ErrorSeries::read(dir);
  // 1. The scenario flies across the LAN: formed before the cut.
  ASSERT_FALSE(m["convergence_time_s"].is_null());
  EXPECT_LT(m["convergence_time_s"].get<double>(), cut_at);

  // 2. The cut host's drone goes to failsafe: hover, then land.
  auto firstAfter = [&](int8_t kind, int drone, double t) {
    for (const EventStamp& e : tl.eventsOf(kind, drone))
      if (e.msg.utime * 1e-6 >= t) return e.msg.utime * 1e-6;
    return -1.0;
  };
  const double hover = firstAfter(swarmmsg::sim_event_t::KIND_FAILSAFE_HOVER, kCutDrone, cut_at);
  ASSERT_GT(hover, 0) << "drone " << kCutDrone << " went to failsafe hover";
  EXPECT_LT(hover - cut_at, 0.5);
  const double land = firstAfter(swarmmsg::sim_event_t::KIND_FAILSAFE_LAND, kCutDrone, hover);
  EXPECT_GT(land, hover) << "then landed (failsafe_land_after_s)";
  EXPECT_LT(land, healed_at);
  // Its agents lost the simulator, stopped (exit 3) and were restarted.
  for (int id : {kCutVirtual, kCutDrone}) {
    EXPECT_GE(eventsOfKind(events, "agent_sim_lost", id).size(), 1u) << "agent " << id;
    EXPECT_GE(eventsOfKind(events, "agent_restarted", id).size(), 1u) << "agent " << id;
  }
  // The followers next to them on the other hosts flagged them stale.
  std::string flagged;
  for (int gone : {kCutVirtual, kCutDrone})
    for (int j : tl.followersNextTo(gone)) {
      if (j == kCutDrone || j == kCutVirtual) continue;
      const auto s = tl.staleReport(j, gone, 0);
      EXPECT_TRUE(s) << "agent " << j << " flags agent " << gone << " stale";
      if (s) flagged += " " + std::to_string(j) + "->" + std::to_string(gone) + " at t=" + fmt(s->msg.utime * 1e-6) + " s;";
    }

  // 3. The rest stay safe and in formation meanwhile.
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_GT(m["min_interdrone_distance_m"].get<double>(), 2 * kBodyRadius_m);
  double worst_rest = 0;
  for (int id : {4, 5, 7}) {
    const double e = ErrorSeries::read(dir, "e_" + std::to_string(id) + "_m").maxIn(cut_at, healed_at);
    EXPECT_GE(e, 0);
    EXPECT_LT(e, 0.5) << "follower " << id << " keeps its place while host-2 is away";
    worst_rest = std::max(worst_rest, e);
    EXPECT_EQ(tl.firstModeAt(id, swarmmsg::drone_state_t::MODE_FAILSAFE_LAND, static_cast<int64_t>(cut_at / tl.dt_s)), -1)
        << "drone " << id << " never lands";
  }
  EXPECT_EQ(tl.firstModeAt(1, swarmmsg::drone_state_t::MODE_FAILSAFE_LAND, 0), -1) << "the pilot never lands";

  // 4. Healed: drone 6 flies again and the whole formation settles.
  const int64_t flying = tl.firstModeAt(kCutDrone, swarmmsg::drone_state_t::MODE_FLYING,
                                        static_cast<int64_t>(healed_at / tl.dt_s));
  ASSERT_GT(flying, 0) << "drone " << kCutDrone << " commanded again after the heal";
  const double rejoined = err.settledAfter(healed_at, kTolerance_m, 2.0);
  EXPECT_GT(rejoined, 0) << "formation error back under tolerance after the heal";
  EXPECT_LT(m["formation_error_final_m"].get<double>(), kTolerance_m);
  behaviour("formed across 3 hosts at t=" + fmt(m["convergence_time_s"].get<double>(), 1) + " s; cut: drone 6 failsafe hover at t=" +
            fmt(hover, 1) + " s, landing at t=" + fmt(land, 1) + " s, agents 3 and 6 lost the simulator, exited 3 and were restarted;" +
            flagged + " followers 4, 5, 7 stayed within " + fmt(worst_rest) + " m of their places;");
  behaviour("healed: drone 6 flying at t=" + fmt(flying * tl.dt_s, 1) + " s, formation error < " + fmt(kTolerance_m, 1) +
            " m from t=" + (rejoined > 0 ? fmt(rejoined, 1) + " s" : std::string("never")) + ".");
}

}  // namespace
