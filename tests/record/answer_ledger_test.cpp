// The recorder's account of the lockstep barrier (tools/record): which ticks
// the log holds, decoded from the bytes it writes, plain and signed, and what
// it refuses to count (garbage, forged ticks ahead of the run).
#include <gtest/gtest.h>

#include "answer_ledger.hpp"
#include "bridge/auth.hpp"
#include "bridge/channels.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"
#include "tick_decode.hpp"

namespace swarm::record {
namespace {

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

swarmmsg::sim_tick_t tickMsg(int64_t k) {
  swarmmsg::sim_tick_t t{};
  t.tick = k;
  t.dt_control_us = 10000;
  t.utime = k * 10000;
  t.lockstep = 1;
  t.running = 1;
  return t;
}

TEST(AnswerLedger, PhysicalDronesAnswerWithCommandsVirtualLeadersWithPoses) {
  AnswerLedger ledger({1, 4}, {2});
  EXPECT_EQ(ledger.answerKind(bridge::commandChannel(1)), "CMD");
  EXPECT_EQ(ledger.answerKind(bridge::poseChannel(2)), "POSE");
  EXPECT_EQ(ledger.answerKind(bridge::kTickChannel), "TICK");
  EXPECT_FALSE(ledger.answerKind(bridge::poseChannel(1)));     // a physical drone's pose is not its answer
  EXPECT_FALSE(ledger.answerKind(bridge::commandChannel(2)));  // a virtual leader has no command
  EXPECT_FALSE(ledger.answerKind(bridge::statusChannel(4)));
  EXPECT_FALSE(ledger.answerKind(bridge::commandChannel(9)));  // not in the run

  EXPECT_EQ(ledger.simTick(), -1);
  for (const auto& [id, tick] : ledger.answered()) EXPECT_EQ(tick, -1) << id;
  EXPECT_TRUE(ledger.written(bridge::kTickChannel, 0));
  EXPECT_TRUE(ledger.written(bridge::commandChannel(1), 0));
  EXPECT_FALSE(ledger.written(bridge::commandChannel(1), 0));  // the same tick again: nothing advanced
  EXPECT_TRUE(ledger.written(bridge::poseChannel(2), 0));
  EXPECT_EQ(ledger.answered().at(1), 0);
  EXPECT_EQ(ledger.answered().at(2), 0);
  EXPECT_EQ(ledger.answered().at(4), -1);
  EXPECT_FALSE(ledger.written(bridge::statusChannel(4), 0));
}

TEST(AnswerLedger, AnAnswerMayPrecedeItsTickButNoMoreThanOneTickAhead) {
  AnswerLedger ledger({1}, {});
  // The command of tick 0 can be read before SWARM_TICK 0 (other socket).
  EXPECT_TRUE(ledger.written(bridge::commandChannel(1), 0));
  // A forged command for tick 50 cannot be true: tick 1 has not started.
  EXPECT_FALSE(ledger.written(bridge::commandChannel(1), 50));
  EXPECT_EQ(ledger.answered().at(1), 0);
  EXPECT_TRUE(ledger.written(bridge::kTickChannel, 0));
  EXPECT_TRUE(ledger.written(bridge::commandChannel(1), 1));
  EXPECT_FALSE(ledger.written(bridge::commandChannel(1), 0));  // older: the newest stays
  EXPECT_EQ(ledger.answered().at(1), 1);
}

TEST(TickDecode, ReadsTheTickOfEachBarrierTypePlainAndSigned) {
  swarmmsg::command_t c{};
  c.tick = 42;
  c.drone_id = 1;
  swarmmsg::agent_pose_t p{};
  p.tick = 17;
  p.agent_id = 2;
  const auto cb = encode(c), pb = encode(p), tb = encode(tickMsg(7));
  EXPECT_EQ(decodeTick("CMD", cb.data(), cb.size()), 42);
  EXPECT_EQ(decodeTick("POSE", pb.data(), pb.size()), 17);
  EXPECT_EQ(decodeTick("TICK", tb.data(), tb.size()), 7);
  EXPECT_FALSE(decodeTick("POSE", cb.data(), cb.size()));  // another type
  EXPECT_FALSE(decodeTick("CMD", cb.data(), cb.size() - 1));  // truncated

  bridge::Authenticator auth(std::vector<uint8_t>(32, 7), 1);
  const std::vector<uint8_t> signed_cmd = auth.sign(bridge::commandChannel(1), cb.data(), cb.size(), 1'000'000);
  EXPECT_EQ(decodeTick("CMD", signed_cmd.data(), signed_cmd.size()), 42);
}

TEST(TickDecode, RefusesGarbageThatCarriesAValidFingerprint) {
  // A SWARM_TICK whose time does not match its tick (the Bus's check).
  swarmmsg::sim_tick_t t = tickMsg(1000);
  t.utime = 5;
  const auto tb = encode(t);
  EXPECT_FALSE(decodeTick("TICK", tb.data(), tb.size()));
  // A signed envelope declaring a payload far larger than the packet.
  swarmmsg::command_t c{};
  c.tick = 3;
  const auto cb = encode(c);
  bridge::Authenticator auth(std::vector<uint8_t>(32, 7), 1);
  std::vector<uint8_t> env = auth.sign(bridge::commandChannel(1), cb.data(), cb.size(), 1'000'000);
  // payload_size sits after the fingerprint (8), wall_utime (8), counter (8) and key_id (4).
  env[28] = 0x7f;
  EXPECT_FALSE(decodeTick("CMD", env.data(), env.size()));
  env[28] = 0xff;  // negative
  EXPECT_FALSE(decodeTick("CMD", env.data(), env.size()));
  EXPECT_FALSE(decodeTick("CMD", nullptr, 0));
}

}  // namespace
}  // namespace swarm::record
