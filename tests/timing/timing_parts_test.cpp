// The pieces behind swarm-timing's figures, without processes: the
// simulator's state -> command latency bookkeeping, the nothing-lost audit of
// a run log, the window of timestamped samples, the fleet summary, and the
// refusal to print figures of a run that could not be measured.
#include <gtest/gtest.h>

#include <sstream>

#include "agent_figures.hpp"
#include "command_latency.hpp"
#include "log_audit.hpp"
#include "samples.hpp"
#include "timing_output.hpp"
#include "timing_run.hpp"

namespace swarm {
namespace {

TEST(CommandLatency, FirstAnswerToARememberedStateIsOneSample) {
  sim::CommandLatency lat(2);
  lat.published(0, 5, 1'000'000);
  lat.published(1, 5, 1'000'100);
  EXPECT_DOUBLE_EQ(lat.answered(0, 5, 1'000'900), 900.0);
  EXPECT_DOUBLE_EQ(lat.answered(0, 5, 1'001'900), -1.0);   // a second command for the same state
  EXPECT_DOUBLE_EQ(lat.answered(1, 4, 1'001'000), -1.0);   // a state never published
  EXPECT_DOUBLE_EQ(lat.answered(1, 5, 1'000'050), 0.0);    // stamp before publish: clock step, counted as 0
  EXPECT_EQ(lat.latency_us().count(), 2);
}

TEST(CommandLatency, BadIndicesAndOverwrittenTicksAreIgnored) {
  sim::CommandLatency lat(1);
  lat.published(-1, 1, 10);
  lat.published(3, 1, 10);
  lat.published(0, -2, 10);
  EXPECT_DOUBLE_EQ(lat.answered(7, 1, 20), -1.0);
  lat.published(0, 1, 100);
  lat.published(0, 17, 200);  // same ring slot as tick 1 (16 ticks kept)
  EXPECT_DOUBLE_EQ(lat.answered(0, 1, 300), -1.0);
  EXPECT_DOUBLE_EQ(lat.answered(0, 17, 300), 100.0);
  EXPECT_EQ(lat.latency_us().count(), 1);
}

TEST(Samples, WindowKeepsOnlyTheSamplesInside) {
  std::vector<timing::Sample> s{{10, 1.0}, {20, 50.0}, {30, 2.0}, {40, 1000.0}};
  const timing::Percentiles p = timing::percentilesOf(timing::histogramIn(s, 15, 30));
  EXPECT_EQ(p.count, 2);
  EXPECT_DOUBLE_EQ(p.max, 50.0);
  EXPECT_DOUBLE_EQ(p.mean, 26.0);
}

timing::RunLog logWithOneAgent(int64_t agent_sent, int64_t agent_logged, bool done) {
  timing::RunLog log;
  log.running_ticks = 100;
  swarmmsg::sim_status_t sim{};
  sim.tick = 100;  // the final status, after the last running tick
  sim.msgs_sent = 500;
  log.sim_last = sim;
  log.sim.logged = 500;
  timing::AgentProcessLog a;
  a.agent_id = 1;
  a.pid = 42;
  swarmmsg::agent_status_t st{};
  st.state = done ? swarmmsg::agent_status_t::STATE_DONE : swarmmsg::agent_status_t::STATE_RUNNING;
  st.msgs_sent = agent_sent;
  a.last = st;
  log.agents[{1, 42}] = a;
  log.agent_publishers[1].logged = agent_logged;
  return log;
}

TEST(LogAudit, CountsWhatAFinishedPublisherReportedButTheLogLacks) {
  timing::UdpCounters k;
  k.valid = true;
  const timing::LogAudit ok = timing::auditLog(logWithOneAgent(300, 300, true), {1}, k);
  EXPECT_TRUE(ok.complete());
  EXPECT_EQ(ok.reported, 800);
  EXPECT_EQ(ok.missing, 0);

  const timing::LogAudit lost = timing::auditLog(logWithOneAgent(300, 290, true), {1}, k);
  EXPECT_FALSE(lost.complete());
  EXPECT_EQ(lost.missing, 10);

  // An agent that did not end cleanly has only a lower bound: not compared.
  const timing::LogAudit killed = timing::auditLog(logWithOneAgent(300, 250, false), {1}, k);
  EXPECT_EQ(killed.missing, 0);
  EXPECT_EQ(killed.inexact_publishers, 1);

  k.rcvbuf_errors = 3;
  EXPECT_FALSE(timing::auditLog(logWithOneAgent(300, 300, true), {1}, k).complete());
}

// An agent whose loop ran `ticks` ticks and missed `deadline_misses` deadlines.
timing::AgentFigures loopOf(int64_t ticks, int64_t deadline_misses = 0) {
  timing::AgentFigures a;
  a.ticks = ticks;
  a.deadline_misses = deadline_misses;
  return a;
}

TEST(FleetFigures, MissRateAndSlowestAgent) {
  timing::AgentFigures a = loopOf(1000, 10), b = loopOf(1000);
  a.period_mean_us = 10000;
  a.period_p99_us = 11000;
  b.period_mean_us = 10100;
  b.period_p99_us = 10000;
  const timing::FleetFigures f = timing::fleetFigures({a, b}, 10000);
  EXPECT_DOUBLE_EQ(f.miss_rate, 10.0 / 2000.0);
  EXPECT_NEAR(f.loop_rate_min_hz, 1e6 / 10100, 1e-9);
  EXPECT_DOUBLE_EQ(f.period_p99_error_us.max, 1000.0);
}

TEST(FleetFigures, SkippedPeriodsAreDeadlinesAndMisses) {
  // Agent a stalled once for five periods: 1 late tick + 4 periods skipped,
  // all five counted as misses by the agent (LoopStats); the fleet's rate is
  // over every deadline that came due, not over the ticks that ran.
  timing::AgentFigures a = loopOf(996, 5), b = loopOf(1000);
  a.deadlines_skipped = 4;
  a.tick_rate_hz = 99.6;
  b.tick_rate_hz = 100.0;
  const timing::FleetFigures f = timing::fleetFigures({a, b}, 10000);
  EXPECT_EQ(f.deadlines, 2000);
  EXPECT_EQ(f.deadlines_skipped, 4);
  EXPECT_DOUBLE_EQ(f.miss_rate, 5.0 / 2000.0);
  EXPECT_DOUBLE_EQ(f.tick_rate_min_hz, 99.6);
}

TEST(LogAudit, PublishFailuresMakeTheLogIncomplete) {
  timing::UdpCounters k;
  k.valid = true;
  timing::RunLog log = logWithOneAgent(300, 300, true);
  ASSERT_TRUE(timing::auditLog(log, {1}, k).complete());
  for (auto& [key, p] : log.agents) p.last->msgs_publish_failed = 2;
  const timing::LogAudit a = timing::auditLog(log, {1}, k);
  EXPECT_EQ(a.publish_failed, 2);
  EXPECT_FALSE(a.complete()) << "a publish that failed never reached the log";
}

// A run whose log holds the figures: simulator and agent statuses, a complete audit.
timing::TimingResult measuredRun() {
  timing::TimingResult r;
  r.sim.seen = true;
  r.sim.last.realtime_factor = 0.98f;
  r.fleet.agents = 7;
  r.fleet.ticks = 7000;
  r.channel_audit = {{"complete", true}, {"status", "complete"}, {"published", 100}, {"logged", 100}, {"missing", 0}};
  return r;
}

std::string table(const timing::TimingResult& r) {
  std::ostringstream out;
  timing::printTimingTable(r, false, out);
  return out.str();
}

TEST(NotMeasured, AMeasuredRunPrintsItsFigures) {
  const timing::TimingResult r = measuredRun();
  EXPECT_EQ(timing::notMeasuredReason(r), "");
  EXPECT_NE(table(r).find("real-time factor 0.98"), std::string::npos) << table(r);
}

TEST(NotMeasured, MissingDataGivesNoTableOfZeros) {
  timing::TimingResult no_sim = measuredRun();
  no_sim.sim.seen = false;
  no_sim.sim.last = {};
  timing::TimingResult no_agents = measuredRun();
  no_agents.fleet = {};
  timing::TimingResult incomplete = measuredRun();
  incomplete.channel_audit = {{"complete", false}, {"status", "incomplete"}, {"published", 162717}, {"logged", 41929},
                              {"missing", 120788}, {"recorder_still_writing", true}};
  timing::TimingResult no_audit = measuredRun();
  no_audit.channel_audit = nullptr;
  for (timing::TimingResult* r : {&no_sim, &no_agents, &incomplete, &no_audit}) {
    r->error = timing::notMeasuredReason(*r);
    EXPECT_FALSE(r->error.empty());
    const std::string t = table(*r);
    EXPECT_NE(t.find("not measured: "), std::string::npos) << t;
    EXPECT_EQ(t.find("real-time factor"), std::string::npos) << t;
    EXPECT_EQ(t.find("0.00x"), std::string::npos) << t;
    EXPECT_EQ(timing::timingJson(*r)["measured"], false);
  }
  EXPECT_NE(incomplete.error.find("120788 of 162717 published messages missing"), std::string::npos) << incomplete.error;
  EXPECT_NE(incomplete.error.find("still writing"), std::string::npos) << incomplete.error;
}

}  // namespace
}  // namespace swarm
