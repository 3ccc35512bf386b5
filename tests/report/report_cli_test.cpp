// swarm-report on a synthetic log with known geometry: the metrics.json values,
// the CSV columns and sizes, and the plots.
#include <gtest/gtest.h>

#include <octomap/OcTree.h>

#include <filesystem>
#include <sstream>

#include "gnuplot_runner.hpp"
#include "synthetic_run.hpp"
#include "test_process.hpp"

using namespace swarm::report::testing;
namespace fs = std::filesystem;

namespace {

std::string firstLine(const std::string& path) {
  std::istringstream s(readFile(path));
  std::string line;
  std::getline(s, line);
  return line;
}

size_t lineCount(const std::string& path) {
  const std::string text = readFile(path);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A wall across y at x = 8..8.5, from the ground to 3 m, and a block at 10 m
// height that is outside the flight band (altitude 1 m).
void writeWorld(const std::string& path) {
  octomap::OcTree tree(0.25);
  for (double x = 8.125; x < 8.5; x += 0.25)
    for (double y = -3.875; y < 4.0; y += 0.25)
      for (double z = 0.125; z < 3.0; z += 0.25) tree.updateNode(octomap::point3d(x, y, z), true);
  tree.updateNode(octomap::point3d(5.125, 0.125, 10.125), true);
  tree.updateInnerOccupancy();
  tree.toMaxLikelihood();
  tree.prune();
  ASSERT_TRUE(tree.writeBinary(path));
}

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("cli");
    writeSyntheticLog(*dir_ / "run.lcmlog", syntheticRun());
    writeWorld(*dir_ / "world.bt");
    rc_ = runProcess({SWARM_REPORT_BIN, *dir_ / "run.lcmlog", "--out", *dir_ / "out", "--world", *dir_ / "world.bt"},
                     *dir_ / "stdout.txt", *dir_ / "stderr.txt", 60);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string out(const std::string& name) { return *dir_ / ("out/" + name); }
  static TempDir* dir_;
  static int rc_;
};
TempDir* ReportCli::dir_ = nullptr;
int ReportCli::rc_ = -1;

}  // namespace

TEST_F(ReportCli, ExitsZeroAndPrintsASummary) {
  EXPECT_EQ(rc_, 0) << readFile(*dir_ / "stderr.txt");
  const std::string summary = readFile(*dir_ / "stdout.txt");
  EXPECT_NE(summary.find("synthetic_known_geometry"), std::string::npos) << summary;
  EXPECT_NE(summary.find("convergence time           3.00 s"), std::string::npos) << summary;
}

TEST_F(ReportCli, MetricsJsonHasTheKnownValues) {
  const nlohmann::json m = readJson(out("metrics.json"));
  EXPECT_EQ(m["agents"], Expected::kAgents);
  EXPECT_EQ(m["physical_drones"], Expected::kPhysical);
  EXPECT_NEAR(m["duration_s"].get<double>(), 13.99, 1e-9);
  EXPECT_EQ(m["collisions"], Expected::kCollisions);
  EXPECT_EQ(m["collisions_obstacle"], Expected::kCollisionsObstacle);
  EXPECT_EQ(m["collisions_drone"], Expected::kCollisionsDrone);
  EXPECT_NEAR(m["min_interdrone_distance_m"].get<double>(), Expected::kMinInterdrone, 1e-9);
  EXPECT_EQ(m["min_interdrone_pair"], (nlohmann::json{Expected::kMinPairA, Expected::kMinPairB}));
  EXPECT_NEAR(m["min_obstacle_clearance_m"].get<double>(), Expected::kMinClearance, 1e-6);
  EXPECT_NEAR(m["formation_error_max_m"].get<double>(), Expected::kErrorMax, 1e-9);
  EXPECT_NEAR(m["formation_error_final_m"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(m["convergence_time_s"].get<double>(), Expected::kConvergence, 1e-9);
  EXPECT_EQ(m["deadline_misses"], Expected::kDeadlineMisses);
  EXPECT_EQ(m["messages_dropped"], Expected::kMessagesDropped);
  EXPECT_EQ(m["messages_dropped_detail"]["sim_commands_lost"], Expected::kSimCommandsLost);
  EXPECT_EQ(m["failsafe_events"], Expected::kFailsafes);
  EXPECT_EQ(m["avoidance_episodes"], 1);
  EXPECT_NEAR(m["avoidance"][0]["start_s"].get<double>(), Expected::kAvoidStart, 1e-9);
  EXPECT_NEAR(m["avoidance"][0]["end_s"].get<double>(), Expected::kAvoidEnd, 1e-9);
  EXPECT_NEAR(m["peak_error_during_avoidance_m"].get<double>(), Expected::kAvoidPeak, 1e-9);
  EXPECT_NEAR(m["recovery_time_s"].get<double>(), Expected::kRecovery, 1e-9);
  EXPECT_EQ(m["per_drone"].size(), 7u);
  EXPECT_EQ(m["per_drone"]["2"]["role"], "virtual");
  EXPECT_NEAR(m["per_drone"]["4"]["min_clearance_m"].get<double>(), Expected::kDrone4MinClearance, 1e-6);
  EXPECT_NEAR(m["per_drone"]["7"]["max_tracking_error_m"].get<double>(), 1.25, 1e-9);
  EXPECT_EQ(m["per_drone"]["6"]["processes"], 2);
  EXPECT_EQ(m["decode"]["undecodable"], 0);
  EXPECT_EQ(m["log"]["damaged"], false);
}

TEST_F(ReportCli, CsvFilesHaveTheDocumentedColumnsAndEveryTick) {
  EXPECT_EQ(firstLine(out("positions.csv")), "t_s,id,role,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s");
  EXPECT_EQ(lineCount(out("positions.csv")), 1 + 1400u * 7);
  EXPECT_EQ(firstLine(out("targets.csv")), "t_s,id,x_star_m,y_star_m,z_star_m");
  EXPECT_EQ(firstLine(out("tracking_error.csv")), "t_s,formation_error_m,e_4_m,e_5_m,e_6_m,e_7_m");
  EXPECT_EQ(lineCount(out("tracking_error.csv")), 1 + 1400u);
  EXPECT_EQ(firstLine(out("accelerations.csv")), "t_s,id,ax_m_s2,ay_m_s2,az_m_s2");
  EXPECT_EQ(firstLine(out("ranges.csv")), "t_s,id,min_range_m,hits");
  EXPECT_EQ(lineCount(out("ranges.csv")), 1 + 1400u * 5);
  EXPECT_EQ(firstLine(out("safety.csv")), "t_s,min_clearance_m,min_interdrone_m");
  EXPECT_EQ(firstLine(out("events.csv")), "t_s,source,kind,drone_id,other_id,x_m,y_m,z_m,value,detail");
  const std::string events = readFile(out("events.csv"));
  EXPECT_NE(events.find("7.000000,sim,collision_obstacle,5,0"), std::string::npos);
  EXPECT_NE(events.find("6.000000,report,avoidance_start"), std::string::npos);
  EXPECT_NE(events.find("9.000000,report,recovered"), std::string::npos);
  // Row at t = 12 s of tracking_error.csv: the planted 1.25 m of follower 7.
  EXPECT_NE(readFile(out("tracking_error.csv")).find("\n12.000000,1.25000,0.00000,0.00000,0.00000,1.25000\n"),
            std::string::npos);
}

TEST_F(ReportCli, ObstaclesInTheFlightBandOnly) {
  const std::string cells = readFile(out("obstacles.csv"));
  EXPECT_EQ(firstLine(out("obstacles.csv")), "x_m,y_m,size_m");
  EXPECT_NE(cells.find("8.2500,"), std::string::npos);  // pruned into 0.5 m cells
  EXPECT_EQ(cells.find("5.125"), std::string::npos);  // the block at 10 m height is not in the band
}

TEST_F(ReportCli, PlotsAreDrawnWhenGnuplotIsInstalled) {
  for (const char* s : {"trajectories", "tracking_error", "accelerations", "safety"})
    EXPECT_TRUE(fs::exists(out(std::string("plots/") + s + ".gp"))) << s;
  const nlohmann::json m = readJson(out("metrics.json"));
  if (swarm::report::findOnPath("gnuplot").empty()) {
    // The report says so; the drawing itself is not tested here, and the
    // run shows it as skipped rather than passed.
    EXPECT_NE(readFile(*dir_ / "stderr.txt").find("gnuplot not installed"), std::string::npos);
    GTEST_SKIP() << "gnuplot is not on PATH: the plots were not drawn (apt-get install gnuplot-nox)";
  }
  for (const char* s : {"trajectories", "tracking_error", "accelerations", "safety"}) {
    const std::string png = out(std::string("plots/") + s + ".png");
    ASSERT_TRUE(fs::exists(png)) << readFile(out("plots/gnuplot.log"));
    EXPECT_GT(fs::file_size(png), 5000u) << s;
    EXPECT_EQ(readFile(png).substr(1, 3), "PNG");
  }
  EXPECT_EQ(m["outputs"]["images"].size(), 8u);  // PNG + PDF each
}
