// --scans-every N: the beams of every N-th tick only, everything else kept.
#include <gtest/gtest.h>

#include <vector>

#include "bridge/decode_exact.hpp"
#include "scan_thinning.hpp"
#include "swarmmsg/drone_sense_t.hpp"

namespace swarm::record {
namespace {

std::vector<uint8_t> senseBytes(int64_t tick) {
  swarmmsg::drone_sense_t m{};
  m.tick = m.state.tick = m.scan.tick = tick;
  m.drone_id = m.state.drone_id = m.scan.drone_id = 3;
  m.state.p_W[0] = 1.25;
  m.scan.max_range_m = 2.0f;
  m.scan.num_beams = 2;
  m.scan.dir_W = {{1, 0, 0}, {0, 1, 0}};
  m.scan.range_m = {1.5f, 2.0f};
  m.scan.status = {1, 0};
  m.scan.hit_W = {{1.5f, 0, 0}, {0, 0, 0}};
  m.scan.num_nearby = 1;
  m.scan.nearby_id = {4};
  m.scan.nearby_p_W = {{1, 1, 1}};
  m.scan.nearby_v_W = {{0, 0, 0}};
  std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

TEST(ScanThinning, KeepsEveryNthTickAsItCame) {
  const auto b = senseBytes(20);
  EXPECT_FALSE(thinnedSense(b.data(), b.size(), 10));
  EXPECT_FALSE(thinnedSense(b.data(), b.size(), 1));  // 1: every scan
}

TEST(ScanThinning, OtherTicksLoseTheirBeamsOnly) {
  const auto b = senseBytes(23);
  const auto thin = thinnedSense(b.data(), b.size(), 10);
  ASSERT_TRUE(thin);
  EXPECT_LT(thin->size(), b.size());
  swarmmsg::drone_sense_t m;
  ASSERT_TRUE(bridge::decodeExact(thin->data(), thin->size(), m));
  EXPECT_EQ(m.tick, 23);
  EXPECT_EQ(m.state.p_W[0], 1.25);  // the state is untouched
  EXPECT_EQ(m.scan.num_beams, 0);
  EXPECT_TRUE(m.scan.status.empty());
  EXPECT_EQ(m.scan.num_nearby, 1);  // relative sensing kept
  EXPECT_EQ(m.scan.nearby_id[0], 4);
}

TEST(ScanThinning, BytesThatAreNotASenseMessageAreWrittenAsTheyCame) {
  const std::vector<uint8_t> junk(40, 0xab);
  EXPECT_FALSE(thinnedSense(junk.data(), junk.size(), 10));
}

}  // namespace
}  // namespace swarm::record
