// Network faults on the real system in real time (the faults act on wall
// time), from the first packet on:
//
//  - loss 5% and 20%: nftables `numgen random` in this test's namespace drops
//    that share of every multicast packet any process sends (the kernel's
//    random numbers: the one unseeded source here, so these rows vary a
//    little from run to run; the relay rows are seeded);
//  - delay with jitter, duplication, reordering, and 10% loss with 20 ms
//    delay: the simulator and every agent run in namespaces of their own
//    (tools/netfault/netns.sh star) joined only by swarm-netfault, which
//    applies seeded faults on every directed link between two agents. The
//    links to and from the simulator are clean: it stands in for each
//    drone's own sensors and flight controller, which sit on board, wired to
//    the agent, not across the network (nftables loss above does hit them).
//    The logger stays in this namespace on clean links, so the log holds
//    what was published.
//
// Every row: no collisions. Up to 10% loss and 20 ms delay (and duplication,
// reordering): the formation converges and ends under tolerance. 20% loss and
// 50 ms delay are reported with what the swarm did.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "child_process.hpp"
#include "fault_support.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace swarm::faulttest;
using namespace swarm::systest;  // freshDir, runLaunch, startLaunch, waitChild, ...

namespace {

constexpr double kDuration_s = 15.0;

struct RelayFaults {
  double loss = 0, delay_ms = 0, jitter_ms = 0, duplicate = 0, reorder = 0;
};

class NetworkFaults : public FaultTest {
 protected:
  /// Runs the scenario in real time in this namespace; returns metrics.json.
  nlohmann::json flyHere(const std::string& dir, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{source(kScenario), "--mode", "realtime", "--duration", fmt(kDuration_s, 0),
                                  "--lcm-url", lcmUrl(0), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runLaunch(args, dir, 180.0);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    // (The relay, swarm-netfault, runs on until the test stops it.)
    for (const char* p : {"swarm-launch", "swarm-sim", "swarm-agent", "lcm-logger"})
      EXPECT_TRUE(waitNoProcesses(p, 5.0)) << p << " left running";
    return fs::exists(dir + "/metrics.json") ? readJson(dir + "/metrics.json") : nlohmann::json::object();
  }

  /// nftables loss of `percent` in this namespace; the row records what the rule counted.
  nlohmann::json flyWithNftLoss(const std::string& name, int percent) {
    describe("packet loss " + std::to_string(percent) + "%",
             "nftables numgen random: " + std::to_string(percent) + "% of all multicast packets dropped at the sender");
    const std::string dir = freshDir(name);
    EXPECT_EQ(sh(netnsScript() + " loss " + std::to_string(percent)), 0);
    const nlohmann::json m = flyHere(dir);
    const std::string counters = shOutput(netnsScript() + " loss-counters");
    long long sent = 0, dropped = 0;
    EXPECT_EQ(std::sscanf(counters.c_str(), "sent %lld dropped %lld", &sent, &dropped), 2) << counters;
    EXPECT_GT(sent, 10000) << "the rule saw the run's traffic";
    const double share = sent > 0 ? static_cast<double>(dropped) / sent : 0;
    EXPECT_NEAR(share, percent / 100.0, 0.01 + 0.1 * percent / 100.0) << counters;
    row_["injected"] = row_["injected"].get<std::string>() + " (measured: " + std::to_string(dropped) + " of " +
                       std::to_string(sent) + ", " + fmt(share * 100, 1) + "%)";
    row_["packets_sent"] = sent;
    row_["packets_dropped"] = dropped;
    return m;
  }

  /// The simulator and each agent in a namespace of its own, joined by the relay.
  nlohmann::json flyThroughRelay(const std::string& name, const RelayFaults& f, uint64_t seed, nlohmann::json* stats) {
    const std::string dir = freshDir(name), url = lcmUrl(0);
    std::string names = "sim";
    for (int i = 0; i < kAgents; ++i) names += " host-" + std::to_string(i);
    EXPECT_EQ(sh(netnsScript() + " star " + names), 0);
    const std::string relay_stats = dir + "/relay.json", ready = dir + "/relay.ready";
    // Niced: the relay is the network; its own scheduling stalls on this
    // shared machine would be faults nobody asked for.
    std::string cmd = "nice -n -10 " + binary("swarm-netfault") + " --lcm-url '" + url + "' --clean-ns self --clean-ns sim --seed " + std::to_string(seed) +
                      " --loss " + std::to_string(f.loss) + " --delay-ms " + std::to_string(f.delay_ms) + " --jitter-ms " +
                      std::to_string(f.jitter_ms) + " --duplicate " + std::to_string(f.duplicate) + " --reorder " +
                      std::to_string(f.reorder) + " --stats " + relay_stats + " --ready-file " + ready;
    for (int i = 0; i < kAgents; ++i) cmd += " --ns host-" + std::to_string(i);
    row_["relay_command"] = cmd;
    swarm::process::SpawnOptions relay_opt;
    relay_opt.stderr_path = dir + "/relay.log";
    const pid_t relay = swarm::process::spawn({"bash", "-c", "exec " + cmd}, relay_opt);
    for (int i = 0; i < 200 && !fs::exists(ready); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_TRUE(fs::exists(ready)) << "the relay did not start (see " << dir << "/relay.log)";
    const nlohmann::json m =
        flyHere(dir, {"--hosts", std::to_string(kAgents), "--host-prefix", "host-", "--sim-netns", "sim"});
    kill(relay, SIGTERM);
    swarm::systest::waitChild(relay, 10.0);
    *stats = fs::exists(relay_stats) ? readJson(relay_stats) : nlohmann::json::object();
    EXPECT_FALSE(stats->empty()) << "relay counters";
    return m;
  }

  /// What the relay did, into the row and checked against what was asked.
  void checkRelay(const nlohmann::json& stats, const RelayFaults& f) {
    ASSERT_TRUE(stats.contains("faulty_links"));
    const nlohmann::json& l = stats["faulty_links"];
    const double offered = l["offered"].get<double>();
    ASSERT_GT(offered, 10000) << "the relay carried the run's traffic";
    row_["relay"] = l;
    const double dropped = l["dropped"].get<double>() / offered, dup = l["duplicated"].get<double>() / offered,
                 held = l["held_for_reorder"].get<double>() / offered;
    EXPECT_NEAR(dropped, f.loss, 0.01 + 0.1 * f.loss);
    EXPECT_NEAR(dup, f.duplicate, 0.01 + 0.1 * f.duplicate);
    EXPECT_NEAR(held, f.reorder, 0.01 + 0.1 * f.reorder);
    if (f.delay_ms > 0) {
      EXPECT_NEAR(l["delay_mean_ms"].get<double>(), f.delay_ms, 1.5 + 0.05 * f.delay_ms);
    }
    if (f.reorder > 0) {
      EXPECT_GT(l["overtaken"].get<double>(), 0.5 * f.reorder * offered) << "packets overtook";
    } else {
      EXPECT_EQ(l["overtaken"].get<int64_t>(), 0) << "without reordering the relay keeps each link's order";
    }
    std::string what = fmt(100 * dropped, 1) + "% dropped, " + fmt(100 * dup, 1) + "% duplicated, " + fmt(100 * held, 1) +
                       "% held back, " + std::to_string(l["overtaken"].get<int64_t>()) + " overtaken, delay mean " +
                       fmt(l["delay_mean_ms"].get<double>(), 1) + " ms max " + fmt(l["delay_max_ms"].get<double>(), 1) +
                       " ms over " + std::to_string(static_cast<int64_t>(offered)) + " packet-links";
    row_["injected"] = row_["injected"].get<std::string>() + " (relay: " + what + ")";
  }

  /// One relay row: fly through the relay with `f` (seeded), check what the
  /// relay did against `f`, judge the swarm.
  void relayCase(const std::string& fault, const std::string& what, const std::string& dir_name, const RelayFaults& f,
                 uint64_t seed, bool must_converge) {
    describe(fault, "seeded relay on every link between two agents: " + what);
    nlohmann::json stats;
    const nlohmann::json m = flyThroughRelay(dir_name, f, seed, &stats);
    checkRelay(stats, f);
    judge(m, must_converge);
  }

  /// A count of the row; -1 when the run gave none (so a bound on it fails).
  int64_t rowCount(const char* key) const {
    return row_.contains(key) && row_[key].is_number_integer() ? row_[key].get<int64_t>() : -1;
  }

  /// The swarm's side: safe always; converged when the fault is within spec.
  void judge(const nlohmann::json& m, bool must_converge) {
    ASSERT_TRUE(m.contains("collisions")) << "no metrics";
    takeMetrics(m);
    EXPECT_EQ(m["collisions"].get<int>(), 0);
    EXPECT_GT(m["min_interdrone_distance_m"].get<double>(), 2 * kBodyRadius_m);
    const bool converged = !m["convergence_time_s"].is_null();
    const double final_m = m["formation_error_final_m"].is_null() ? 1e9 : m["formation_error_final_m"].get<double>();
    if (must_converge) {
      EXPECT_TRUE(converged) << "the formation converges";
      EXPECT_LT(final_m, kTolerance_m);
    }
    const auto& d = m["messages_dropped_detail"];
    behaviour(std::string(converged ? "converged at t=" + fmt(m["convergence_time_s"].get<double>(), 1) + " s"
                                    : "did not converge") +
              ", final formation error " + fmt(final_m, 3) + " m (tolerance " + fmt(kTolerance_m, 1) +
              "), closest pair " + fmt(m["min_interdrone_distance_m"].get<double>()) + " m, failsafes " +
              std::to_string(m.value("failsafe_events", 0)) + "; agents counted " +
              std::to_string(d.value("agents_msgs_lost", 0)) + " neighbour poses lost, " +
              std::to_string(m["messages_late_detail"].value("agents_msgs_late", 0)) + " late, " +
              std::to_string(m["messages_duplicate_detail"].value("agents_msgs_duplicate", 0)) +
              " duplicate; simulator " + std::to_string(d.value("sim_commands_lost", 0)) + " commands lost.");
  }
};

TEST_F(NetworkFaults, Loss5Percent) { judge(flyWithNftLoss("fault_loss5", 5), true); }

TEST_F(NetworkFaults, Loss20Percent) { judge(flyWithNftLoss("fault_loss20", 20), false); }

TEST_F(NetworkFaults, Delay20msJitter) {
  relayCase("delay 20 ms with jitter", "20 ms +- 5 ms one way, order kept", "fault_delay20", {0, 20, 5, 0, 0}, 20, true);
}

TEST_F(NetworkFaults, Delay50msJitter) {
  relayCase("delay 50 ms with jitter", "50 ms +- 10 ms one way, order kept", "fault_delay50", {0, 50, 10, 0, 0}, 50, false);
}

TEST_F(NetworkFaults, Duplication) {
  relayCase("duplication", "10% of packets delivered twice", "fault_duplicate", {0, 0, 0, 0.10, 0}, 11, true);
  // Duplicates are counted as such, never as lost (the relay drops nothing).
  EXPECT_EQ(rowCount("messages_dropped"), 0) << row_.dump();
  EXPECT_GT(rowCount("messages_duplicate"), 0) << "the agents saw the duplicated poses";
}

TEST_F(NetworkFaults, Reordering) {
  relayCase("reordering", "10% of packets held 15 ms so later ones overtake", "fault_reorder", {0, 0, 0, 0, 0.10}, 12,
            true);
  // 0% loss injected: a pose overtaken by a later one is late, not lost.
  EXPECT_EQ(rowCount("messages_dropped"), 0) << row_.dump();
  EXPECT_GT(rowCount("messages_late"), 0) << "the agents saw the overtaken poses";
}

TEST_F(NetworkFaults, Loss10PercentDelay20ms) {
  relayCase("loss 10% + delay 20 ms", "10% loss, 20 ms +- 5 ms", "fault_loss10_delay20", {0.10, 20, 5, 0, 0}, 1020, true);
}

}  // namespace
