// Who may command a drone (issue 9, item 6). LCM multicast has no
// authentication; config/scenarios/signed_lan.yaml signs poses, commands and
// affine parameters with a shared key (HMAC-SHA256, libsodium) and replay
// protection.
//
// Signing.ForgedUnsignedAndReplayedMessagesAreRefusedAndCounted: during a
// signed flight, forged LAND commands for drone I (unsigned, and signed with
// a foreign key), forged poses and affine parameters, and replays of captured
// signed messages: every process refuses and counts exactly those it hears,
// drone I never obeys one (every state of the flight is bit for bit the
// unsigned clean flight's), and the signed flight converges.
//
// Signing.WithoutSigningAForgedCommandTakesOverTheDrone: the control. The
// same forged commands on the unsigned flight are obeyed (drone I lands):
// what the first test shows signing prevents, and proof that its check can fail.
#include <gtest/gtest.h>

#include "bad_input_support.hpp"
#include "bridge/channels.hpp"
#include "fault_support.hpp"
#include "log_reader.hpp"
#include "run_helpers.hpp"
#include "swarmmsg/drone_sense_t.hpp"

namespace swarm::badinput {
namespace {

using faulttest::FaultTest;

constexpr int kDroneI = 4;  // a follower
constexpr const char* kSigned = "config/scenarios/signed_lan.yaml";

struct DroneTrack {
  int ticks = 0;
  int landing_ticks = 0;    // in MODE_FAILSAFE_LAND or MODE_LANDED
  double min_z_after = 1e9; // [m] lowest altitude after `after_tick`
  double z_at = -1;         // [m] altitude at `after_tick`
};

DroneTrack track(const std::string& log, int id, int64_t after_tick) {
  DroneTrack t;
  logio::LogReader in(log);
  logio::LogEvent ev;
  while (in.next(ev)) {
    if (ev.channel != bridge::senseChannel(id)) continue;
    swarmmsg::drone_sense_t m;
    if (m.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) != static_cast<int>(ev.data.size())) continue;
    ++t.ticks;
    if (m.tick == after_tick) t.z_at = m.state.p_W[2];
    if (m.tick <= after_tick) continue;
    t.landing_ticks += m.state.mode == swarmmsg::drone_state_t::MODE_FAILSAFE_LAND ||
                       m.state.mode == swarmmsg::drone_state_t::MODE_LANDED;
    t.min_z_after = std::min(t.min_z_after, m.state.p_W[2]);
  }
  return t;
}

class Signing : public FaultTest {};

TEST_F(Signing, ForgedUnsignedAndReplayedMessagesAreRefusedAndCounted) {
  describe("signing: forged, unsigned, replayed",
           "on a signed flight: forged LAND commands for drone 4 (unsigned and foreign-key signed), forged poses "
           "and affine parameters, replayed signed messages; lockstep");
  const std::vector<std::string> common = {"--mode", "lockstep", "--duration", "20", "--end-on-agent-death"};

  // The unsigned clean flight: signing must change nothing in it.
  const std::string clean = systest::freshDir("signing_clean");
  std::vector<std::string> clean_args = {systest::source(faulttest::kScenario)};
  clean_args.insert(clean_args.end(), common.begin(), common.end());
  clean_args.push_back("--no-report");
  const systest::RunResult c = systest::runLaunch(clean_args, clean, 120);
  ASSERT_EQ(c.exit_code, 0) << c.output;

  const std::string scenario = systest::source(kSigned);
  const std::string dir = systest::freshDir("signing_attacked");
  std::vector<std::string> flight = {scenario};
  flight.insert(flight.end(), common.begin(), common.end());
  int launch_exit = -1;
  const InjectRun inj = flyWithInjection(
      flight,
      {"--scenario", scenario, "--channels", bridge::commandChannel(kDroneI) + ",POSE,AFFINE", "--classes",
       "forge,forged-envelope,replay", "--count", "3000", "--per-tick", "2", "--start-tick", "50", "--seed", "77",
       "--quiet"},
      dir, &launch_exit);
  ASSERT_EQ(launch_exit, 0) << readText(dir + ".launch.txt");
  ASSERT_EQ(inj.exit_code, 0) << inj.output;
  for (const char* cls : {"forge", "forged-envelope", "replay"})
    EXPECT_GT(inj.summary["per_class"].value(cls, int64_t{0}), 500) << cls;
  const int64_t on_cmd = [&] {
    int64_t n = 0;
    for (const auto& [cls, k] : inj.summary["per_channel"][bridge::commandChannel(kDroneI)].items()) n += k.get<int64_t>();
    return n;
  }();
  EXPECT_GT(on_cmd, 100);
  std::cerr << inj.output;

  const std::string own = dir + "/without_injected.lcmlog";
  EXPECT_EQ(withoutInjected(dir + "/swarm.lcmlog", inj.record, own), 3000);
  const scenario::ScenarioSpec spec = scenario::loadScenario(scenario);
  ASSERT_FALSE(spec.security.auth_key_file.empty());
  const std::set<std::string> signed_kinds(spec.security.signed_kinds.begin(), spec.security.signed_kinds.end());
  const FinalCounters counters = finalCounters(own);
  const auto expected = expectedRejections(subscriptions(spec), inj.summary, spec.roles.pilot_id, signed_kinds);
  const auto actual = actualRejections(counters);
  int64_t rejected = 0;
  for (const auto& [process, n] : expected) {
    ASSERT_TRUE(actual.count(process)) << process;
    EXPECT_EQ(actual.at(process), n) << process;
    rejected += actual.at(process);
  }
  EXPECT_GE(expected.at("sim"), on_cmd) << "the simulator hears drone " << kDroneI
                                        << "'s command channel (and, in lockstep, the virtual leaders' poses)";
  EXPECT_EQ(counters.sim.commands_rejected, 0) << "refused by the signature check, before any command check";
  EXPECT_EQ(counters.sim.msgs_rejected, expected.at("sim"));

  // Drone I never obeyed a forged command: the flight is the unsigned clean one.
  const std::vector<std::string> kinds = {"SENSE", "CMD", "POSE", "AFFINE"};
  const std::string diff = firstDifference(payloadsByChannel(clean + "/swarm.lcmlog", kinds), payloadsByChannel(own, kinds));
  EXPECT_EQ(diff, "");
  const DroneTrack t = track(own, kDroneI, 50);
  EXPECT_EQ(t.landing_ticks, 0) << "drone " << kDroneI << " obeyed a forged LAND";

  const nlohmann::json m = report(own, dir + "/report");
  expectUnharmed(m, rejected);
  ASSERT_FALSE(m["convergence_time_s"].is_null());
  behaviour("Every forged, unsigned or replayed message was refused and counted (" + describeCounts(actual) +
            "); drone " + std::to_string(kDroneI) + " refused all " + std::to_string(on_cmd) +
            " forged commands and flew on; the signed flight is bit for bit the unsigned clean flight (" +
            (diff.empty() ? "identical" : "DIFFERS: " + diff) + ").");
}

TEST_F(Signing, WithoutSigningAForgedCommandTakesOverTheDrone) {
  describe("control: forged command, no signing",
           "forged LAND commands for drone 4 on the unsigned flight, one per tick from t = 3 s; lockstep");
  const std::string scenario = systest::source(faulttest::kScenario);
  const std::string dir = systest::freshDir("signing_control");
  int launch_exit = -1;
  const InjectRun inj = flyWithInjection(
      {scenario, "--mode", "lockstep", "--duration", "20"},
      {"--scenario", scenario, "--channels", bridge::commandChannel(kDroneI), "--classes", "forge", "--count", "1500",
       "--per-tick", "1", "--start-tick", "300", "--seed", "77", "--quiet"},
      dir, &launch_exit);
  ASSERT_EQ(launch_exit, 0) << readText(dir + ".launch.txt");
  ASSERT_EQ(inj.exit_code, 0) << inj.output;
  const DroneTrack t = track(dir + "/swarm.lcmlog", kDroneI, 300);
  // How soon the first forgery wins over the agent's own commands depends on
  // where the injector's messages fall between lockstep ticks (983 and 1,154
  // of the 1,700 ticks after t = 3 s in two runs): ask for a landing, not a time.
  // Which of the agent's and the forger's commands of a tick comes last (and
  // is applied) depends on scheduling too: under CI's -j2 load the drone
  // once came down only to 0.87 m instead of landing. The forgeries
  // winning for 300 ticks and pulling it down is what this control shows.
  EXPECT_GT(t.landing_ticks, 300) << "without signing, drone " << kDroneI << " obeys forged LAND commands";
  ASSERT_GT(t.z_at, 0.5) << "drone " << kDroneI << " was flying when the forgeries began";
  EXPECT_LT(t.min_z_after, t.z_at - 0.5) << "and comes down";
  const nlohmann::json m = report(dir + "/swarm.lcmlog", dir + "/report");
  takeMetrics(m);
  behaviour("Without signing the forged LAND commands were obeyed: drone " + std::to_string(kDroneI) + " spent " +
            std::to_string(t.landing_ticks) + " ticks landing or landed (lowest " + faulttest::fmt(t.min_z_after) +
            " m). This is what signing prevents.");
}

}  // namespace
}  // namespace swarm::badinput
