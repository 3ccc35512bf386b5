// The paper's 7 agents (config/scenarios/default.yaml: 5 drones, 2 virtual
// leaders, an unknown obstacle, range sensing) fly 20 s in real time through
// swarm-timing: the stock lcm-logger, swarm-sim and one swarm-agent process
// per agent over LCM multicast, in this test's private network namespace.
//
// Bounds. This is a shared 2-core virtual machine where a bare
// clock_nanosleep loop wakes up to a few milliseconds late now and then
// (docs/PERFORMANCE.md), so the test asserts on rates and percentiles with
// room, and prints the maxima it saw:
//   - every agent's average loop rate is 100 Hz within 1%;
//   - every agent's p99 period is below 10 ms + 5 ms (the agents' histogram
//     has 1 ms buckets at 10 ms: a p99 of "11000" means 10-11 ms);
//   - the fleet's median p99 wake-up lateness is below 3 ms;
//   - deadline misses (compute ending after the next deadline) stay below
//     2% of ticks;
//   - every state gets its command back: end-to-end samples for >= 90% of
//     the drone-ticks, p99 below 30 ms;
//   - nothing the processes published is missing from the log (<= 0.1%).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kDurationS = 20;
constexpr double kRateToleranceFraction = 0.01;
constexpr double kPeriodP99MaxUs = 10000 + 5000;
constexpr double kLatenessP99MedianMaxUs = 3000;
constexpr double kMissRateMax = 0.02;
constexpr double kEndToEndP99MaxUs = 30000;

TEST(Timing, PaperSevenAgentsKeep100HzInRealTime) {
  const fs::path dir = fs::path(SWARM_TEST_OUT_DIR) / "timing_realtime_paper7";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string json_path = (dir / "timing.json").string();
  const std::string cmd = std::string(SWARM_BIN_DIR) + "/swarm-timing --scenario " + SWARM_SOURCE_DIR +
                          "/config/scenarios/default.yaml --duration " + std::to_string(kDurationS) + " --out " +
                          json_path + " --run-dir " + (dir / "run").string() + " --per-agent";
  std::cout << "$ " << cmd << std::endl;
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "swarm-timing failed: " << status;

  json j;
  std::ifstream(json_path) >> j;
  ASSERT_TRUE(j["error"].is_null()) << j["error"];
  const json& fleet = j["fleet"];
  ASSERT_EQ(fleet["agents"].get<int>(), 7);
  EXPECT_EQ(fleet["agents_without_final_status"].get<int>(), 0);

  // On a loaded machine a bare clock_nanosleep loop, measured in the same
  // run, is late too: the agents are held to the idle-machine bounds or to
  // that loop's figures plus the same margins, whichever is larger, so the
  // test measures the agents and not the machine's load.
  const json& bare = j["baselines"]["sleep_loop_sched_other"];
  const double period_p99_bound_us = std::max(kPeriodP99MaxUs, bare["period_us"]["p99"].get<double>() + 5000);
  const double lateness_p99_bound_us =
      std::max(kLatenessP99MedianMaxUs, bare["lateness_us"]["p99"].get<double>() + kLatenessP99MedianMaxUs);
  std::cout << "bounds: period p99 <= " << period_p99_bound_us << " us, lateness p99 (median agent) <= "
            << lateness_p99_bound_us << " us (bare loop in the same run: period p99 " << bare["period_us"]["p99"]
            << " us, lateness p99 " << bare["lateness_us"]["p99"] << " us)" << std::endl;
  double worst_rate_error = 0, worst_p99 = 0, worst_max = 0;
  for (const json& a : j["per_agent"]) {
    const int id = a["id"];
    const double mean_us = a["period_us"]["mean"];
    ASSERT_GT(mean_us, 0) << "agent " << id;
    const double rate_hz = 1e6 / mean_us;
    worst_rate_error = std::max(worst_rate_error, std::abs(rate_hz - 100.0));
    EXPECT_NEAR(rate_hz, 100.0, 100.0 * kRateToleranceFraction) << "agent " << id;
    const double p99 = a["period_us"]["p99"];
    worst_p99 = std::max(worst_p99, p99);
    worst_max = std::max(worst_max, a["period_us"]["max"].get<double>());
    EXPECT_LE(p99, period_p99_bound_us) << "agent " << id;
    // Ticks: at least 95% of the flight at 100 Hz (start-up is not counted).
    EXPECT_GE(a["ticks"].get<double>(), 0.95 * kDurationS * 100) << "agent " << id;
  }
  const double late_p99 = fleet["lateness_p99_us"]["median"];
  EXPECT_LE(late_p99, lateness_p99_bound_us);
  const double miss_rate = fleet["miss_rate"];
  EXPECT_LE(miss_rate, kMissRateMax);

  const json& e2e = j["end_to_end_us"];
  const int physical = j["physical_drones"];
  EXPECT_GE(e2e["samples"].get<double>(), 0.9 * physical * kDurationS * 100 * 0.95);
  EXPECT_LE(e2e["p99"].get<double>(), kEndToEndP99MaxUs);

  const json& audit = j["messages"]["audit"];
  const double reported = audit["reported"], missing = audit["missing"];
  EXPECT_GT(reported, 0);
  EXPECT_LE(missing, 0.001 * reported) << audit.dump();
  EXPECT_EQ(audit["inexact_publishers"].get<int>(), 0);

  std::cout << "maxima: loop rate error " << worst_rate_error << " Hz, p99 period " << worst_p99
            << " us, max period " << worst_max << " us, max lateness " << fleet["lateness_max_us"]
            << " us, deadline misses " << fleet["deadline_misses"] << " of " << fleet["ticks"] << " ("
            << 100 * miss_rate << "%), end-to-end max " << e2e["max"] << " us, messages missing " << missing << " of "
            << reported << std::endl;
  RecordProperty("period_max_us", std::to_string(worst_max));
  RecordProperty("miss_rate", std::to_string(miss_rate));
}

}  // namespace
