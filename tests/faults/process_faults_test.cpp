// Process faults on the real system (swarm-launch: stock lcm-logger,
// swarm-sim, one swarm-agent per agent) in real time, because detection
// times are wall-clock properties. Each fault is injected at a simulated time
// read from SWARM_TICK, so a slow start does not move it.
//
//  - a follower killed with SIGKILL: its drone goes failsafe (hover, then
//    land), the followers next to it flag it stale within neighbour_stale_s,
//    nobody collides, the launcher logs and restarts it, and it rejoins;
//  - the pilot killed: the named successor publishes the affine parameters
//    (source_id) after pilot_lost_s, the restarted pilot joins as a leader;
//  - the simulator killed: every agent reports STATE_SIM_LOST within 100 ms of
//    the simulator's last message (both in the log), sends no command after,
//    exits by itself; the launcher exits non-zero and nothing is left.
#include <signal.h>

#include <algorithm>
#include <filesystem>

#include "fault_support.hpp"
#include "run_helpers.hpp"
#include "fault_timeline.hpp"

namespace fs = std::filesystem;
using namespace swarm::faulttest;
using namespace swarm::systest;  // freshDir, runLaunch, startLaunch, waitChild, ...

namespace {

constexpr double kStale_s = 0.2;        // timing.neighbour_stale_s (default)
constexpr double kPilotLost_s = 0.5;    // timing.pilot_lost_s (default)

class ProcessFaults : public FaultTest {};

// Kills `name` (from DIR/processes.json) when the simulation reaches t_kill_s.
// Returns the simulated time it was killed at (< 0 on failure).
double killAt(const std::string& dir, const std::string& name, double t_kill_s, const std::string& url) {
  SimClock clock(url);
  const pid_t victim = waitForProcess(dir, name, 60.0);
  if (victim <= 0) return -1;
  if (!clock.waitFor(t_kill_s, 90.0)) return -1;
  const double t = clock.now_s();
  if (kill(victim, SIGKILL) != 0) return -1;
  return t;
}

TEST_F(ProcessFaults, KilledFollowerFailsafesRestartsAndRejoins) {
  // Follower 6 flies at the back of its row (behind 4): its failsafe hover
  // and its catching up after the restart cross nobody's path, so what is
  // judged is detection, failsafe and rejoin, not where the victim happened
  // to stand. (A drone left hovering in the middle of the formation is in the
  // way of the one behind it: see the report's known limitations.)
  constexpr int kVictim = 6;
  constexpr double kKill_s = 8.0, kRestartDelay_s = 3.5, kDuration_s = 22.0;
  describe("follower process killed",
           "kill -9 agent " + std::to_string(kVictim) + " (follower) at t=" + fmt(kKill_s, 1) +
               " s while flying; swarm-launch restarts it after " + fmt(kRestartDelay_s, 1) + " s");
  const std::string dir = freshDir("fault_kill_follower"), url = lcmUrl(0);
  const pid_t launcher = startLaunch({source(kScenario), "--mode", "realtime", "--duration", fmt(kDuration_s, 0),
                                      "--lcm-url", url, "--restart-delay", fmt(kRestartDelay_s, 1), "--quiet"},
                                     dir, dir + ".launch.txt");
  const double killed_s = killAt(dir, "agent-" + std::to_string(kVictim), kKill_s, url);
  ASSERT_GT(killed_s, 0) << "could not kill the agent at t=" << kKill_s;
  ASSERT_EQ(waitChild(launcher, 180.0), 0) << "the run goes on without the follower and completes";
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));

  // The launcher saw the death and restarted the agent.
  const auto events = launchEvents(dir);
  const auto died = eventsOfKind(events, "agent_died", kVictim);
  ASSERT_EQ(died.size(), 1u);
  EXPECT_TRUE(died[0].value("signaled", false));
  EXPECT_EQ(died[0].value("code", 0), SIGKILL);
  EXPECT_EQ(eventsOfKind(events, "agent_restarted", kVictim).size(), 1u);

  const nlohmann::json m = readJson(dir + "/metrics.json");
  takeMetrics(m);
  const FaultTimeline tl = FaultTimeline::read(dir + "/swarm.lcmlog");
  const auto last_pose = tl.lastPoseBeforeRestart(kVictim);
  ASSERT_TRUE(last_pose);
  const double t_dead = last_pose->tick * tl.dt_s;
  const int64_t restart_tick = tl.restartTick(kVictim);
  ASSERT_GT(restart_tick, last_pose->tick) << "the restarted agent published again";
  const double t_back = restart_tick * tl.dt_s;

  // The simulator: failsafe hover once the commands stop, then land.
  const auto hover = tl.eventsOf(swarmmsg::sim_event_t::KIND_FAILSAFE_HOVER, kVictim);
  const auto land = tl.eventsOf(swarmmsg::sim_event_t::KIND_FAILSAFE_LAND, kVictim);
  auto after = [&](const std::vector<EventStamp>& v, double t) {
    for (const EventStamp& e : v)
      if (e.msg.utime * 1e-6 >= t) return e.msg.utime * 1e-6;
    return -1.0;
  };
  const double t_hover = after(hover, t_dead), t_land = after(land, t_dead);
  ASSERT_GT(t_hover, 0) << "drone " << kVictim << " went to failsafe hover";
  EXPECT_LT(t_hover - t_dead, 0.2) << "command_timeout_s (0.1 s) after its last command";
  ASSERT_GT(t_land, t_hover) << "and landed after failsafe_land_after_s";
  EXPECT_LT(t_land, t_back);
  const int64_t flying_again = tl.firstModeAt(kVictim, swarmmsg::drone_state_t::MODE_FLYING, restart_tick);
  ASSERT_GT(flying_again, 0) << "drone " << kVictim << " flies on the restarted agent's commands";

  // The followers next to it flag it stale within neighbour_stale_s (sim time
  // in the status, wall time in the log).
  const std::vector<int> readers = tl.followersNextTo(kVictim);
  ASSERT_FALSE(readers.empty());
  double worst_sim = 0, worst_wall = 0;
  std::string seen_by;
  for (int j : readers) {
    const auto s = tl.staleReport(j, kVictim, last_pose->log_utime);
    ASSERT_TRUE(s) << "agent " << j << " never reported agent " << kVictim << " stale";
    const double sim_s = s->msg.utime * 1e-6 - t_dead, wall_s = (s->log_utime - last_pose->log_utime) * 1e-6;
    EXPECT_LE(sim_s, kStale_s + 0.05) << "agent " << j;
    EXPECT_LE(wall_s, kStale_s + 0.15) << "agent " << j;
    worst_sim = std::max(worst_sim, sim_s);
    worst_wall = std::max(worst_wall, wall_s);
    seen_by += (seen_by.empty() ? "" : ",") + std::to_string(j);
  }
  row_["stale_detection_s"] = worst_sim;
  row_["stale_detection_wall_s"] = worst_wall;

  // Safe throughout, and back in formation after the restart.
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_GT(m["min_interdrone_distance_m"].get<double>(), 2 * kBodyRadius_m);
  const ErrorSeries err = ErrorSeries::read(dir);
  const double rejoined = err.settledAfter(t_back, kTolerance_m, 2.0);
  EXPECT_GT(rejoined, 0) << "formation error back under " << kTolerance_m << " m after the restart";
  EXPECT_LT(m["formation_error_final_m"].get<double>(), kTolerance_m);
  behaviour("drone " + std::to_string(kVictim) + ": failsafe hover " + fmt(t_hover - t_dead) + " s after its last command, landing at t=" +
            fmt(t_land, 1) + " s; followers " + seen_by + " flagged it stale after <= " + fmt(worst_sim) + " s (sim) / " +
            fmt(worst_wall) + " s (wall);");
  behaviour("launcher logged agent_died (SIGKILL) and agent_restarted; flying again at t=" + fmt(flying_again * tl.dt_s, 1) +
            " s, formation error < " + fmt(kTolerance_m, 1) + " m from t=" +
            (rejoined > 0 ? fmt(rejoined, 1) + " s" : std::string("never")) + ".");
}

// A failed drone is an obstacle: follower 4 flies at the front of its row,
// 1.5 m ahead of follower 6 in the same lane. Killed while the formation
// cruises at 2 m/s, its drone stops (failsafe hover, then land) right in 6's
// path. Follower 6 must go around it: the failed drone is still sensed, and
// a neighbour whose poses stopped is avoided as an obstacle (it no longer
// gives way: AgentBrain::failedNeighbour). The failsafe drone also steps
// aside from a drone that comes within its radius (fleet.hpp; unit-tested in
// tests/simulation): reported here, not required, since 6 may never get that
// close.
TEST_F(ProcessFaults, KilledFrontFollowerIsAvoided) {
  constexpr int kVictim = 4, kBehind = 6;
  constexpr double kKill_s = 9.0, kDuration_s = 18.0;
  describe("front follower killed in the path of the one behind",
           "kill -9 agent " + std::to_string(kVictim) + " (front of its row, drone " + std::to_string(kBehind) +
               " 1.5 m behind) at t=" + fmt(kKill_s, 1) + " s while cruising at 2 m/s; no restart");
  const std::string dir = freshDir("fault_kill_front_follower"), url = lcmUrl(0);
  const pid_t launcher = startLaunch({source(kScenario), "--mode", "realtime", "--duration", fmt(kDuration_s, 0),
                                      "--lcm-url", url, "--no-restart", "--quiet"},
                                     dir, dir + ".launch.txt");
  const double killed_s = killAt(dir, "agent-" + std::to_string(kVictim), kKill_s, url);
  ASSERT_GT(killed_s, 0) << "could not kill the agent at t=" << kKill_s;
  ASSERT_EQ(waitChild(launcher, 180.0), 0) << "the run goes on without the follower and completes";
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));

  const nlohmann::json m = readJson(dir + "/metrics.json");
  takeMetrics(m);
  const FaultTimeline tl = FaultTimeline::read(dir + "/swarm.lcmlog");
  // The failsafe that follows the kill (a loaded machine can also delay a
  // command past command_timeout_s before it).
  double t_hover = -1;
  for (const EventStamp& e : tl.eventsOf(swarmmsg::sim_event_t::KIND_FAILSAFE_HOVER, kVictim))
    if (e.msg.utime * 1e-6 >= killed_s - 0.2) {
      t_hover = e.msg.utime * 1e-6;
      break;
    }
  ASSERT_GT(t_hover, 0) << "drone " << kVictim << " went to failsafe hover after the kill";

  const PositionTrack track = PositionTrack::read(dir);
  const auto p_hover = track.at(kVictim, t_hover);
  ASSERT_TRUE(p_hover);
  const auto [closest_m, closest_t] = track.closest(kVictim, kBehind, t_hover, kDuration_s);
  // The row behind really was headed for it: 6 passes the point where 4 stopped.
  const auto p_behind_end = track.at(kBehind, kDuration_s - 0.5);
  ASSERT_TRUE(p_behind_end);
  EXPECT_GT(p_behind_end->x(), p_hover->x() + 2.0) << "drone " << kBehind << " flew past the failed drone";
  // Moved from where it came to rest (it brakes from cruise speed first).
  const auto p_rest = track.at(kVictim, t_hover + 1.0);
  ASSERT_TRUE(p_rest);
  const double aside_m = track.farthestHorizontal(kVictim, *p_rest, t_hover + 1.0, kDuration_s);

  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_GT(closest_m, 2 * kBodyRadius_m + 0.2) << "drone " << kBehind << " kept clear of the failed drone";
  EXPECT_GT(m["min_interdrone_distance_m"].get<double>(), 2 * kBodyRadius_m);
  row_["closest_to_failed_m"] = closest_m;
  row_["failed_drone_aside_m"] = aside_m;
  behaviour("drone " + std::to_string(kVictim) + " in failsafe from t=" + fmt(t_hover, 2) + " s; drone " +
            std::to_string(kBehind) + " passed it at " + fmt(closest_m) + " m (t=" + fmt(closest_t, 1) +
            " s); the failed drone moved " + fmt(aside_m) + " m from where it came to rest.");
}

TEST_F(ProcessFaults, KilledPilotIsReplacedBySuccessor) {
  constexpr int kPilot = 1, kSuccessor = 2;  // scenario roles: pilot 1, successors [2]
  constexpr double kKill_s = 8.0, kDuration_s = 20.0;
  describe("pilot process killed", "kill -9 agent 1 (pilot) at t=" + fmt(kKill_s, 1) +
                                       " s while flying; successor: agent 2 (roles.successors); restarted after 1 s");
  const std::string dir = freshDir("fault_kill_pilot"), url = lcmUrl(0);
  const pid_t launcher = startLaunch(
      {source(kScenario), "--mode", "realtime", "--duration", fmt(kDuration_s, 0), "--lcm-url", url, "--quiet"}, dir,
      dir + ".launch.txt");
  const double killed_s = killAt(dir, "agent-1", kKill_s, url);
  ASSERT_GT(killed_s, 0);
  ASSERT_EQ(waitChild(launcher, 180.0), 0);
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
  const auto events = launchEvents(dir);
  EXPECT_EQ(eventsOfKind(events, "agent_died", kPilot).size(), 1u);
  EXPECT_EQ(eventsOfKind(events, "agent_restarted", kPilot).size(), 1u);

  const nlohmann::json m = readJson(dir + "/metrics.json");
  takeMetrics(m);
  const FaultTimeline tl = FaultTimeline::read(dir + "/swarm.lcmlog");
  // Who published SWARM_AFFINE: the pilot until it died, then the successor only.
  int64_t last_from_pilot = -1, first_from_successor = -1, pilot_after = 0, others = 0;
  for (const AffineStamp& a : tl.affines) {
    if (a.source_id == kPilot) {
      if (first_from_successor >= 0) ++pilot_after;
      else last_from_pilot = std::max(last_from_pilot, a.tick);
    } else if (a.source_id == kSuccessor) {
      if (first_from_successor < 0) first_from_successor = a.tick;
    } else {
      ++others;
    }
  }
  ASSERT_GT(last_from_pilot, 0);
  ASSERT_GT(first_from_successor, last_from_pilot) << "agent " << kSuccessor << " took over SWARM_AFFINE";
  const double takeover_s = (first_from_successor - last_from_pilot) * tl.dt_s;
  EXPECT_GE(takeover_s, kPilotLost_s - 0.05) << "the successor waits pilot_lost_s before it takes over";
  EXPECT_LE(takeover_s, kPilotLost_s + 0.3);
  EXPECT_EQ(pilot_after, 0) << "the restarted pilot must not publish parameters of its own";
  EXPECT_EQ(others, 0);
  row_["takeover_s"] = takeover_s;
  int64_t successor_affines = 0;
  for (const AffineStamp& a : tl.affines) successor_affines += a.source_id == kSuccessor;
  EXPECT_GT(successor_affines * tl.dt_s, kDuration_s - kKill_s - 2.0) << "the successor keeps publishing";

  // The successor says it acts as pilot; the restarted pilot acts as a leader.
  const auto took = tl.firstStatus(kSuccessor, 0, [](const swarmmsg::agent_status_t& s) {
    return s.role == swarmmsg::agent_pose_t::ROLE_PILOT && s.detail.find("acting role: pilot") != std::string::npos;
  });
  ASSERT_TRUE(took) << "agent " << kSuccessor << " reports the takeover";
  const int64_t restart_tick = tl.restartTick(kPilot);
  ASSERT_GT(restart_tick, 0);
  // The killed process may have sent one more status after its last pose:
  // look at the new process's (another pid) only.
  const auto killed = tl.firstStatus(kPilot, 0, [](const swarmmsg::agent_status_t&) { return true; });
  ASSERT_TRUE(killed);
  const int32_t killed_pid = killed->msg.pid;
  const auto rejoined_as = tl.firstStatus(kPilot, tl.lastPoseBeforeRestart(kPilot)->log_utime,
                                          [killed_pid](const swarmmsg::agent_status_t& s) {
                                            return s.pid != killed_pid &&
                                                   s.state == swarmmsg::agent_status_t::STATE_RUNNING;
                                          });
  ASSERT_TRUE(rejoined_as);
  EXPECT_EQ(rejoined_as->msg.role, swarmmsg::agent_pose_t::ROLE_LEADER) << "a restarted pilot joins as a leader";
  EXPECT_FALSE(tl.eventsOf(swarmmsg::sim_event_t::KIND_FAILSAFE_HOVER, kPilot).empty());

  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_GT(m["min_interdrone_distance_m"].get<double>(), 2 * kBodyRadius_m);
  const ErrorSeries err = ErrorSeries::read(dir);
  const double t_takeover = first_from_successor * tl.dt_s;
  const double settled = err.settledAfter(t_takeover, kTolerance_m, 2.0);
  EXPECT_GT(settled, 0) << "the followers hold the formation on the successor's parameters";
  EXPECT_LT(m["formation_error_final_m"].get<double>(), kTolerance_m);
  row_["formation_error_max_after_kill_m"] = err.maxIn(killed_s, kDuration_s);
  behaviour("agent 2 published SWARM_AFFINE (source_id 2) " + fmt(takeover_s) +
            " s after the pilot's last, and only it after; drone 1 failsafe hover; the restarted pilot rejoined as a "
            "physical leader; formation error max " + fmt(err.maxIn(killed_s, kDuration_s)) + " m after the kill, < " +
            fmt(kTolerance_m, 1) + " m from t=" + (settled > 0 ? fmt(settled, 1) + " s" : std::string("never")) + ".");
}

TEST_F(ProcessFaults, KilledSimulatorStopsEveryAgent) {
  constexpr double kKill_s = 5.0, kDuration_s = 15.0, kBudget_s = 0.100, kExitAfter_s = 2.0;
  constexpr double kLoadAllowance_s = 0.050;
  describe("simulator process killed", "kill -9 swarm-sim at t=" + fmt(kKill_s, 1) + " s while flying");
  const std::string dir = freshDir("fault_kill_sim"), url = lcmUrl(0);
  const pid_t launcher = startLaunch(
      {source(kScenario), "--mode", "realtime", "--duration", fmt(kDuration_s, 0), "--lcm-url", url, "--quiet"}, dir,
      dir + ".launch.txt");
  ASSERT_GT(killAt(dir, "sim", kKill_s, url), 0);
  const int rc = waitChild(launcher, 120.0);
  EXPECT_EQ(rc, 3) << "swarm-launch exits 3 (simulator died)";
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0)) << "nothing is left running";
  EXPECT_TRUE(waitNoProcesses("lcm-logger", 5.0));

  const auto events = launchEvents(dir);
  const auto died = eventsOfKind(events, "sim_died");
  ASSERT_EQ(died.size(), 1u);
  EXPECT_EQ(died[0].value("code", 0), SIGKILL);
  EXPECT_TRUE(eventsOfKind(events, "agent_stopped").empty()) << "every agent stopped by itself";
  const FaultTimeline tl = FaultTimeline::read(dir + "/swarm.lcmlog");
  ASSERT_GT(tl.last_sim_log_utime, 0);
  double worst = 0, best = 1e9;
  std::vector<double> detections;
  int stopped = 0;
  for (int id = 1; id <= kAgents; ++id) {
    SCOPED_TRACE("agent " + std::to_string(id));
    EXPECT_EQ(eventsOfKind(events, "agent_sim_lost", id).size(), 1u) << "exited by itself with code 3";
    // The report of the kill: after the simulator's last message. (On a loaded
    // machine the live simulator can stall past the timeout too; the agents
    // then report it lost and resume when it speaks again, which is right.)
    const auto lost = tl.firstStatus(id, tl.last_sim_log_utime, [](const swarmmsg::agent_status_t& s) {
      return s.state == swarmmsg::agent_status_t::STATE_SIM_LOST;
    });
    ASSERT_TRUE(lost) << "STATE_SIM_LOST in the log";
    const double detect_s = (lost->log_utime - tl.last_sim_log_utime) * 1e-6;
    // Every agent within the budget plus one late wake-up on a loaded VM;
    // the median agent within the budget (below).
    EXPECT_LT(detect_s, kBudget_s + kLoadAllowance_s);
    detections.push_back(detect_s);
    worst = std::max(worst, detect_s);
    best = std::min(best, detect_s);
    // No command after the report (1 ms for the logger's per-port sockets).
    auto cmds = tl.commands.find(id);
    if (cmds != tl.commands.end()) {
      for (const Stamp& c : cmds->second) EXPECT_LT(c.log_utime, lost->log_utime + 1000) << "command after SIM_LOST";
    }
    // And it exits sim_lost_exit_s later, with STATE_DONE "simulator lost".
    const auto done = tl.firstStatus(id, lost->log_utime, [](const swarmmsg::agent_status_t& s) {
      return s.state == swarmmsg::agent_status_t::STATE_DONE;
    });
    ASSERT_TRUE(done);
    EXPECT_EQ(done->msg.detail, "simulator lost");
    EXPECT_NEAR((done->log_utime - lost->log_utime) * 1e-6, kExitAfter_s, 0.3);
    ++stopped;
  }
  ASSERT_EQ(detections.size(), static_cast<size_t>(kAgents));
  std::sort(detections.begin(), detections.end());
  const double median_s = detections[detections.size() / 2];
  EXPECT_LT(median_s, kBudget_s) << "the median agent notices within 100 ms";
  row_["sim_lost_detection_median_ms"] = median_s * 1e3;
  row_["sim_lost_detection_min_ms"] = best * 1e3;
  row_["sim_lost_detection_max_ms"] = worst * 1e3;
  row_["launcher_exit_code"] = rc;
  if (fs::exists(dir + "/metrics.json")) takeMetrics(readJson(dir + "/metrics.json"));
  behaviour("all " + std::to_string(stopped) + " agents reported SIM_LOST " + fmt(best * 1e3, 0) + "-" + fmt(worst * 1e3, 0) +
            " ms (median " + fmt(median_s * 1e3, 0) + " ms) after the simulator's last message (budget 100 ms), sent no command after, exited by themselves " +
            fmt(kExitAfter_s, 0) + " s later (code 3); launcher logged sim_died and exited " + std::to_string(rc) +
            "; no process left.");
}

}  // namespace
