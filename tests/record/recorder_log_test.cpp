// swarm-record as a process on real LCM (inside tests/netns_run.sh's private
// network namespace): the log holds the run's messages and not the launcher's
// logger warm-up messages (tools/launch/logger_warmup.hpp), which only open
// mpudpm ports and which no LCM type decodes. A warm-up message it hears
// while it listens would be written without the filter: the test makes it
// hear one for sure (plain udpm, one socket, no port to join first).
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <csignal>
#include <chrono>
#include <map>
#include <string>
#include <thread>

#include "test_process.hpp"

using namespace swarm::report::testing;

namespace {

constexpr const char* kUrl = "udpm://239.255.76.67:7667?ttl=0";

std::map<std::string, int> channelsIn(const std::string& path) {
  std::map<std::string, int> out;
  lcm::LogFile log(path, "r");
  EXPECT_TRUE(log.good()) << path;
  while (const lcm::LogEvent* ev = log.readNextEvent()) ++out[ev->channel];
  return out;
}

TEST(RecorderLog, HoldsTheRunsMessagesNotTheLoggerWarmUp) {
  TempDir dir("recorder_log");
  const std::string log_path = dir / "swarm.lcmlog";
  const pid_t pid = startProcess({SWARM_RECORD_BIN, "--out", log_path, "--scenario", SWARM_SCENARIO, "--mode",
                                  "realtime", "--lcm-url", kUrl},
                                 dir / "stdout.txt", dir / "stderr.txt");
  ASSERT_GT(pid, 0);
  // It says it is recording once it has subscribed.
  for (int i = 0; i < 200 && readFile(dir / "stderr.txt").find("swarm-record: ") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_NE(readFile(dir / "stderr.txt").find("swarm-record: "), std::string::npos) << readFile(dir / "stderr.txt");
  lcm::LCM lcm(kUrl);
  ASSERT_TRUE(lcm.good()) << "no multicast route (run under tests/netns_run.sh)";
  const uint8_t mark[4] = {1, 2, 3, 4};
  for (int i = 0; i < 5; ++i) {
    lcm.publish("LCM_LOGGER_WARMUP_7", "", 0);  // as the launcher warms a port: empty
    lcm.publish("SWARM_TEST_MARK", mark, sizeof mark);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  ASSERT_EQ(waitProcess(pid, 20), 0) << readFile(dir / "stderr.txt");
  const std::map<std::string, int> channels = channelsIn(log_path);
  EXPECT_EQ(channels.count("SWARM_TEST_MARK") ? channels.at("SWARM_TEST_MARK") : 0, 5) << "the recorder heard the run";
  for (const auto& [channel, n] : channels) EXPECT_EQ(channel.rfind("LCM_LOGGER_WARMUP_", 0), std::string::npos) << channel;
}

}  // namespace
