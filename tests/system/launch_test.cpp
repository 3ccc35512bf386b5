// The real system end to end: swarm-launch starts the stock lcm-logger, the
// simulator and one process per agent over LCM multicast, inside this test's
// private network namespace. Checks what issue 5 promises users: the paper's
// 7-agent formation converges (lockstep and real time), the log holds every
// agent's poses and commands, runs are deterministic, nothing is left running
// after the run, after Ctrl-C and after an agent is killed, and bad scenarios
// stop before any process starts.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"

namespace fs = std::filesystem;
using namespace swarm::systest;

namespace {

const char* kScenario = "config/scenarios/paper_free_space.yaml";

void expectConverged(const nlohmann::json& m, double by_s) {
  ASSERT_TRUE(m.contains("convergence_time_s"));
  ASSERT_FALSE(m["convergence_time_s"].is_null()) << m.dump(2);
  EXPECT_LT(m["convergence_time_s"].get<double>(), by_s);
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_LT(m["formation_error_final_m"].get<double>(), 0.2);
}

void expectEveryAgentLogged(const std::string& log, double duration_s) {
  const auto counts = channelCounts(log);
  const int64_t ticks = static_cast<int64_t>(duration_s / 0.01);
  for (int id = 1; id <= 7; ++id) {
    const std::string pose = "SWARM_POSE_" + std::to_string(id);
    ASSERT_TRUE(counts.count(pose)) << pose << " missing from the log";
    EXPECT_GE(counts.at(pose), ticks - 5) << pose;
  }
  for (int id : {1, 4, 5, 6, 7}) {  // physical drones command; 2 and 3 are virtual
    const std::string cmd = "SWARM_CMD_" + std::to_string(id);
    ASSERT_TRUE(counts.count(cmd)) << cmd << " missing from the log";
    EXPECT_GE(counts.at(cmd), ticks - 5) << cmd;
  }
  EXPECT_EQ(counts.count("SWARM_CMD_2"), 0u) << "a virtual leader must not command a body";
  EXPECT_GE(counts.at("SWARM_TICK"), ticks);
  EXPECT_GE(counts.at("SWARM_AFFINE"), ticks - 5);
}

// A flight of the paper's formation that ended cleanly: its folder, the
// launcher's result and the report's metrics.json.
struct Flight {
  std::string dir;
  RunResult run;
  nlohmann::json metrics;
};

// Flies kScenario with `args` into a fresh folder named `name`. A fatal
// failure when the launcher fails (call it in ASSERT_NO_FATAL_FAILURE).
void fly(const std::string& name, const std::vector<std::string>& args, Flight& f) {
  f.dir = freshDir(name);
  std::vector<std::string> all = {source(kScenario)};
  all.insert(all.end(), args.begin(), args.end());
  f.run = runLaunch(all, f.dir);
  ASSERT_EQ(f.run.exit_code, 0) << f.run.output;
  f.metrics = readJson(f.dir + "/metrics.json");
}

TEST(Launch, LockstepFormationConverges) {
  Flight f;
  ASSERT_NO_FATAL_FAILURE(fly("lockstep_converges", {"--mode", "lockstep", "--duration", "25"}, f));
  expectConverged(f.metrics, 20.0);
  EXPECT_EQ(f.metrics["agents"].get<int>(), 7);
  EXPECT_EQ(f.metrics["physical_drones"].get<int>(), 5);
  expectEveryAgentLogged(f.dir + "/swarm.lcmlog", 25.0);
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
  EXPECT_TRUE(waitNoProcesses("lcm-logger", 5.0));
}

TEST(Launch, RealtimeFormationConverges) {
  Flight f;
  ASSERT_NO_FATAL_FAILURE(fly("realtime_converges", {"--mode", "realtime", "--duration", "20"}, f));
  expectConverged(f.metrics, 18.0);
  expectEveryAgentLogged(f.dir + "/swarm.lcmlog", 19.0);
  // Real time: 20 s of flight take about 20 s of wall time.
  EXPECT_GT(f.run.wall_s, 19.0);
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
}

TEST(Launch, AuthKeyFlagSignsEveryPoseCommandAndAffine) {
  // --auth-key reaches every process: the log holds the signed envelopes (the
  // report unwraps them), and the signed run still converges.
  Flight f;
  ASSERT_NO_FATAL_FAILURE(fly("auth_key_flag",
                              {"--mode", "lockstep", "--duration", "12", "--auth-key",
                               source("config/keys/TEST-ONLY-signed_lan.hmac-key.hex")},
                              f));
  const nlohmann::json& m = f.metrics;
  expectConverged(m, 12.0);
  const int64_t signed_in_log = m["decode"]["unwrapped_envelopes"].get<int64_t>();
  const auto& kinds = m["decode"]["per_kind"];
  EXPECT_EQ(signed_in_log, kinds["POSE"].get<int64_t>() + kinds["CMD"].get<int64_t>() + kinds["AFFINE"].get<int64_t>());
  EXPECT_GT(kinds["CMD"].get<int64_t>(), 0);
  EXPECT_EQ(m["sim_status"]["commands_rejected"].get<int64_t>(), 0);
}

// Every channel of the flight in `a` equals the one in `b`, message for
// message; returns how many channels were compared.
int expectSameFlight(const std::string& a, const std::string& b) {
  const auto pa = channelPayloads(a + "/swarm.lcmlog"), pb = channelPayloads(b + "/swarm.lcmlog");
  int compared = 0;
  for (const auto& [channel, payloads] : pa) {
    // Status and tick messages carry wall-clock times and timing statistics;
    // run info names the run folder; "#!" channels are LCM's own (mpudpm).
    if (channel.rfind("SWARM_", 0) != 0 || channel.find("STATUS") != std::string::npos || channel == "SWARM_TICK" ||
        channel == "SWARM_RUN_INFO")
      continue;
    EXPECT_TRUE(pb.count(channel)) << channel;
    if (!pb.count(channel)) continue;
    EXPECT_EQ(payloads.size(), pb.at(channel).size()) << channel;
    for (size_t i = 0; i < std::min(payloads.size(), pb.at(channel).size()); ++i)
      if (payloads[i] != pb.at(channel)[i]) {
        ADD_FAILURE() << channel << " message " << i << " differs";
        break;
      }
    ++compared;
  }
  return compared;
}

TEST(Launch, LockstepRunsAreDeterministic) {
  const std::string a = freshDir("determinism_a"), b = freshDir("determinism_b");
  for (const std::string& dir : {a, b}) {
    const RunResult r = runLaunch({source(kScenario), "--mode", "lockstep", "--duration", "8", "--no-report"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_GE(expectSameFlight(a, b), 7 + 5 + 5 + 1);  // poses, commands, sense (state + scan), affine
}

// The recorder in the barrier (swarm-record) only makes the simulator wait
// for the log: the flight is the one recorded by lcm-logger outside it.
TEST(Launch, RecorderBarrierLeavesTheFlightUnchanged) {
  const std::string a = freshDir("recorder_barrier"), b = freshDir("recorder_outside");
  const RunResult ra = runLaunch({source(kScenario), "--mode", "lockstep", "--duration", "8", "--no-report"}, a);
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  EXPECT_NE(ra.output.find("in the lockstep barrier"), std::string::npos) << ra.output;
  const RunResult rb = runLaunch(
      {source(kScenario), "--mode", "lockstep", "--duration", "8", "--no-report", "--no-recorder-barrier"}, b);
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  EXPECT_NE(rb.output.find("queue shim"), std::string::npos) << rb.output;
  EXPECT_GE(expectSameFlight(a, b), 7 + 5 + 5 + 1);
}

TEST(Launch, CtrlCStopsEverything) {
  const std::string dir = freshDir("ctrl_c");
  const pid_t pid = startLaunch({source(kScenario), "--mode", "realtime", "--duration", "60"}, dir, dir + ".launch.txt");
  ASSERT_GT(waitForProcess(dir, "agent-7", 20.0), 0);
  sleepSeconds(3.0);
  kill(pid, SIGINT);
  EXPECT_EQ(waitChild(pid, 15.0), 130);
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
  EXPECT_TRUE(waitNoProcesses("lcm-logger", 5.0));
  EXPECT_TRUE(fs::exists(dir + "/swarm.lcmlog"));
}

TEST(Launch, KilledAgentIsReportedRestartedAndRejoins) {
  const std::string dir = freshDir("kill_agent");
  const pid_t pid = startLaunch({source(kScenario), "--mode", "realtime", "--duration", "25"}, dir, dir + ".launch.txt");
  const pid_t victim = waitForProcess(dir, "agent-4", 20.0);
  ASSERT_GT(victim, 0);
  sleepSeconds(8.0);
  kill(victim, SIGKILL);
  EXPECT_EQ(waitChild(pid, 120.0), 0);
  std::ifstream ev(dir + "/launch_events.jsonl");
  std::string line, all;
  bool died = false, restarted = false;
  while (std::getline(ev, line)) {
    all += line + "\n";
    died |= line.find("\"agent_died\"") != std::string::npos && line.find("\"agent_id\":4") != std::string::npos;
    restarted |= line.find("\"agent_restarted\"") != std::string::npos;
  }
  EXPECT_TRUE(died) << all;
  EXPECT_TRUE(restarted) << all;
  const nlohmann::json m = readJson(dir + "/metrics.json");
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_LT(m["formation_error_final_m"].get<double>(), 0.3) << "the restarted agent rejoins the formation";
  EXPECT_TRUE(waitNoProcesses("swarm-", 5.0));
}

TEST(Launch, BadScenariosStopBeforeAnyProcessStarts) {
  const std::string dir = freshDir("bad_scenarios");
  struct Case {
    std::string name, yaml, expect;
  };
  const std::string base = source("config/scenarios/");
  const std::vector<Case> cases = {
      {"missing_file", "scenario:\n  formation: " + base + "../formations/nope.yaml\n  world: " + base +
                           "../worlds/free.yaml\n  airframe: " + base + "../airframes/iris.yaml\n",
       "nope.yaml"},
      {"unknown_key", "scenario:\n  formation: " + base + "../formations/paper7.yaml\n  world: " + base +
                          "../worlds/free.yaml\n  airframe: " + base +
                          "../airframes/iris.yaml\n  start: {from_nominal: {scale: 1.5}}\n  mission: {waypoints: [[10, 0]]}\n"
                          "  durration_s: 5\n",
       "durration_s"},
      {"bad_id", "scenario:\n  formation: " + base + "../formations/paper7.yaml\n  world: " + base +
                     "../worlds/free.yaml\n  airframe: " + base +
                     "../airframes/iris.yaml\n  roles: {pilot: 1, virtual: [2, 9]}\n  start: {from_nominal: {}}\n"
                     "  mission: {waypoints: [[10, 0]]}\n",
       "roles.virtual"},
      {"infeasible", "scenario:\n  formation: " + dir + "/line.yaml\n  world: " + base + "../worlds/free.yaml\n  airframe: " +
                         base + "../airframes/iris.yaml\n  start: {from_nominal: {}}\n  mission: {waypoints: [[10, 0]]}\n",
       "affinely"},
  };
  std::ofstream(dir + "/line.yaml") << "formation:\n  dimension: 2\n  nominal: [[0, 0], [1, 0], [2, 0], [3, 0]]\n"
                                       "  leaders: [1, 2, 3]\n  edges: [[1, 2], [2, 3], [3, 4], [1, 4]]\n";
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.name + ".yaml";
    std::ofstream(path) << c.yaml;
    const std::string out = dir + "/" + c.name;
    const RunResult r = runLaunch({path}, out, 30);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.name << ": " << r.output;
    EXPECT_FALSE(fs::exists(out + "/swarm.lcmlog")) << c.name << ": the logger must not have started";
    EXPECT_TRUE(processesMatching("swarm-sim").empty());
  }
  // A signing key that is missing or too short stops the run the same way.
  std::ofstream(dir + "/short.key") << "0123";
  for (const auto& [key, expect] : std::vector<std::pair<std::string, std::string>>{
           {dir + "/no_such.key", "no such key file"}, {dir + "/short.key", "at least 16 bytes"}}) {
    const std::string out = dir + "/bad_key";
    const RunResult r = runLaunch({source("config/scenarios/paper_free_space.yaml"), "--auth-key", key}, out, 30);
    EXPECT_EQ(r.exit_code, 2) << key << ": " << r.output;
    EXPECT_NE(r.output.find(expect), std::string::npos) << key << ": " << r.output;
    EXPECT_FALSE(fs::exists(out + "/swarm.lcmlog")) << key << ": the logger must not have started";
  }
}

}  // namespace
