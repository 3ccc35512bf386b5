// Nothing lost: the stock lcm-logger's log of a run holds every message the
// processes say they published. Each agent and the simulator count their own
// publishes (agent_status_t.msgs_sent / sim_status_t.msgs_sent, final count
// in their last status); the timing tool's audit (tools/timing/log_audit.hpp)
// compares them per publisher with what is in the log, looks for holes in
// every sequence, and adds the kernel's UDP receive-buffer drops in this
// namespace (the test's own: only the run's processes are in it).
//
// CI flies the scalable grid with kAgents agents in lockstep (every agent
// publishes every tick, the simulator waits for them: the same message load
// per simulated second as real time, without the timing). The second test
// flies 100 agent processes in real time on 2 cores: they must hold real
// time (real-time factor >= 0.99, at most 1% of deadlines missed counted
// strictly, no datagram dropped by the kernel), and the launcher's audit
// must say exactly what the log lacks, if anything.
#include <filesystem>

#include "fault_support.hpp"
#include "log_audit.hpp"
#include "run_helpers.hpp"
#include "run_log.hpp"
#include "udp_counters.hpp"

namespace fs = std::filesystem;
using namespace swarm::faulttest;
using namespace swarm::systest;  // freshDir, runLaunch, startLaunch, waitChild, ...

namespace {

constexpr int kAgents = 30;
constexpr double kDuration_s = 6.0;

class NothingLost : public FaultTest {};

TEST_F(NothingLost, LoggerHoldsEveryPublishedMessage) {
  describe("nothing lost (" + std::to_string(kAgents) + " agents)",
           "none: config/scenarios/scale_grid.yaml --agents " + std::to_string(kAgents) + ", lockstep, " +
               fmt(kDuration_s, 0) + " s, stock lcm-logger; published counts vs the log");
  const std::string dir = freshDir("fault_nothing_lost");
  const swarm::timing::UdpCounters before = swarm::timing::readUdpCounters();
  const auto r = runLaunch({source("config/scenarios/scale_grid.yaml"), "--agents", std::to_string(kAgents), "--mode",
                            "lockstep", "--duration", fmt(kDuration_s, 0), "--quiet"},
                           dir, 240.0);
  const swarm::timing::UdpCounters after = swarm::timing::readUdpCounters();
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const swarm::timing::RunLog log = swarm::timing::readRunLog(dir + "/swarm.lcmlog");
  std::vector<int> ids;
  for (int i = 1; i <= kAgents; ++i) ids.push_back(i);
  const swarm::timing::LogAudit a = swarm::timing::auditLog(log, ids, after - before);
  EXPECT_TRUE(log.damage.empty()) << log.damage;
  EXPECT_EQ(a.inexact_publishers, 0) << "every process ended cleanly with its final count";
  EXPECT_EQ(static_cast<int>(a.publishers.size()), kAgents + 1) << "the simulator and every agent";
  EXPECT_GT(a.reported, static_cast<int64_t>(kAgents * kDuration_s * 100)) << "at least a pose per agent and tick";
  EXPECT_EQ(a.missing, 0);
  EXPECT_EQ(a.seq_gaps, 0);
  ASSERT_TRUE(a.kernel.valid);
  EXPECT_EQ(a.kernel.rcvbuf_errors, 0) << "no datagram found a full receive buffer";
  EXPECT_EQ(a.kernel.in_errors, 0);
  std::string incomplete;
  for (const auto& p : a.publishers)
    if (p.missing() != 0 || p.seq_gaps != 0)
      incomplete += " " + p.name + " (" + std::to_string(p.logged) + " of " + std::to_string(p.reported) + ")";
  auto kinds = [](const swarm::timing::PublisherLog& p) {
    std::string out;
    for (const auto& [k, n] : p.per_kind) out += " " + k + "=" + std::to_string(n);
    return out;
  };
  EXPECT_TRUE(incomplete.empty()) << "incomplete publishers:" << incomplete << "; simulator's messages in the log:"
                                  << kinds(log.sim) << "; agent 1's:"
                                  << (log.agent_publishers.count(1) ? kinds(log.agent_publishers.at(1)) : "")
                                  << "; other channels " << log.other_messages << ", undecodable "
                                  << log.unattributed;
  EXPECT_TRUE(a.complete());

  // The launcher's own audit (exit reports per channel, tools/logio/
  // channel_audit.hpp) agrees: complete, and its published total is the
  // statuses' msgs_sent total counted another way.
  const nlohmann::json la = readJson(dir + "/log_audit.json");
  EXPECT_EQ(la["status"], "complete") << la.dump(1).substr(0, 4000);
  EXPECT_EQ(la["published"].get<int64_t>(), a.reported);
  EXPECT_EQ(la["logged"].get<int64_t>(), a.logged);

  // Safety and the report's counters from the run; its formation error is
  // left out of the row (a 6 s grid flight has not formed yet: not the point).
  if (fs::exists(dir + "/metrics.json")) {
    takeMetrics(readJson(dir + "/metrics.json"));
    row_["formation_error_final_m"] = nullptr;
  }
  row_["messages_reported"] = a.reported;
  row_["messages_logged"] = a.logged;
  row_["messages_missing"] = a.missing;
  row_["kernel_rcvbuf_errors"] = a.kernel.rcvbuf_errors;
  behaviour("the log holds " + std::to_string(a.logged) + " of the " + std::to_string(a.reported) +
            " messages the simulator and " + std::to_string(kAgents) + " agents reported publishing (" +
            std::to_string(a.missing) + " missing, " + std::to_string(a.seq_gaps) +
            " sequence holes); kernel UDP receive-buffer drops " + std::to_string(a.kernel.rcvbuf_errors) + ".");
}

TEST_F(NothingLost, HundredAgentsHoldRealTimeAndReportExactlyWhatTheLogLacks) {
  constexpr int kMany = 100;
  constexpr double kSeconds = 10.0;
  describe("100 agent processes hold real time; what is lost is reported",
           "none: config/scenarios/scale_grid.yaml --agents " + std::to_string(kMany) + ", real time, " +
               fmt(kSeconds, 0) + " s on 2 cores; strict deadline misses, kernel drops, the launcher's audit");
  const std::string dir = freshDir("fault_hundred_agents_audit");
  const swarm::timing::UdpCounters before = swarm::timing::readUdpCounters();
  const auto r = runLaunch({source("config/scenarios/scale_grid.yaml"), "--agents", std::to_string(kMany), "--mode",
                            "realtime", "--duration", fmt(kSeconds, 0), "--no-report", "--allow-incomplete-log",
                            "--quiet"},
                           dir, 300.0);
  const swarm::timing::UdpCounters after = swarm::timing::readUdpCounters();
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // Real time held, counted strictly from every agent process's final
  // status: a deadline that passed without its tick's output is a miss
  // (late ticks and the periods skipped after an overrun).
  const swarm::timing::RunLog log = swarm::timing::readRunLog(dir + "/swarm.lcmlog");
  int64_t deadlines = 0, misses = 0, skipped = 0;
  for (const auto& [key, p] : log.agents) {
    if (!p.last) continue;
    deadlines += p.last->ticks + p.last->deadlines_skipped;
    misses += p.last->deadline_misses;
    skipped += p.last->deadlines_skipped;
  }
  ASSERT_TRUE(log.sim_last.has_value()) << "the simulator's status is in the log";
  const double rtf = log.sim_last->realtime_factor;
  const double miss_rate = deadlines > 0 ? static_cast<double>(misses) / static_cast<double>(deadlines) : 1.0;
  const swarm::timing::UdpCounters kernel = after - before;
  EXPECT_GE(rtf, 0.99) << "simulated seconds per wall second";
  EXPECT_GT(deadlines, static_cast<int64_t>(kMany * kSeconds * 100 * 0.9)) << "every agent ticked";
  EXPECT_LE(miss_rate, 0.01) << misses << " of " << deadlines << " deadlines missed (" << skipped << " skipped)";
  ASSERT_TRUE(kernel.valid);
  EXPECT_EQ(kernel.rcvbuf_errors, 0) << "no datagram found a full receive buffer";
  row_["realtime_factor"] = rtf;
  row_["deadlines"] = deadlines;
  row_["deadline_misses"] = misses;
  row_["kernel_rcvbuf_errors"] = kernel.rcvbuf_errors;
  const nlohmann::json la = readJson(dir + "/log_audit.json");
  ASSERT_TRUE(la.contains("channels")) << la.dump(1).substr(0, 2000);
  EXPECT_TRUE(la["unreported_processes"].empty()) << la["unreported_processes"].dump();

  // Counted another way: every channel's "logged" is what the log holds, and
  // "missing" is what was published and is not there.
  ASSERT_EQ(la["unverified_channels"].get<int>(), 0);
  const std::map<std::string, int64_t> counted = channelCounts(dir + "/swarm.lcmlog");
  int64_t published = 0, logged = 0, missing = 0;
  for (const auto& [channel, t] : la["channels"].items()) {
    const int64_t in_log = counted.count(channel) ? counted.at(channel) : 0;
    EXPECT_EQ(t["logged"].get<int64_t>(), in_log) << channel;
    // (a duplicate is logged twice but published once; channels without
    // sequence numbers have no duplicate count)
    const int64_t dup = t["duplicate"].is_null() ? 0 : t["duplicate"].get<int64_t>();
    EXPECT_EQ(t["missing"].get<int64_t>(), std::max<int64_t>(0, t["published"].get<int64_t>() - (in_log - dup)))
        << channel;
    published += t["published"].get<int64_t>();
    logged += t["logged"].get<int64_t>();
    missing += t["missing"].get<int64_t>();
  }
  EXPECT_EQ(la["published"].get<int64_t>(), published);
  EXPECT_EQ(la["logged"].get<int64_t>(), logged);
  EXPECT_EQ(la["missing"].get<int64_t>(), missing);
  EXPECT_GT(published, static_cast<int64_t>(kMany * kSeconds * 100) / 2) << "the run really flew";
  // The run says what it is: complete, or "run incomplete" with the count.
  const bool complete = missing == 0;
  EXPECT_EQ(la["status"].get<std::string>() == "complete", complete) << la["status"];
  EXPECT_EQ(r.output.find("run incomplete") != std::string::npos, !complete) << r.output;
  row_["messages_reported"] = published;
  row_["messages_logged"] = logged;
  row_["messages_missing"] = missing;
  behaviour("real-time factor " + fmt(rtf, 3) + ", " + std::to_string(misses) + " of " + std::to_string(deadlines) +
            " deadlines missed (" + fmt(100.0 * miss_rate, 2) + "%, strict), " +
            std::to_string(kernel.rcvbuf_errors) + " kernel receive-buffer drops; the launcher's audit: " +
            std::to_string(logged) + " of " + std::to_string(published) + " published messages in the log (" +
            std::to_string(missing) + " missing), equal on every channel to a count of the log itself.");
}

}  // namespace
