// The launcher's per-channel audit (tools/logio/channel_audit.hpp) against a
// log written here with known losses, duplicates and reordering, and the
// processes' exit reports written by the real writer (bridge/publish_report).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "bridge/bus.hpp"
#include "bridge/channels.hpp"
#include "bridge/publish_report.hpp"
#include "channel_audit.hpp"
#include "log_reader.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace fs = std::filesystem;
using swarm::logio::auditChannels;
using swarm::logio::ChannelAudit;
using swarm::logio::ExpectedReport;

namespace {

class ChannelAuditTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("channel_audit_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    log_ = std::make_unique<swarm::logio::LogWriter>((dir_ / "run.lcmlog").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  void tick(int64_t k) {
    swarmmsg::sim_tick_t m{};
    m.tick = k;
    m.running = 1;
    write(swarm::bridge::kTickChannel, m);
  }
  void pose(int id, int64_t seq) {
    swarmmsg::agent_pose_t m{};
    m.agent_id = id;
    m.seq = seq;
    write(swarm::bridge::poseChannel(id), m);
  }
  template <class Msg>
  void write(const std::string& ch, const Msg& m) {
    std::vector<uint8_t> buf(static_cast<size_t>(m.getEncodedSize()));
    m.encode(buf.data(), 0, static_cast<int>(buf.size()));
    log_->write(++utime_, ch, buf.data(), buf.size());
  }
  // A report as a process writes it: `sent` per channel.
  std::string report(const std::string& name, const std::map<std::string, int64_t>& sent) {
    const std::string path = (dir_ / (name + ".json")).string();
    nlohmann::json ch = nlohmann::json::object();
    for (const auto& [c, n] : sent) ch[c] = {{"sent", n}, {"failed", 0}};
    std::ofstream(path) << nlohmann::json{{"process", name}, {"pid", 1}, {"channels", ch}}.dump();
    return path;
  }
  ChannelAudit audit(const std::vector<ExpectedReport>& reports) {
    log_.reset();  // flush and close
    return auditChannels((dir_ / "run.lcmlog").string(), reports);
  }

  fs::path dir_;
  std::unique_ptr<swarm::logio::LogWriter> log_;
  int64_t utime_ = 0;
};

TEST_F(ChannelAuditTest, CompleteLogIsComplete) {
  for (int k = 0; k < 10; ++k) {
    tick(k);
    pose(1, k);
  }
  const ChannelAudit a = audit({{"sim", report("sim", {{"SWARM_TICK", 10}})},
                                {"agent-1", report("agent-1", {{"SWARM_POSE_1", 10}})}});
  EXPECT_TRUE(a.complete()) << a.summary();
  EXPECT_EQ(a.status(), "complete");
  EXPECT_EQ(a.published, 20);
  EXPECT_EQ(a.logged, 20);
  EXPECT_EQ(a.channels.at("SWARM_TICK").missing(), 0);
}

TEST_F(ChannelAuditTest, CountsMissingDuplicateAndLatePerChannel) {
  // Ticks 0..9 published; 3 and 4 lost, 7 logged twice, 6 logged after 8.
  for (int k : {0, 1, 2, 5, 7, 8, 6, 7, 9}) tick(k);
  for (int k = 0; k < 5; ++k) pose(1, k);
  const ChannelAudit a = audit({{"sim", report("sim", {{"SWARM_TICK", 10}})},
                                {"agent-1", report("agent-1", {{"SWARM_POSE_1", 5}, {"SWARM_CMD_1", 2}})}});
  EXPECT_FALSE(a.complete());
  EXPECT_EQ(a.status(), "incomplete");
  const auto& t = a.channels.at("SWARM_TICK");
  EXPECT_EQ(t.logged, 9);
  EXPECT_EQ(t.duplicate, 1);
  EXPECT_EQ(t.late, 1);
  EXPECT_EQ(t.missing(), 2);
  EXPECT_EQ(a.channels.at("SWARM_CMD_1").missing(), 2) << "published, never logged";
  EXPECT_EQ(a.channels.at("SWARM_POSE_1").missing(), 0);
  EXPECT_EQ(a.missing, 4);
  EXPECT_NE(a.summary().find("SWARM_TICK 8/10"), std::string::npos) << a.summary();
  const nlohmann::json j = a.toJson();
  EXPECT_EQ(j["channels"]["SWARM_TICK"]["missing"], 2);
  EXPECT_FALSE(j["channels"].contains("SWARM_STATUS_1"));
}

TEST_F(ChannelAuditTest, KilledProcessLeavesItsChannelsUnverifiedNotMissing) {
  for (int k = 0; k < 5; ++k) {
    tick(k);
    pose(2, k);
  }
  // agent-2 was killed: no report; its poses cannot be checked.
  const ChannelAudit a = audit({{"sim", report("sim", {{"SWARM_TICK", 5}})}, {"agent-2", (dir_ / "none.json").string()}});
  EXPECT_TRUE(a.complete()) << a.summary();
  EXPECT_EQ(a.unverified_channels, 1);
  EXPECT_FALSE(a.channels.at("SWARM_POSE_2").verified);
  EXPECT_EQ(a.unreported.size(), 1u);
  EXPECT_NE(a.status().find("unverified"), std::string::npos);
}

TEST_F(ChannelAuditTest, ForeignTrafficIsUnexpectedAndAnUnreadableReportIsNotComplete) {
  for (int k = 0; k < 3; ++k) tick(k);
  tick(1);  // an injected copy
  const std::string bad = (dir_ / "bad.json").string();
  std::ofstream(bad) << "{\"channels\": 3";
  const ChannelAudit a = audit({{"sim", report("sim", {{"SWARM_TICK", 3}})}, {"agent-1", bad}});
  EXPECT_EQ(a.channels.at("SWARM_TICK").duplicate, 1);
  EXPECT_EQ(a.missing, 0);
  EXPECT_FALSE(a.complete()) << "an unreadable report proves nothing";
  EXPECT_EQ(a.report_errors.size(), 1u);
}

TEST_F(ChannelAuditTest, ReportWriterCountsEveryPublishOfARealBus) {
  // memq:// keeps the Bus in this process; the counts are the Bus's own.
  swarm::bridge::Bus bus("memq://");
  for (int k = 0; k < 4; ++k) {
    swarmmsg::sim_tick_t m{};
    m.tick = k;
    ASSERT_TRUE(bus.publish(swarm::bridge::kTickChannel, m));
  }
  const std::string path = (dir_ / "published" / "sim-1.json").string();
  ASSERT_TRUE(swarm::bridge::writePublishReport(path, "sim", bus));
  const swarm::bridge::PublishReport r = swarm::bridge::readPublishReport(path);
  EXPECT_EQ(r.process, "sim");
  EXPECT_EQ(r.pid, getpid());
  ASSERT_EQ(r.channels.size(), 1u);
  EXPECT_EQ(r.channels.at("SWARM_TICK").sent, 4);
  EXPECT_EQ(r.channels.at("SWARM_TICK").failed, 0);
  EXPECT_EQ(r.kernel_dropped, 0);  // memq: no direct receive path
  for (int k = 0; k < 4; ++k) tick(k);
  EXPECT_TRUE(audit({{"sim", path}}).complete());
}

TEST_F(ChannelAuditTest, ReportReaderNamesTheFileAndWhatIsWrong) {
  const std::string missing = (dir_ / "none.json").string();
  const std::string truncated = (dir_ / "truncated.json").string();
  const std::string no_counts = (dir_ / "no_counts.json").string();
  std::ofstream(truncated) << "{\"process\": \"sim\", \"pid\": 1, \"channels\": {";
  std::ofstream(no_counts) << R"({"process": "sim", "pid": 1, "channels": {"SWARM_TICK": {"sent": 3}}})";
  for (const std::string& path : {missing, truncated, no_counts}) {
    try {
      swarm::bridge::readPublishReport(path);
      ADD_FAILURE() << path << ": no error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  const std::string with_drops = (dir_ / "agent-3.json").string();
  std::ofstream(with_drops) << R"({"process": "agent-3", "pid": 7, "channels": {}, "kernel_dropped": 12})";
  EXPECT_EQ(swarm::bridge::readPublishReport(with_drops).kernel_dropped, 12);
}

TEST_F(ChannelAuditTest, UnreadableLogIsNotComplete) {
  log_.reset();
  fs::remove(dir_ / "run.lcmlog");
  const ChannelAudit a = auditChannels((dir_ / "run.lcmlog").string(), {});
  EXPECT_FALSE(a.complete());
  EXPECT_NE(a.summary().find("cannot read"), std::string::npos) << a.summary();
}

}  // namespace
