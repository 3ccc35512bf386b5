// Bad input (issue 9, item 4): 100,000 random and mutated messages onto every
// channel of a lockstep flight of the paper's 7 agents.
//
// Checks: no process crashes (the launcher ends the run if one dies) and each
// runs to the end; every injected message reaches the log (the logger lost
// none) and each process refused exactly the injected messages it hears
// (its final msgs_rejected, the simulator's msgs_rejected + commands_rejected,
// against swarm-inject's own count per channel and class), less at most the
// datagrams the kernel dropped at it (its own SO_RXQ_OVFL count); and the flight is
// unaffected: with the injected messages taken back out of the log, every
// state, pose, command and affine message is bit for bit the one of the same
// flight without them (lockstep runs are deterministic), so the formation
// converges as in the clean run, with no collision.
#include <filesystem>

#include <gtest/gtest.h>

#include "bad_input_support.hpp"
#include "bridge/publish_report.hpp"
#include "fault_support.hpp"
#include "run_helpers.hpp"

namespace swarm::badinput {
namespace {

using faulttest::FaultTest;

constexpr int64_t kMessages = 100000;
// Injected per simulator tick from tick 50 on: 100,000 within 50 s of
// simulated time if swarm-inject keeps up. A lockstep flight can run faster
// than one injector publishes (measured: ~10,500 messages/s from the
// injector against a flight of ~1,160 ticks/s, so the 100,000 needed ~9.5 s
// while a 100 s flight lasted 8.6 s), so the budget carries over and the
// flight is 200 s (20,000 ticks): twice the wall time the injector needs at
// the measured rates, whichever of the two a loaded machine slows more.
constexpr int kPerTick = 20;
constexpr const char* kDuration = "200";
const std::vector<std::string> kCompared = {"SENSE", "POSE", "CMD", "AFFINE"};

class BadInputSoak : public FaultTest {};

// Datagrams the kernel dropped at a process because its socket buffer was
// full, as the process measured them (its exit report, DIR/published/<process>-<n>.json).
int64_t kernelDropped(const std::string& dir, const std::string& process) {
  int64_t n = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir + "/published"))
    if (f.path().filename().string().rfind(process + "-", 0) == 0)
      n += swarm::bridge::readPublishReport(f.path().string()).kernel_dropped;
  return n;
}

TEST_F(BadInputSoak, HundredThousandMessagesOnEveryChannelLeaveTheFlightUnchanged) {
  describe("bad input: 100,000 messages",
           "100,000 random and mutated messages on every channel (valid fingerprints with garbage bodies, random "
           "bytes, other types, truncated, padded, huge, NaN/inf, wrong ids, out-of-range commands, replays, "
           "foreign-key envelopes), 20 per tick, lockstep");
  const std::string scenario = systest::source(faulttest::kScenario);
  // No report from the launcher: the test reports the log without the
  // injected messages itself (below).
  const std::vector<std::string> flight = {scenario, "--mode", "lockstep", "--duration", kDuration,
                                           "--end-on-agent-death", "--no-report"};

  // The same flight without injection: what "unaffected" means.
  const std::string clean = systest::freshDir("bad_input_soak_clean");
  const systest::RunResult c = systest::runLaunch(flight, clean, 200);
  ASSERT_EQ(c.exit_code, 0) << c.output;

  const std::string dir = systest::freshDir("bad_input_soak");
  int launch_exit = -1;
  const InjectRun inj = flyWithInjection(
      flight,
      {"--scenario", scenario, "--count", std::to_string(kMessages), "--per-tick", std::to_string(kPerTick),
       "--start-tick", "50", "--seed", "20240917", "--quiet"},
      dir, &launch_exit, 200);
  ASSERT_EQ(launch_exit, 0) << "a process died or the run failed: " << readText(dir + ".launch.txt");
  ASSERT_EQ(inj.exit_code, 0) << inj.output;
  ASSERT_EQ(inj.summary.value("sent", int64_t{0}), kMessages) << inj.output;
  EXPECT_EQ(inj.summary.value("publish_failed", int64_t{-1}), 0);
  std::cerr << inj.output;

  // Every injected message is in the log; take them back out.
  const std::string own = dir + "/without_injected.lcmlog";
  EXPECT_EQ(withoutInjected(dir + "/swarm.lcmlog", inj.record, own), kMessages)
      << "the log lacks some injected messages";

  // Each process lived through the injection and on (its last status in the
  // log is after the last injected message, so its counters hold them all).
  const int64_t last_injected_tick = inj.summary.value("last_tick", int64_t{-1});
  const scenario::ScenarioSpec spec = scenario::loadScenario(scenario);
  const FinalCounters counters = finalCounters(own);
  ASSERT_TRUE(counters.sim_seen);
  EXPECT_GT(counters.sim.tick, last_injected_tick + 100) << "the simulator's last status in the log";
  for (int id : spec.allIds()) {
    ASSERT_TRUE(counters.agents.count(id)) << "agent " << id;
    const auto& a = counters.agents.at(id);
    EXPECT_TRUE(a.state == swarmmsg::agent_status_t::STATE_RUNNING || a.state == swarmmsg::agent_status_t::STATE_DONE)
        << "agent " << id << " state " << int(a.state);
    EXPECT_GT(a.utime, (last_injected_tick + 100) * 10000) << "agent " << id << "'s last status in the log";
  }
  const auto subs = subscriptions(spec);
  const auto expected = expectedRejections(subs, inj.summary, spec.roles.pilot_id);
  const auto actual = actualRejections(counters);
  const FinalCounters clean_counters = finalCounters(clean + "/swarm.lcmlog");
  for (const auto& [process, n] : actualRejections(clean_counters))
    EXPECT_EQ(n, 0) << process << " refuses nothing in a clean flight";
  int64_t rejected = 0, heard = 0, kernel_dropped = 0;
  for (const auto& [process, n] : expected) {
    ASSERT_TRUE(actual.count(process)) << process;
    // Every injected message a process reads is refused and counted; one the
    // kernel dropped before it could be read (a full socket buffer on a busy
    // machine) is counted there instead, by the process itself.
    const int64_t dropped = kernelDropped(dir, process);
    EXPECT_LE(actual.at(process), n) << process << " refused more than the injected messages it hears";
    EXPECT_GE(actual.at(process), n - dropped) << process << " refused " << actual.at(process) << " of the " << n
                                               << " injected messages it must refuse (kernel dropped " << dropped
                                               << " datagrams at it)";
    rejected += actual.at(process);
    heard += n;
    kernel_dropped += dropped;
  }
  EXPECT_GT(heard, kMessages / 2) << "most messages went to channels a process hears";
  std::cerr << "refused per process: " << describeCounts(actual) << "\n";

  // The flight is the clean flight, message for message, over what both logs
  // hold (see firstDifferenceInCommonPrefix), which must reach well past the
  // injection.
  size_t compared = 0;
  const std::string diff = firstDifferenceInCommonPrefix(payloadsByChannel(clean + "/swarm.lcmlog", kCompared),
                                                         payloadsByChannel(own, kCompared), &compared);
  EXPECT_EQ(diff, "") << "the flight with injected messages differs from the clean flight";
  EXPECT_GT(static_cast<int64_t>(compared), last_injected_tick + 100) << "messages compared per channel";

  const nlohmann::json m = report(own, dir + "/report");
  expectUnharmed(m, rejected);
  ASSERT_FALSE(m["convergence_time_s"].is_null());
  behaviour("No process crashed; every process refused and counted the injected messages it hears (" +
            std::to_string(rejected) + " of " + std::to_string(heard) + "; the kernel dropped " +
            std::to_string(kernel_dropped) + " datagrams at full socket buffers: " + describeCounts(actual) +
            "); the flight is bit for bit the clean flight over its first " + std::to_string(compared) + " ticks (" +
            (diff.empty() ? "identical" : "DIFFERS: " + diff) +
            "), converged at " + faulttest::fmt(m["convergence_time_s"].get<double>()) + " s.");
}

}  // namespace
}  // namespace swarm::badinput
