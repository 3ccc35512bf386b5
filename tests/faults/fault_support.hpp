// What every fault test shares: the scenario and LCM URL they fly, shell
// helpers for the namespace script (tools/netfault/netns.sh), a watcher of
// the simulation clock (to inject a fault at a simulated time, whatever the
// start-up took), the formation-error series of a run, and the result row
// each test writes to $SWARM_FAULT_RESULTS_DIR for swarm-faults' table.
//
// Every test runs inside tests/netns_run.sh: a private network + PID
// namespace of its own, so what it builds (namespaces, bridge, relay) and
// whatever it leaves running die with it.
#pragma once

#include <Eigen/Core>

#include <map>
#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <lcm/lcm-cpp.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace swarm::faulttest {

/// The shipped scenario the fault tests fly (the paper's 7 agents, free space):
/// the faults are injected into the system as users run it.
constexpr const char* kScenario = "config/scenarios/paper_free_space.yaml";
constexpr int kAgents = 7;
constexpr double kTolerance_m = 0.2;    // the scenario's metrics.tolerance_m
constexpr double kBodyRadius_m = 0.39;  // Iris airframe: two bodies touch at 2 x this

/// The scenario's default LCM URL (mpudpm, its port range) with the given ttl.
std::string lcmUrl(int ttl);

/// Runs `cmd` with bash; returns its exit status (-1 if it could not run).
int sh(const std::string& cmd);
/// The standard output of `cmd` (bash), trailing newline removed.
std::string shOutput(const std::string& cmd);
/// "bash <source>/tools/netfault/netns.sh".
std::string netnsScript();
/// Absolute path of a binary built next to the tests.
std::string binary(const std::string& name);

/// Listens to SWARM_TICK on `url` (from the namespace the test runs in).
class SimClock {
 public:
  explicit SimClock(const std::string& url);
  ~SimClock();
  /// Waits until the simulation time reaches t_s; false after timeout_s of wall time.
  bool waitFor(double t_s, double timeout_s);
  double now_s() const { return t_s_; }

 private:
  void onTick(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  std::unique_ptr<lcm::LCM> lcm_;
  double t_s_ = -1;
};

/// The formation error over time (DIR/tracking_error.csv written by swarm-report):
/// the column "formation_error_m" (all followers) or "e_<id>_m" (one follower).
struct ErrorSeries {
  std::vector<std::pair<double, double>> samples;  // (t [s], error [m])
  static ErrorSeries read(const std::string& run_dir, const std::string& column = "formation_error_m");
  /// First t >= after_s from which the error stays below tol for hold_s (or to
  /// the end of the run, if that is at least min_tail_s); -1 when never.
  double settledAfter(double after_s, double tol_m, double hold_s, double min_tail_s = 1.0) const;
  /// Largest error in [from_s, to_s] (-1 without samples).
  double maxIn(double from_s, double to_s) const;
};

/// Every drone's position over time from DIR/positions.csv (swarm-report).
struct PositionTrack {
  struct Sample {
    double t_s;
    Eigen::Vector3d p_W;
  };
  std::map<int, std::vector<Sample>> by_id;
  static PositionTrack read(const std::string& run_dir);
  /// The position of `id` at the first sample at or after t_s (nullopt: none).
  std::optional<Eigen::Vector3d> at(int id, double t_s) const;
  /// The closest approach of drones a and b in [from_s, to_s] (distance [m], time [s]).
  std::pair<double, double> closest(int a, int b, double from_s, double to_s) const;
  /// The largest horizontal distance of `id` from `from_W` in [from_s, to_s].
  double farthestHorizontal(int id, const Eigen::Vector3d& from_W, double from_s, double to_s) const;
};

/// DIR/launch_events.jsonl, one object per line.
std::vector<nlohmann::json> launchEvents(const std::string& run_dir);
/// The events of `kind` (for `agent_id` when > 0).
std::vector<nlohmann::json> eventsOfKind(const std::vector<nlohmann::json>& events, const std::string& kind,
                                         int agent_id = 0);

/// Where the result rows go: $SWARM_FAULT_RESULTS_DIR or <build>/fault-results.
std::string resultsDir();

/// A fault test: fill row_ as the test learns things; TearDown writes it
/// (with "passed" = no failure), even when an assertion ended the test early.
class FaultTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  /// What the table says about this test.
  void describe(const std::string& fault, const std::string& injected);
  /// collisions, messages rejected/dropped, formation error, min distance (and
  /// a few more) from a run's metrics.json.
  void takeMetrics(const nlohmann::json& metrics);
  /// A flight that bad input must have left unharmed: its metrics go in the
  /// row, with `rejected` (what the processes refused), and it had no
  /// collision and ended within 0.2 m of its formation.
  void expectUnharmed(const nlohmann::json& metrics, int64_t rejected);
  /// Adds a sentence to the "behaviour" column.
  void behaviour(const std::string& sentence);
  nlohmann::json row_;
};

/// "12.3" (fixed, `digits` decimals).
std::string fmt(double v, int digits = 2);

}  // namespace swarm::faulttest
