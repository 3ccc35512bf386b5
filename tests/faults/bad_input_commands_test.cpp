// Bad commands (issue 9, item 4): commands with NaN/inf numbers, values out of
// range (thrust, attitude, yaw rate, mode, far-future ticks), wrong ids,
// garbage, and replays of old commands (stale ticks and sequence numbers),
// sent onto every drone's command channel during a lockstep flight.
//
// Checks: the simulator refuses and counts every one; it applies exactly as
// many commands as in the same flight without them; and the physics never
// sees one: every drone state of the flight is bit for bit the clean flight's,
// no drone goes to failsafe, the formation converges.
#include <gtest/gtest.h>

#include "bad_input_support.hpp"
#include "fault_support.hpp"
#include "run_helpers.hpp"

namespace swarm::badinput {
namespace {

using faulttest::FaultTest;

constexpr int64_t kCommands = 10000;

class BadCommands : public FaultTest {};

TEST_F(BadCommands, NeverReachThePhysics) {
  describe("bad commands",
           "10,000 commands for the 5 drones: NaN/inf fields, thrust/attitude/yaw rate/mode out of range, "
           "far-future ticks, wrong ids, garbage, replays of old commands; lockstep");
  const std::string scenario = systest::source(faulttest::kScenario);
  const std::vector<std::string> flight = {scenario, "--mode", "lockstep", "--duration", "20", "--end-on-agent-death"};

  const std::string clean = systest::freshDir("bad_commands_clean");
  std::vector<std::string> clean_args = flight;
  clean_args.push_back("--no-report");
  const systest::RunResult c = systest::runLaunch(clean_args, clean, 120);
  ASSERT_EQ(c.exit_code, 0) << c.output;

  const std::string dir = systest::freshDir("bad_commands");
  int launch_exit = -1;
  const InjectRun inj = flyWithInjection(
      flight,
      {"--scenario", scenario, "--channels", "CMD", "--classes", "non-finite,out-of-range,replay,wrong-id,garbage",
       "--count", std::to_string(kCommands), "--per-tick", "6", "--start-tick", "50", "--seed", "4242", "--quiet"},
      dir, &launch_exit);
  ASSERT_EQ(launch_exit, 0) << readText(dir + ".launch.txt");
  ASSERT_EQ(inj.exit_code, 0) << inj.output;
  ASSERT_EQ(inj.summary.value("sent", int64_t{0}), kCommands) << inj.output;
  for (const char* cls : {"non-finite", "out-of-range", "replay", "wrong-id", "garbage"})
    EXPECT_GT(inj.summary["per_class"].value(cls, int64_t{0}), 1000) << cls;
  std::cerr << inj.output;

  const std::string own = dir + "/without_injected.lcmlog";
  EXPECT_EQ(withoutInjected(dir + "/swarm.lcmlog", inj.record, own), kCommands);
  const FinalCounters bad = finalCounters(own), ok = finalCounters(clean + "/swarm.lcmlog");
  ASSERT_TRUE(bad.sim_seen && ok.sim_seen);
  const int64_t refused = bad.sim.commands_rejected + bad.sim.msgs_rejected;
  EXPECT_EQ(refused, kCommands) << "commands_rejected " << bad.sim.commands_rejected << ", msgs_rejected "
                                << bad.sim.msgs_rejected;
  EXPECT_EQ(bad.sim.commands_applied, ok.sim.commands_applied) << "not one bad command was applied";
  EXPECT_EQ(ok.sim.commands_rejected + ok.sim.msgs_rejected, 0);

  const std::vector<std::string> kinds = {"SENSE", "CMD", "POSE"};
  const std::string diff = firstDifference(payloadsByChannel(clean + "/swarm.lcmlog", kinds), payloadsByChannel(own, kinds));
  EXPECT_EQ(diff, "") << "the physics saw a bad command";

  const nlohmann::json m = report(own, dir + "/report");
  expectUnharmed(m, refused);
  EXPECT_EQ(m["failsafe_events"].get<int>(), 0) << "every drone flew on";
  behaviour("The simulator refused and counted all " + std::to_string(refused) +
            " (commands_rejected " + std::to_string(bad.sim.commands_rejected) + ", undecodable " +
            std::to_string(bad.sim.msgs_rejected) + ") and applied exactly the clean flight's " +
            std::to_string(bad.sim.commands_applied) + " commands; every drone state is bit for bit the clean " +
            "flight's (" + (diff.empty() ? "identical" : "DIFFERS: " + diff) + "); no failsafe.");
}

}  // namespace
}  // namespace swarm::badinput
