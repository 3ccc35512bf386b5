// The run's log is complete whatever else is installed (issue 13), tested as
// users run it: with PyPI's `lcm` installed (CI does, .ci/run), LCM 1.5's own
// lcm-logger comes first on PATH; swarm-launch must record a lockstep run with
// the project's recorder in the barrier (tools/record, the liblcm the build
// links), never a tool from PATH, refuse a stock recorder that cannot take the
// queue shim before any process starts, and audit the log on every channel
// against what every process reports having published.
//
// The flight: the paper's 7 agents in lockstep for kDuration_s beside a
// CPU-busy process, the shadowing logger (when installed) first on PATH.
// Checked against ground truth the processes do not report: the simulator
// publishes exactly one SWARM_TICK per control tick plus the end-of-run tick,
// and an independent count of the log (channelCounts) equals the audit's.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bridge/lcm_tools.hpp"
#include "child_process.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace swarm::systest;
namespace lcm_tools = swarm::bridge::lcm_tools;

namespace {

const char* kScenario = "config/scenarios/paper_free_space.yaml";
constexpr int kDuration_s = 150;

std::string realPath(const std::string& p) {
  std::error_code ec;
  const fs::path r = fs::canonical(p, ec);
  return ec ? p : r.string();
}

// An lcm-logger that is not the build's: the first one on PATH if it differs,
// else the one in the Python environment's scripts folder (pip install lcm).
std::string shadowingLogger() {
  std::istringstream path(std::getenv("PATH") ? std::getenv("PATH") : "");
  for (std::string dir; std::getline(path, dir, ':');) {
    const std::string c = dir + "/lcm-logger";
    if (access(c.c_str(), X_OK) != 0) continue;
    if (realPath(c) != realPath(lcm_tools::kLogger)) return c;
    break;
  }
  FILE* p = popen("python3 -c 'import sysconfig; print(sysconfig.get_path(\"scripts\"))' 2>/dev/null", "r");
  if (!p) return "";
  char buf[4096] = {0};
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  pclose(p);
  if (!got) return "";
  std::string dir(buf);
  while (!dir.empty() && (dir.back() == '\n' || dir.back() == '\r')) dir.pop_back();
  const std::string c = dir + "/lcm-logger";
  return access(c.c_str(), X_OK) == 0 && realPath(c) != realPath(lcm_tools::kLogger) ? c : "";
}

std::vector<nlohmann::json> events(const std::string& dir) {
  std::vector<nlohmann::json> out;
  std::ifstream in(dir + "/launch_events.jsonl");
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

// A process that keeps one core busy for as long as it lives.
pid_t startBusyProcess() { return swarm::process::spawn({"sh", "-c", "while :; do :; done"}); }

TEST(LogAudit, RecorderThatCannotTakeTheQueueShimStopsTheLaunch) {
  const std::string dir = freshDir("log_audit_refused");
  // A recorder that is not linked to the project's liblcm at all (what PyPI's
  // Python lcm-logger is to the dynamic linker), and PyPI's own when present.
  const std::string script = dir + "-recorder.sh";
  std::ofstream(script) << "#!/bin/sh\nexec sleep 1000\n";
  fs::permissions(script, fs::perms::owner_all);
  std::vector<std::string> recorders{script, "lcm-logger"};
  const std::string shadow = shadowingLogger();
  if (!shadow.empty()) recorders.push_back(shadow);
  for (const std::string& rec : recorders) {
    fs::remove_all(dir);
    const RunResult r = runLaunch({source(kScenario), "--mode", "lockstep", "--duration", "5", "--recorder", rec}, dir, 60);
    EXPECT_EQ(r.exit_code, 5) << rec << ": " << r.output;
    EXPECT_NE(r.output.find("cannot record the run"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/swarm.lcmlog")) << rec << ": no process may start";
    EXPECT_FALSE(fs::exists(dir + "/logs/sim.log")) << rec;
  }
  // The build's own recorder passes the same check (it is the default).
  EXPECT_TRUE(fs::path(lcm_tools::kLogger).is_absolute());
}

TEST(LogAudit, PaperSevenLockstepLogCompleteOnEveryChannel) {
  const std::string dir = freshDir("log_audit_paper7");
  const std::string shadow = shadowingLogger();
  if (!shadow.empty()) {
    const std::string path = fs::path(shadow).parent_path().string() + ":" + std::getenv("PATH");
    setenv("PATH", path.c_str(), 1);
  }
  std::cout << "shadowing lcm-logger first on PATH: " << (shadow.empty() ? "none installed" : shadow) << "\n";
  RecordProperty("shadowing_logger", shadow.empty() ? "none" : shadow);

  const pid_t busy = startBusyProcess();
  const RunResult r = runLaunch({source(kScenario), "--mode", "lockstep", "--duration", std::to_string(kDuration_s),
                                 "--no-report", "--quiet"},
                                dir, 170);
  swarm::process::stop(busy, SIGKILL, 0.0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("log complete"), std::string::npos) << r.output;

  // The recorder was the project's, in the lockstep barrier, on the liblcm
  // the build links: recorded in the run's metadata.
  bool saw_recorder = false;
  for (const nlohmann::json& e : events(dir)) {
    if (e.value("kind", "") != "recorder") continue;
    saw_recorder = true;
    EXPECT_EQ(fs::path(e.value("recorder", "")).filename(), "swarm-record");
    EXPECT_TRUE(e.value("in_barrier", false));
    EXPECT_EQ(e.value("lcm_version", ""), lcm_tools::kVersion);
    EXPECT_EQ(realPath(e.value("liblcm", "")), realPath(lcm_tools::kLibrary));
  }
  EXPECT_TRUE(saw_recorder) << "launch_events.jsonl names the recorder";

  const nlohmann::json a = readJson(dir + "/log_audit.json");
  EXPECT_TRUE(a["complete"].get<bool>()) << a.dump(1);
  EXPECT_EQ(a["status"].get<std::string>(), "complete");
  EXPECT_EQ(a["unverified_channels"].get<int>(), 0);
  EXPECT_TRUE(a["unreported_processes"].empty()) << a["unreported_processes"].dump();
  EXPECT_EQ(a["missing"].get<int64_t>(), 0);
  EXPECT_EQ(a["duplicate"].get<int64_t>(), 0);
  EXPECT_EQ(a["late"].get<int64_t>(), 0);

  // Every channel of the run is in the audit, and nothing of it is lost.
  std::vector<std::string> expected{"SWARM_TICK", "SWARM_AFFINE", "SWARM_EVENT", "SWARM_SIM_STATUS", "SWARM_RUN_INFO"};
  for (int id = 1; id <= 7; ++id)
    for (const char* k : {"SWARM_POSE_", "SWARM_STATUS_"}) expected.push_back(k + std::to_string(id));
  for (int id : {1, 4, 5, 6, 7})  // the physical drones (2 and 3 are virtual leaders)
    for (const char* k : {"SWARM_SENSE_", "SWARM_CMD_"}) expected.push_back(k + std::to_string(id));
  const nlohmann::json& ch = a["channels"];
  const std::map<std::string, int64_t> counted = channelCounts(dir + "/swarm.lcmlog");
  for (const std::string& c : expected) {
    ASSERT_TRUE(ch.contains(c)) << c << " not in the audit";
    const nlohmann::json& t = ch[c];
    EXPECT_GT(t["published"].get<int64_t>(), 0) << c;
    EXPECT_EQ(t["publish_failed"].get<int64_t>(), 0) << c;
    EXPECT_EQ(t["logged"].get<int64_t>(), t["published"].get<int64_t>()) << c;
    EXPECT_EQ(t["missing"].get<int64_t>(), 0) << c;
    EXPECT_EQ(counted.count(c) ? counted.at(c) : 0, t["logged"].get<int64_t>()) << c << ": the audit counts the log";
  }
  for (const char* c : {"SWARM_TICK", "SWARM_POSE_1", "SWARM_CMD_4", "SWARM_SENSE_5"}) {
    EXPECT_EQ(ch[c]["duplicate"].get<int64_t>(), 0) << c;
    EXPECT_EQ(ch[c]["late"].get<int64_t>(), 0) << c;
  }
  // Ground truth: one tick per 10 ms control period, plus the end-of-run tick.
  EXPECT_EQ(ch["SWARM_TICK"]["logged"].get<int64_t>(), kDuration_s * 100 + 1);
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
  EXPECT_TRUE(waitNoProcesses("lcm-logger", 5.0));
}

}  // namespace
