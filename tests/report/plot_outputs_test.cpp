// Plot data stays bounded for large swarms and the scripts pick the data
// source that gnuplot can draw in reasonable time; CSV down-sampling.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "plot_scripts.hpp"
#include "plot_tracks.hpp"
#include "test_process.hpp"
#include "time_series_csv.hpp"

using namespace swarm::report;
using swarm::report::testing::readFile;
using swarm::report::testing::TempDir;

namespace {

TickFrame frame(int64_t tick, int agents) {
  TickFrame f;
  f.tick = tick;
  f.utime = tick * 10000;
  for (int id = 1; id <= agents; ++id) {
    DroneSample s;
    s.p_W = Eigen::Vector3d(0.01 * static_cast<double>(tick), id, 1.0);
    f.states[id] = s;
  }
  return f;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(PlotTracks, TracksAreDecimatedAndGroupedByAgent) {
  TempDir dir("tracks");
  PlotTracks tracks(/*few_agents=*/0, /*max_points=*/100);
  for (int64_t k = 0; k < 5000; ++k) tracks.onFrame(frame(k, 3));
  tracks.write(dir / "tracks.csv");
  const auto rows = lines(readFile(dir / "tracks.csv"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], "id,t_s,x_m,y_m,z_m,ax_m_s2,ay_m_s2,az_m_s2");
  const long blanks = std::count(rows.begin(), rows.end(), std::string());
  EXPECT_EQ(blanks, 3);  // one block per agent
  const size_t per_agent = (rows.size() - 1 - 3) / 3;
  EXPECT_LE(per_agent, 100u);
  EXPECT_GE(per_agent, 50u);
  EXPECT_EQ(rows[1].substr(0, 11), "1,0.000000,");  // agent 1's block first, from the start
}

TEST(PlotTracks, ASmallSwarmKeepsEverySampleInBlocksByAgent) {
  TempDir dir("tracks_small");
  PlotTracks tracks(/*few_agents=*/14, /*max_points=*/100, /*max_points_few=*/20000);
  for (int64_t k = 0; k < 5000; ++k) tracks.onFrame(frame(k, 3));
  tracks.write(dir / "tracks.csv");
  const auto rows = lines(readFile(dir / "tracks.csv"));
  EXPECT_EQ(rows.size(), 1u + 3 * (5000 + 1));  // header, then each agent's 5000 samples and a blank line
  EXPECT_EQ(tracks.ids(), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(rows[1 + 5001].substr(0, 11), "2,0.000000,");  // agent 2's block follows agent 1's

  // A longer flight than the small swarm's budget keeps every 2nd sample, 4th, ...
  PlotTracks longer(/*few_agents=*/14, /*max_points=*/100, /*max_points_few=*/2000);
  for (int64_t k = 0; k < 5000; ++k) longer.onFrame(frame(k, 3));
  longer.write(dir / "longer.csv");
  const auto rows_longer = lines(readFile(dir / "longer.csv"));
  const size_t per_agent = (rows_longer.size() - 1 - 3) / 3;
  EXPECT_LE(per_agent, 2000u);
  EXPECT_GE(per_agent, 1000u);
}

TEST(PlotScripts, FewAgentsReadTheirOwnBlockManyDrawInOnePass) {
  PlotContext c;
  for (int id = 1; id <= 7; ++id) c.agents.push_back(PlotAgent{id, id == 2 ? "virtual" : "follower"});
  for (int id = 1; id <= 7; ++id) c.track_ids.push_back(id);
  c.xy_max = Eigen::Vector2d(10, 10);
  auto scripts = plotScripts(c, false);
  ASSERT_EQ(scripts.size(), 4u);
  EXPECT_EQ(scripts[0].name, "trajectories");
  // No pass over a whole CSV per agent: each line reads its block of tracks.csv.
  EXPECT_EQ(scripts[0].text.find("column('id')"), std::string::npos);
  EXPECT_NE(scripts[0].text.find("'tracks.csv' every :::0::0 using 'x_m':'y_m' with lines lw 1.5 title '1 follower'"),
            std::string::npos);
  EXPECT_NE(scripts[0].text.find("'' every :::6::6 using 'x_m':'y_m'"), std::string::npos);
  EXPECT_NE(scripts[0].text.find("dt 2 title '2 virtual'"), std::string::npos);
  EXPECT_NE(scripts[2].text.find("'tracks.csv' every :::0::0 using 't_s':'ax_m_s2'"), std::string::npos);
  EXPECT_EQ(scripts[0].text.find("pdfcairo"), std::string::npos);
  for (int id = 8; id <= 40; ++id) c.agents.push_back(PlotAgent{id, "follower"});
  c.use_tracks = true;
  scripts = plotScripts(c, true);
  EXPECT_EQ(scripts[0].text.find("column('id')=="), std::string::npos);
  EXPECT_NE(scripts[0].text.find("'tracks.csv' using 'x_m':'y_m':'id' with lines lw 1 lc variable"), std::string::npos);
  EXPECT_NE(scripts[2].text.find("'tracks.csv' using 't_s':'ax_m_s2':'id'"), std::string::npos);
  EXPECT_NE(scripts[0].text.find("set key off"), std::string::npos);
  EXPECT_NE(scripts[0].text.find("pdfcairo"), std::string::npos);
}

TEST(TimeSeriesCsv, LargeRunsAreDownSampledByTick) {
  TempDir dir("series");
  RunDescription run;
  for (int id = 1; id <= 25; ++id) run.agents[id] = AgentInfo{id, kRoleFollower, Eigen::Vector3d::Zero(), 0.1};
  TimeSeriesCsv csv(dir.path(), 0);
  csv.begin(&run);
  EXPECT_EQ(csv.everyTicks(), 3);  // 25 agents / 10, rounded up
  for (int64_t k = 0; k < 10; ++k) csv.onFrame(frame(k, 25));
  csv.close();
  const auto rows = lines(readFile(dir / "positions.csv"));
  EXPECT_EQ(rows.size(), 1u + 4 * 25);  // ticks 0, 3, 6, 9
  EXPECT_EQ(rows[1].substr(0, 22), "0.000000,1,follower,0.");
  EXPECT_EQ(rows.back().substr(0, 12), "0.090000,25,");
  const auto tracking = lines(readFile(dir / "tracking_error.csv"));
  ASSERT_EQ(tracking.size(), 5u);
  EXPECT_EQ(tracking[0].substr(0, 30), "t_s,formation_error_m,e_1_m,e_");
  EXPECT_EQ(tracking[1].substr(0, 10), "0.000000,,");  // no formation error computed: empty field
}
