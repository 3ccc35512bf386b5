// The strict scenario loader: every shipped scenario loads, and malformed or
// inconsistent input is rejected with a ConfigError that names the key.
// Bad inputs are the shipped paper scenario with one line changed, written to
// a temporary file whose relative paths point back into config/.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/config.hpp"
#include "scenario/scenario.hpp"

namespace swarm::scenario {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(SWARM_SOURCE_DIR) + "/config";

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The paper scenario with `from` replaced by `to` (`from` must occur once),
/// written to a temporary file with its "../" paths made absolute.
std::string variant(const std::string& from, const std::string& to) {
  std::string text = readFile(kConfig + "/scenarios/paper_free_space.yaml");
  for (size_t at = text.find("../"); at != std::string::npos; at = text.find("../", at)) {
    text.replace(at, 3, kConfig + "/");
    at += kConfig.size() + 1;
  }
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from << " occurs twice";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  // Unique per process (other checkouts may run this test at the same time).
  std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::replace(test.begin(), test.end(), '/', '_');
  const fs::path p = fs::temp_directory_path() /
                     ("scenario_loader_test_" + std::to_string(::getpid()) + "_" + test + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

struct Rejection {
  bool thrown = false;
  std::string key, reason;
};

Rejection load(const std::string& path, const LoadOptions& opt = {}) {
  Rejection r;
  try {
    (void)loadScenario(path, opt);
  } catch (const config::ConfigError& e) {
    r.thrown = true;
    r.key = e.key();
    r.reason = e.reason();
  }
  fs::remove(path);
  return r;
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kConfig + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_NO_THROW({
      const ScenarioSpec s = loadScenario(e.path().string());
      EXPECT_GE(s.numAgents(), s.formation.dimension + 2) << e.path();
      EXPECT_TRUE(s.roles.pilot_id >= 1 && s.roles.pilot_id <= s.numAgents()) << e.path();
      EXPECT_EQ(static_cast<int>(s.start_positions.size()), s.numAgents()) << e.path();
      EXPECT_TRUE(fs::exists(s.world_path) && fs::exists(s.airframe_path)) << e.path();
    }) << e.path();
  }
  EXPECT_GE(n, 15) << "config/scenarios/ holds 15 scenarios";
}

TEST(ScenarioLoader, ThePaperScenarioReadsAsWritten) {
  const ScenarioSpec s = loadScenario(kConfig + "/scenarios/paper_free_space.yaml");
  EXPECT_EQ(s.numAgents(), 7);
  EXPECT_EQ(s.roles.pilot_id, 1);
  EXPECT_EQ(s.roles.virtual_ids, (std::vector<int>{2, 3}));
  EXPECT_EQ(s.roles.successor_ids, std::vector<int>{2});
  EXPECT_EQ(s.roleOf(2), Role::Virtual);
  EXPECT_EQ(s.roleOf(4), Role::Follower);
  EXPECT_DOUBLE_EQ(s.duration_s, 40.0);
  EXPECT_DOUBLE_EQ(s.mission.takeoff_s, 6.0);
  EXPECT_TRUE(s.lockstep);
  ASSERT_EQ(s.start_positions.size(), 7u);
}

TEST(ScenarioSpec, AgentPhasesStepThroughThePeriodAndWrap) {
  ScenarioSpec s;
  s.timing.dt_control_s = 0.01;
  s.timing.agent_phase_step_s = 0.0001;
  EXPECT_EQ(s.agentPhaseNs(1), 0);
  EXPECT_EQ(s.agentPhaseNs(7), 600'000);
  EXPECT_EQ(s.agentPhaseNs(100), 9'900'000);
  EXPECT_EQ(s.agentPhaseNs(101), 0) << "agent 101 shares agent 1's phase";
  EXPECT_EQ(s.agentPhaseNs(250), 4'900'000);
  s.timing.agent_phase_step_s = 0.0;
  EXPECT_EQ(s.agentPhaseNs(7), 0) << "0: every agent on one grid";
}

TEST(ScenarioLoader, TheUnchangedCopyLoads) {
  // The variants below fail for the line they change, not for the copying.
  EXPECT_FALSE(load(variant("seed: 1", "seed: 1")).thrown);
}

/// One line of the paper scenario changed, and the key and reason the
/// loader must name.
struct BadLine {
  const char* name;
  const char* from;
  const char* to;
  const char* key;
  const char* reason;  // a part of the reason ("" if only the key is checked)
};

const BadLine kBadLines[] = {
    {"UnknownKey", "  seed: 1\n", "  seed: 1\n  sead: 2\n", "scenario.sead", "unknown key"},
    {"UnknownNestedKey", "takeoff_s: 6.0", "takeoff_secs: 6.0", "scenario.mission.takeoff_secs", "unknown key"},
    {"MissingFile", "worlds/free.yaml", "worlds/no_such_world.yaml", "scenario.world", "file not found"},
    {"PilotNotInFormation", "pilot: 1", "pilot: 9", "scenario.roles.pilot", "not in the formation"},
    {"VirtualIdNotInFormation", "virtual: [2, 3]", "virtual: [2, 8]", "scenario.roles.virtual[1]", "not in the formation"},
    {"FollowerAsSuccessor", "successors: [2]", "successors: [4]", "scenario.roles.successors", "must be a leader"},
    {"NegativeDuration", "duration_s: 40", "duration_s: -40", "scenario.duration_s", "must be > 0"},
    {"NegativePilotLost", "  mode: lockstep\n", "  mode: lockstep\n  timing: {pilot_lost_s: -0.5}\n",
     "scenario.timing.pilot_lost_s", "must be > 0"},
    {"NegativeFailsafeLand", "  mode: lockstep\n", "  mode: lockstep\n  timing: {failsafe_land_after_s: -1}\n",
     "scenario.timing.failsafe_land_after_s", "must be >= 0"},
    {"PhysicsStepNotDividingControlStep", "  mode: lockstep\n", "  mode: lockstep\n  timing: {dt_physics_s: 0.003}\n",
     "scenario.timing.dt_physics_s", "whole multiple"},
    {"AgentPhaseStepLongerThanAPeriod", "  mode: lockstep\n", "  mode: lockstep\n  timing: {agent_phase_step_s: 0.02}\n",
     "scenario.timing.agent_phase_step_s", "must be in [0, 0.01]"},
    {"UnknownMode", "mode: lockstep", "mode: fast", "scenario.mode", "not one of"},
    {"NotANumber", "takeoff_s: 6.0", "takeoff_s: soon", "scenario.mission.takeoff_s", "expected a number"},
};

void PrintTo(const BadLine& b, std::ostream* os) { *os << b.name; }

class ScenarioLoaderBadLine : public ::testing::TestWithParam<BadLine> {};

TEST_P(ScenarioLoaderBadLine, IsRejectedNamingTheKey) {
  const BadLine& b = GetParam();
  const Rejection r = load(variant(b.from, b.to));
  ASSERT_TRUE(r.thrown) << b.to;
  EXPECT_EQ(r.key, b.key);
  EXPECT_NE(r.reason.find(b.reason), std::string::npos) << r.reason;
}

INSTANTIATE_TEST_SUITE_P(ScenarioLoader, ScenarioLoaderBadLine, ::testing::ValuesIn(kBadLines),
                         [](const ::testing::TestParamInfo<BadLine>& i) { return std::string(i.param.name); });

TEST(ScenarioLoader, AgentsOnAFixedSizeFormationIsRejected) {
  LoadOptions o;
  o.agents = 20;
  EXPECT_TRUE(load(variant("seed: 1", "seed: 1"), o).thrown);
}

TEST(ScenarioLoader, ANegativeDurationOptionIsRejected) {
  LoadOptions o;
  o.duration_s = -1.0;
  const Rejection r = load(variant("seed: 1", "seed: 1"), o);
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.key, "duration");
}

TEST(ScenarioLoader, AgentsResizesAScaleScenario) {
  LoadOptions o;
  o.agents = 40;
  const ScenarioSpec s = loadScenario(kConfig + "/scenarios/scale_grid.yaml", o);
  EXPECT_EQ(s.numAgents(), 40);
  EXPECT_EQ(s.start_positions.size(), 40u);
  o.agents = 3;  // a grid needs d + 2 = 4
  EXPECT_THROW(loadScenario(kConfig + "/scenarios/scale_grid.yaml", o), config::ConfigError);
}

}  // namespace
}  // namespace swarm::scenario
