// A run_info_t whose counts are garbage must never reach the generated
// decoder (it would allocate gigabytes); everything else passes through.
#include <gtest/gtest.h>

#include <vector>

#include "bridge/channels.hpp"
#include "run_timeline.hpp"
#include "bridge/payload_guard.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/signed_envelope_t.hpp"

using swarm::bridge::payloadCountsFit;

namespace {

swarmmsg::run_info_t smallRunInfo() {
  swarmmsg::run_info_t m{};
  m.scenario_name = "s";
  m.dimension = 2;
  m.num_agents = 2;
  m.agent_id = {1, 2};
  m.role = {0, 3};
  m.nominal = {{0, 0, 0}, {1, 0, 0}};
  m.body_radius_m = {0.1f, 0.1f};
  m.num_edges = 1;
  m.edge = {{1, 2}};
  return m;
}

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

// Offset of num_agents in an encoded run_info_t with the given strings.
size_t numAgentsOffset(const swarmmsg::run_info_t& m) {
  return 8 + 8 + (4 + m.scenario_name.size() + 1) + (4 + m.scenario_path.size() + 1) + (4 + m.world_path.size() + 1) + 1;
}

void putBe32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

}  // namespace

TEST(PayloadGuard, AcceptsAWellFormedRunInfo) {
  const auto bytes = encode(smallRunInfo());
  EXPECT_TRUE(payloadCountsFit(swarm::bridge::kRunInfoChannel, bytes.data(), bytes.size()));
}

TEST(PayloadGuard, RejectsCountsThatCannotFit) {
  const swarmmsg::run_info_t m = smallRunInfo();
  auto bytes = encode(m);
  putBe32(bytes, numAgentsOffset(m), 0x7fffffffu);
  EXPECT_FALSE(payloadCountsFit(swarm::bridge::kRunInfoChannel, bytes.data(), bytes.size()));
  putBe32(bytes, numAgentsOffset(m), 0xffffffffu);  // -1
  EXPECT_FALSE(payloadCountsFit(swarm::bridge::kRunInfoChannel, bytes.data(), bytes.size()));
  auto edges = encode(m);
  // num_edges sits before edge[] (1 x 8 bytes) and the tail: 4 doubles, int8 lockstep, int64 seed.
  constexpr size_t kTail = 4 * 8 + 1 + 8;
  putBe32(edges, edges.size() - kTail - 8 - 4, 0x40000000u);
  EXPECT_FALSE(payloadCountsFit(swarm::bridge::kRunInfoChannel, edges.data(), edges.size()));
}

TEST(PayloadGuard, OtherChannelsAndTypesPassThrough) {
  const auto pose = encode(swarmmsg::agent_pose_t{});
  EXPECT_TRUE(payloadCountsFit("SWARM_POSE_1", pose.data(), pose.size()));
  // Another type on the run-info channel: the decoder rejects its fingerprint without allocating.
  EXPECT_TRUE(payloadCountsFit(swarm::bridge::kRunInfoChannel, pose.data(), pose.size()));
}

TEST(PayloadGuard, IngestCountsAndSurvivesGarbageRunInfo) {
  const swarmmsg::run_info_t m = smallRunInfo();
  auto huge = encode(m);
  putBe32(huge, numAgentsOffset(m), 0x7fffffffu);
  auto empty_string = encode(m);
  putBe32(empty_string, 16, 0u);  // scenario_name length 0: the generated decoder would throw
  // A scan with num_beams -1 (inside a sense message): the guard lets it
  // through, the decoder throws std::length_error.
  swarmmsg::drone_sense_t sense{};
  sense.drone_id = sense.state.drone_id = sense.scan.drone_id = 1;
  auto negative = encode(sense);
  // hash, utime, tick, drone_id, the nested state (no hash), then the scan's
  // utime, tick, drone_id, origin_W, max_range_m.
  const size_t state_size = static_cast<size_t>(swarmmsg::drone_state_t{}.getEncodedSize()) - 8;
  const size_t num_beams_at = 8 + 8 + 8 + 4 + state_size + 8 + 8 + 4 + 24 + 4;
  negative[num_beams_at] = negative[num_beams_at + 1] = 0xff;
  swarm::logio::RunTimeline ingest;
  int delivered = 0;
  ingest.on.on_run_info = [&](const swarmmsg::run_info_t&, int64_t) { ++delivered; };
  EXPECT_FALSE(ingest.feed(swarm::bridge::kRunInfoChannel, huge.data(), huge.size(), 0));
  EXPECT_FALSE(ingest.feed(swarm::bridge::kRunInfoChannel, empty_string.data(), empty_string.size(), 0));
  EXPECT_FALSE(ingest.feed("SWARM_SENSE_1", negative.data(), negative.size(), 0));
  const auto good = encode(m);
  EXPECT_TRUE(ingest.feed(swarm::bridge::kRunInfoChannel, good.data(), good.size(), 0));
  EXPECT_EQ(ingest.guard().rejected_by_guard, 2);
  // The decoder itself catches the length_error and counts it as undecodable.
  EXPECT_EQ(ingest.guard().decode_exceptions, 0);
  EXPECT_EQ(ingest.decodeStats().undecodable, 1);
  EXPECT_EQ(delivered, 1);
}

TEST(RunTimelineIngest, SignedEnvelopesAreUnwrapped) {
  swarmmsg::agent_pose_t pose{};
  pose.agent_id = 3;
  pose.tick = 7;
  const auto inner = encode(pose);
  swarmmsg::signed_envelope_t env{};
  env.counter = 1;
  env.payload_size = static_cast<int32_t>(inner.size());
  env.payload = inner;
  const auto bytes = encode(env);
  swarm::logio::RunTimeline ingest;
  int64_t tick = -1;
  ingest.on.on_pose = [&](const swarmmsg::agent_pose_t& m, int64_t) { tick = m.tick; };
  EXPECT_TRUE(ingest.feed("SWARM_POSE_3", bytes.data(), bytes.size(), 0));
  EXPECT_EQ(tick, 7);
  EXPECT_EQ(ingest.guard().unwrapped_envelopes, 1);
  const std::vector<uint8_t> cut(bytes.begin(), bytes.end() - 5);
  EXPECT_FALSE(ingest.feed("SWARM_POSE_3", cut.data(), cut.size(), 0));
  EXPECT_EQ(ingest.guard().bad_envelopes, 1);
}

// A stock lcm-logger writes the launcher's empty warm-up messages when it
// hears them (tools/launch/logger_warmup.hpp): the reader names them, and
// they are not mistaken for another program's traffic.
TEST(RunDecoder, LoggerWarmUpIsCountedApartFromForeignChannels) {
  swarm::logio::RunDecoder decoder;
  EXPECT_FALSE(decoder.feed("LCM_LOGGER_WARMUP_12", nullptr, 0, 0));
  EXPECT_FALSE(decoder.feed("LCM_LOGGER_WARMUP_3", nullptr, 0, 0));
  const uint8_t other[3] = {1, 2, 3};
  EXPECT_FALSE(decoder.feed("SOMEONE_ELSES", other, sizeof other, 0));
  EXPECT_EQ(decoder.stats().logger_warmup, 2);
  EXPECT_EQ(decoder.stats().foreign_channel, 1);
  EXPECT_EQ(decoder.stats().undecodable, 0);
  EXPECT_EQ(decoder.stats().decoded, 0);
}

TEST(PayloadGuard, EnvelopeWithAnImpossiblePayloadSizeIsRejected) {
  swarmmsg::signed_envelope_t env{};
  env.payload_size = 3;
  env.payload = {1, 2, 3};
  auto bytes = encode(env);
  EXPECT_TRUE(payloadCountsFit("SWARM_CMD_2", bytes.data(), bytes.size()));
  putBe32(bytes, 8 + 8 + 8 + 4, 0x7ffffff0u);
  EXPECT_FALSE(payloadCountsFit("SWARM_CMD_2", bytes.data(), bytes.size()));
}
