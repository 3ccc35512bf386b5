// A log replayed by the stock lcm-logplayer into `swarm-report --listen`
// gives the same metrics as swarm-report reading the file. Runs inside a
// private network namespace (tests/netns_run.sh), so the multicast traffic
// stays in this test.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "bridge/lcm_tools.hpp"
#include "synthetic_run.hpp"
#include "test_process.hpp"

using namespace swarm::report::testing;
namespace fs = std::filesystem;

namespace {

const std::string kPlayUrl = "udpm://239.255.76.67:7667?ttl=0";
const std::string kListenUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=2097152";

// Keys that describe the source, not the run.
const char* const kSourceKeys[] = {"source", "log", "outputs", "decode", "warnings"};

// Compares two metrics.json trees; numbers within `tol`. Appends differences to `diff`.
void compare(const nlohmann::json& a, const nlohmann::json& b, const std::string& at, double tol, std::string& diff) {
  if (a.is_number() && b.is_number()) {
    if (std::fabs(a.get<double>() - b.get<double>()) > tol) diff += at + ": " + a.dump() + " vs " + b.dump() + "\n";
    return;
  }
  if (a.type() != b.type()) {
    diff += at + ": " + a.dump() + " vs " + b.dump() + "\n";
    return;
  }
  if (a.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) diff += at + "/" + k + " missing in replay\n";
      else compare(v, b[k], at + "/" + k, tol, diff);
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) diff += at + "/" + k + " only in replay\n";
  } else if (a.is_array()) {
    if (a.size() != b.size()) diff += at + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " items\n";
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) compare(a[i], b[i], at + "[" + std::to_string(i) + "]", tol, diff);
  } else if (a != b) {
    diff += at + ": " + a.dump() + " vs " + b.dump() + "\n";
  }
}

nlohmann::json runContent(nlohmann::json j) {
  for (const char* k : kSourceKeys) j.erase(k);
  return j;
}

bool waitForText(const std::string& path, const std::string& text, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (readFile(path).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

class Replay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("replay");
    writeSyntheticLog(*dir_ / "run.lcmlog", syntheticRun());
    file_rc_ = runProcess({SWARM_REPORT_BIN, *dir_ / "run.lcmlog", "--out", *dir_ / "file", "--no-plots", "-q"},
                          *dir_ / "file.out", *dir_ / "file.err", 30);
  }
  static void TearDownTestSuite() { delete dir_; }

  // Starts the listener, waits until it is subscribed, then replays the log.
  pid_t listenAndPlay(const std::string& name, const std::vector<std::string>& extra, const std::string& speed) {
    std::vector<std::string> argv{SWARM_REPORT_BIN, "--listen", "--lcm-url", kListenUrl, "--out", *dir_ / name,
                                  "--no-plots", "-q"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const pid_t listener = startProcess(argv, *dir_ / (name + ".out"), *dir_ / (name + ".err"));
    EXPECT_GT(listener, 0);
    EXPECT_TRUE(waitForText(*dir_ / (name + ".err"), "listening on", 10)) << readFile(*dir_ / (name + ".err"));
    const auto t0 = std::chrono::steady_clock::now();
    const int play_rc = runProcess({swarm::bridge::lcm_tools::kLogPlayer, "-l", kPlayUrl, "-s", speed, *dir_ / "run.lcmlog"},
                                   *dir_ / (name + "_play.out"), *dir_ / (name + "_play.err"), 30);
    play_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(play_rc, 0) << "lcm-logplayer: " << readFile(*dir_ / (name + "_play.err"));
    return listener;
  }

  void expectSameRun(const std::string& name) {
    const nlohmann::json file = readJson(*dir_ / "file/metrics.json");
    const nlohmann::json live = readJson(*dir_ / (name + "/metrics.json"));
    EXPECT_EQ(live["source"]["kind"], "listen");
    // Every swarm message of the log must have arrived, else the comparison below is not like for like.
    ASSERT_EQ(live["decode"]["decoded"], file["decode"]["decoded"]) << "the listener lost messages";
    EXPECT_EQ(live["collisions"], Expected::kCollisions);
    std::string diff;
    compare(runContent(file), runContent(live), "", 1e-9, diff);
    EXPECT_TRUE(diff.empty()) << diff;
  }

  static TempDir* dir_;
  static int file_rc_;
  double play_s_ = 0.0;
};
TempDir* Replay::dir_ = nullptr;
int Replay::file_rc_ = -1;

}  // namespace

TEST_F(Replay, LogplayerIntoListenMatchesTheFile) {
  ASSERT_EQ(file_rc_, 0) << readFile(*dir_ / "file.err");
  const pid_t listener = listenAndPlay("live", {"--until-idle", "1.5"}, "5");
  EXPECT_EQ(waitProcess(listener, 20), 0) << readFile(*dir_ / "live.err");
  // 14 s of log at 5x: about 2.8 s of replay, real time divided by the speed.
  EXPECT_GT(play_s_, 2.0);
  EXPECT_LT(play_s_, 15.0);
  expectSameRun("live");
}

TEST_F(Replay, SigtermStillWritesTheResults) {
  ASSERT_EQ(file_rc_, 0) << readFile(*dir_ / "file.err");
  const pid_t listener = listenAndPlay("term", {"--until-idle", "60"}, "10");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the last datagrams be handled
  kill(listener, SIGTERM);
  EXPECT_EQ(waitProcess(listener, 20), 0) << readFile(*dir_ / "term.err");
  EXPECT_NE(readFile(*dir_ / "term.err").find("stopped by signal"), std::string::npos);
  expectSameRun("term");
}

TEST_F(Replay, NothingHeardIsNothingUsable) {
  const int rc = runProcess({SWARM_REPORT_BIN, "--listen", "--lcm-url", kListenUrl, "--first-timeout", "0.5", "--out",
                             *dir_ / "silent", "-q"},
                            *dir_ / "silent.out", *dir_ / "silent.err", 20);
  EXPECT_EQ(rc, 2) << readFile(*dir_ / "silent.err");
  EXPECT_NE(readFile(*dir_ / "silent.err").find("nothing usable heard"), std::string::npos);
  EXPECT_EQ(readJson(*dir_ / "silent/metrics.json")["ticks"], 0);
}
