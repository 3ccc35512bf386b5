// RunTimeline on a small synthetic log written here with known answers:
// late is not lost, duplicates are apart, affine streams are per source,
// sizes add up to the file, damage is counted and never fatal, and the
// formation target is core/formation's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bridge/channels.hpp"
#include "formation/affine.hpp"
#include "formation_target.hpp"
#include "log_reader.hpp"
#include "run_timeline.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"

namespace swarm::logio {
namespace {

template <class Msg>
void put(LogWriter& w, int64_t t_us, const std::string& channel, const Msg& m) {
  std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  w.write(t_us, channel, b.data(), b.size());
}

swarmmsg::agent_pose_t pose(int id, int64_t seq) {
  swarmmsg::agent_pose_t p{};
  p.agent_id = id;
  p.seq = seq;
  p.tick = seq;
  p.utime = seq * 10000;
  return p;
}

swarmmsg::affine_t affine(int source, int64_t seq) {
  swarmmsg::affine_t a{};
  a.source_id = source;
  a.seq = seq;
  a.tick = seq;
  a.dimension = 2;
  for (int i = 0; i < 3; ++i) a.A[i][i] = 1.0;
  return a;
}

swarmmsg::drone_sense_t sense(int id, int64_t tick, int beams) {
  swarmmsg::drone_sense_t s{};
  s.drone_id = s.state.drone_id = s.scan.drone_id = id;
  s.tick = s.state.tick = s.scan.tick = tick;
  s.scan.num_beams = static_cast<int16_t>(beams);
  s.scan.dir_W.assign(beams, {1.0f, 0.0f, 0.0f});
  s.scan.range_m.assign(beams, 2.0f);
  s.scan.status.assign(beams, 0);
  s.scan.hit_W.assign(beams, {0.0f, 0.0f, 0.0f});
  return s;
}

class RunTimelineTest : public ::testing::Test {
 protected:
  std::string path_ = (std::filesystem::temp_directory_path() /
                       ("run_timeline_test_" + std::to_string(::getpid()) + ".lcmlog")).string();
  void TearDown() override { std::filesystem::remove(path_); }
};

TEST_F(RunTimelineTest, ALatePoseIsLateNotLostAndAHoleIsLost) {
  {
    LogWriter w(path_);
    // Agent 4: 0 1 3 2 (late: arrived after 3) 3 (duplicate) 5 (4 never arrives: lost).
    for (int64_t s : {0, 1, 3, 2, 3, 5}) put(w, 1000 + s, bridge::poseChannel(4), pose(4, s));
  }
  RunTimeline tl;
  int delivered = 0;
  tl.on.on_pose = [&](const swarmmsg::agent_pose_t&, int64_t) { ++delivered; };
  const LogPass pass = tl.read(path_);
  ASSERT_TRUE(pass.open_error.empty());
  EXPECT_EQ(delivered, 6);  // the timeline counts; it hands every message on
  const SequenceCounts& c = tl.sequences().at(bridge::poseChannel(4)).tracker.counts();
  EXPECT_EQ(c.received, 6);
  EXPECT_EQ(c.late, 1);
  EXPECT_EQ(c.duplicate, 1);
  EXPECT_EQ(c.lost, 1);
}

TEST_F(RunTimelineTest, AffineSequencesArePerSource) {
  {
    LogWriter w(path_);
    // The pilot (1) publishes 0..4; its successor (2) takes over at 3 with its own numbering from 0.
    for (int64_t s = 0; s < 5; ++s) put(w, 1000 + s, bridge::kAffineChannel, affine(1, s));
    for (int64_t s = 0; s < 3; ++s) put(w, 2000 + s, bridge::kAffineChannel, affine(2, s));
  }
  RunTimeline tl;
  tl.read(path_);
  const auto& seqs = tl.sequences();
  ASSERT_EQ(seqs.count("SWARM_AFFINE/1"), 1u);
  ASSERT_EQ(seqs.count("SWARM_AFFINE/2"), 1u);
  for (const char* key : {"SWARM_AFFINE/1", "SWARM_AFFINE/2"}) {
    const SequenceCounts& c = seqs.at(key).tracker.counts();
    EXPECT_EQ(c.lost + c.late + c.duplicate, 0) << key;  // one stream would have called 0..2 of source 2 duplicates
  }
  EXPECT_EQ(seqs.at("SWARM_AFFINE/2").source_id, 2);
  EXPECT_EQ(seqs.at("SWARM_AFFINE/2").channel, bridge::kAffineChannel);
}

TEST_F(RunTimelineTest, SizesAddUpToTheFileAndCountTheScans) {
  const int beams = 32;
  {
    LogWriter w(path_);
    for (int64_t k = 0; k < 10; ++k) {
      put(w, 1000 + k, bridge::senseChannel(1), sense(1, k, beams));
      put(w, 1000 + k, bridge::poseChannel(1), pose(1, k));
    }
    const char foreign[] = "hello";
    w.write(5000, "OTHER_PROGRAM", foreign, sizeof foreign);
  }
  RunTimeline tl;
  tl.read(path_);
  int64_t total = 0;
  for (const auto& [ch, s] : tl.channelSizes()) total += s.bytes;
  EXPECT_EQ(total, static_cast<int64_t>(std::filesystem::file_size(path_)));
  const auto kinds = tl.sizesByKind();
  EXPECT_EQ(kinds.at("SENSE").events, 10);
  EXPECT_EQ(kinds.at("POSE").events, 10);
  EXPECT_EQ(kinds.at("OTHER_PROGRAM").events, 1);
  // Each scan: header fields plus 32 beams of 12 + 4 + 1 + 12 bytes.
  EXPECT_EQ(tl.rangeScanBytes(), 10 * sense(1, 0, beams).scan._getEncodedSizeNoHash());
  EXPECT_GT(tl.rangeScanBytes(), 10 * beams * 29);
  EXPECT_LT(tl.rangeScanBytes(), kinds.at("SENSE").bytes);
}

TEST_F(RunTimelineTest, GarbageIsCountedNeverFatal) {
  {
    LogWriter w(path_);
    put(w, 1000, bridge::poseChannel(2), pose(2, 0));
    // A pose fingerprint followed by garbage, and a scan claiming 30000 beams in a few bytes.
    std::vector<uint8_t> bad(16, 0xff);
    std::vector<uint8_t> ok(static_cast<size_t>(pose(2, 1).getEncodedSize()));
    pose(2, 1).encode(ok.data(), 0, static_cast<int>(ok.size()));
    std::copy(ok.begin(), ok.begin() + 8, bad.begin());
    w.write(1001, bridge::poseChannel(2), bad.data(), bad.size());
    swarmmsg::drone_sense_t s = sense(2, 0, 4);
    std::vector<uint8_t> b(static_cast<size_t>(s.getEncodedSize()));
    s.encode(b.data(), 0, static_cast<int>(b.size()));
    b.resize(b.size() / 2);  // cut short
    w.write(1002, bridge::senseChannel(2), b.data(), b.size());
  }
  RunTimeline tl;
  const LogPass pass = tl.read(path_);
  EXPECT_TRUE(pass.open_error.empty());
  EXPECT_EQ(tl.events(), 3);
  EXPECT_EQ(tl.decodeStats().decoded, 1);
  const GuardStats& g = tl.guard();
  EXPECT_EQ(tl.decodeStats().undecodable + g.rejected_by_guard + g.decode_exceptions, 2);
}

TEST_F(RunTimelineTest, AMissingFileIsAnErrorNotAThrow) {
  RunTimeline tl;
  const LogPass pass = tl.read(path_ + ".none");
  EXPECT_FALSE(pass.open_error.empty());
  EXPECT_EQ(tl.events(), 0);
}

// The target the tools draw and judge is the agents' own: formation::affineTarget.
TEST(FormationTarget, IsCoreFormationsTargetFunction) {
  AffineMap map;
  map.dimension = 3;
  map.A << 0.5, -1.0, 0.2,  //
      1.0, 0.5, 0.0,        //
      0.0, 0.3, 1.0;
  map.b << 4.0, -2.0, 1.5;
  const Eigen::Vector3d r(1.0, 2.0, -0.5);
  formation::AffineState s;
  s.A = map.A;
  s.b = map.b;
  EXPECT_EQ(targetPosition(map, r, 0.0), formation::affineTarget(s, r).p_W);  // bit for bit
  EXPECT_TRUE(targetPosition(map, r, 0.0).isApprox(map.A * r + map.b));
  // A drone 3-4-5 off its target in x, y.
  const Eigen::Vector3d p = map.A * r + map.b + Eigen::Vector3d(3.0, 4.0, 0.0);
  EXPECT_DOUBLE_EQ(trackingError(map, r, p), 5.0);
}

TEST(FormationTarget, PlanarFormationIgnoresTheThirdRowAndColumn) {
  AffineMap map;
  map.dimension = 2;
  map.A << 2.0, 0.0, 7.0,  //
      0.0, 3.0, 7.0,       //
      7.0, 7.0, 7.0;       // outside the 2x2 block: ignored, as affine.hpp defines 2D
  map.b << 1.0, -1.0, 9.0;
  const Eigen::Vector3d p = targetPosition(map, Eigen::Vector3d(1.0, 1.0, 4.0), 1.2);
  EXPECT_EQ(p, Eigen::Vector3d(3.0, 2.0, 1.2));
  EXPECT_EQ(affineStateOf(map).A, (Eigen::Matrix3d() << 2, 0, 0, 0, 3, 0, 0, 0, 1).finished());
  EXPECT_DOUBLE_EQ(trackingError(map, Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d(3.0, 2.0, 50.0)), 0.0);
}

}  // namespace
}  // namespace swarm::logio
