// Regression tests of the paper's experiments through the real system:
// swarm-launch runs each scenario of config/experiments.yaml (the stock
// lcm-logger, swarm-sim and one swarm-agent per agent over LCM, in this
// test's private network namespace) and swarm-report's metrics must show
// what the paper promises and the file states: no collision, clearance above
// the stated margin, the formation formed by the stated time and formed again
// after the obstacles. The mode comes from SWARM_EXPERIMENT_MODE (lockstep in
// CI; the `slow` label runs them in real time).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <optional>
#include <vector>

#include "run_helpers.hpp"

using namespace swarm::systest;

namespace {

struct Experiment {
  std::string scenario;
  double converge_by_s = 0;
  std::optional<double> recover_by_s, min_clearance_m, max_peak_error_m, max_mean_error_m, max_wing_span_ratio;
  double min_drone_distance_m = 1.0;  // the collision-avoidance radius
  int64_t min_reconfiguring_ticks = 0;
};

std::optional<double> optionalDouble(const YAML::Node& e, const char* key) {
  if (!e[key]) return std::nullopt;
  return e[key].as<double>();
}

std::vector<Experiment> loadExperiments() {
  std::vector<Experiment> out;
  const YAML::Node root = YAML::LoadFile(source("config/experiments.yaml"));
  for (const YAML::Node& e : root["experiments"]) {
    Experiment x;
    x.scenario = e["scenario"].as<std::string>();
    x.converge_by_s = e["converge_by_s"].as<double>();
    x.recover_by_s = optionalDouble(e, "recover_by_s");
    x.min_clearance_m = optionalDouble(e, "min_clearance_m");
    x.max_peak_error_m = optionalDouble(e, "max_peak_error_m");
    x.max_mean_error_m = optionalDouble(e, "max_mean_error_m");
    x.max_wing_span_ratio = optionalDouble(e, "max_wing_span_ratio");
    if (e["min_drone_distance_m"]) x.min_drone_distance_m = e["min_drone_distance_m"].as<double>();
    if (e["min_reconfiguring_ticks"]) x.min_reconfiguring_ticks = e["min_reconfiguring_ticks"].as<int64_t>();
    out.push_back(x);
  }
  return out;
}

std::string mode() {
  const char* m = std::getenv("SWARM_EXPERIMENT_MODE");
  return m ? m : "lockstep";
}

// The avoidance episodes that start once the formation has formed: the
// obstacles. The take-off, where drones also push apart, ends before the
// "formed at" column of the README's table, and an episode there says
// nothing about obstacles. None when the formation never formed.
std::vector<nlohmann::json> avoidingOnceFormed(const nlohmann::json& m) {
  std::vector<nlohmann::json> out;
  if (m["convergence_time_s"].is_null() || !m.contains("avoidance")) return out;
  const double formed_s = m["convergence_time_s"].get<double>();
  for (const auto& e : m["avoidance"])
    if (e["start_s"].get<double>() >= formed_s) out.push_back(e);
  return out;
}

// Peak formation error over those episodes; nothing without one.
std::optional<double> peakAvoidingOnceFormed(const nlohmann::json& m) {
  std::optional<double> peak;
  for (const auto& e : avoidingOnceFormed(m))
    if (!e["peak_formation_error_m"].is_null())
      peak = std::max(peak.value_or(0.0), e["peak_formation_error_m"].get<double>());
  return peak;
}

nlohmann::json fly(const std::string& scenario) {
  const std::string dir = freshDir("experiments-" + mode() + "/" + scenario);
  const RunResult r = runLaunch({source("config/scenarios/" + scenario + ".yaml"), "--mode", mode()}, dir, 900);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return readJson(dir + "/metrics.json");
}

class Paper : public ::testing::TestWithParam<Experiment> {};

TEST_P(Paper, Experiment) {
  const Experiment& x = GetParam();
  const nlohmann::json m = fly(x.scenario);
  SCOPED_TRACE(x.scenario);
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  if (x.min_clearance_m) EXPECT_GE(m["min_obstacle_clearance_m"].get<double>(), *x.min_clearance_m);
  ASSERT_FALSE(m["convergence_time_s"].is_null()) << "the formation never formed";
  EXPECT_LE(m["convergence_time_s"].get<double>(), x.converge_by_s);
  EXPECT_LT(m["formation_error_final_m"].get<double>(), m["tolerance_m"].get<double>());
  EXPECT_GE(m["min_interdrone_distance_m"].get<double>(), x.min_drone_distance_m);
  if (x.max_mean_error_m) {
    ASSERT_FALSE(m["formation_error_mean_after_convergence_m"].is_null());
    EXPECT_LE(m["formation_error_mean_after_convergence_m"].get<double>(), *x.max_mean_error_m);
  }
  if (x.max_peak_error_m) {
    const std::optional<double> peak = peakAvoidingOnceFormed(m);
    ASSERT_TRUE(peak.has_value()) << "no avoidance episode once formed";
    EXPECT_LE(*peak, *x.max_peak_error_m);
  }
  if (x.max_wing_span_ratio) {
    ASSERT_FALSE(m["wing_span_min_avoiding_m"].is_null() || m["wing_span_formed_m"].is_null());
    const double ratio = m["wing_span_min_avoiding_m"].get<double>() / m["wing_span_formed_m"].get<double>();
    EXPECT_LE(ratio, *x.max_wing_span_ratio) << "the wings did not contract: narrowest "
                                             << m["wing_span_min_avoiding_m"] << " m of " << m["wing_span_formed_m"];
  }
  EXPECT_GE(m["reconfiguring_ticks"].get<int64_t>(), x.min_reconfiguring_ticks) << "eq. 17 never acted";
  if (x.recover_by_s) {
    // At least one episode once formed (an obstacle met: a take-off episode
    // alone would let a run that never met its obstacle pass); every episode
    // ends with the shape back, and the last one by the stated time.
    ASSERT_FALSE(avoidingOnceFormed(m).empty())
        << "no avoidance episode once formed (" << m["avoidance"].size()
        << " in all): the obstacle was never met, nothing to recover from";
    double last = 0;
    for (const auto& e : m["avoidance"]) {
      ASSERT_FALSE(e["recovered_at_s"].is_null()) << "not recovered after the episode at " << e["start_s"];
      last = std::max(last, e["recovered_at_s"].get<double>());
    }
    EXPECT_LE(last, *x.recover_by_s);
  }
}

std::string nameOf(const ::testing::TestParamInfo<Experiment>& info) { return info.param.scenario; }

INSTANTIATE_TEST_SUITE_P(Experiments, Paper, ::testing::ValuesIn(loadExperiments()), nameOf);

// The paper's central claim (section 3.2): with one real pilot and virtual
// leaders the formation stays closer to its shape while avoiding than with
// real leaders that avoid obstacles themselves: the bound is half
// the real leaders' peak error. Shown where the drones avoid on their own
// (the reactive pair, planner off): with the planner the leaders' targets
// are moved off the block and the two differ little (README, results).
TEST(Claim, VirtualLeadersKeepTheShapeBetterThanRealOnes) {
  const std::optional<double> virt = peakAvoidingOnceFormed(fly("paper_one_side_reactive"));
  const std::optional<double> real = peakAvoidingOnceFormed(fly("paper_real_leaders_reactive"));
  ASSERT_TRUE(virt && real) << "both runs must meet the obstacle once formed";
  EXPECT_GT(*real, 2.0 * *virt) << "virtual " << *virt << " m, real " << *real << " m";
}

}  // namespace
