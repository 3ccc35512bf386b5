#include <gtest/gtest.h>

#include "render/tick_assembler.hpp"

namespace swarm::render {
namespace {

// A message of tick k at t = k * 10 ms.
template <class Msg>
Msg at(int64_t tick) {
  Msg m{};
  m.tick = tick;
  m.utime = tick * 10000;
  return m;
}

swarmmsg::drone_state_t state(int64_t tick, int id) {
  auto s = at<swarmmsg::drone_state_t>(tick);
  s.drone_id = id;
  return s;
}

swarmmsg::agent_pose_t pose(int64_t tick, int id) {
  auto p = at<swarmmsg::agent_pose_t>(tick);
  p.agent_id = id;
  return p;
}

swarmmsg::sim_tick_t clock(int64_t tick) { return at<swarmmsg::sim_tick_t>(tick); }

TEST(TickAssembler, KeepsMessagesThatArriveAfterTheirTickUntilTheLag) {
  std::vector<TickSnapshot> out;
  TickAssembler a(1, [&](const TickSnapshot& s) { out.push_back(s); });
  // Tick 0: states, the clock, then poses once the next tick has started.
  a.add(state(0, 1));
  a.add(clock(0));
  a.add(state(1, 1));
  a.add(pose(0, 1));  // one tick late: still grouped with tick 0
  a.add(clock(1));
  EXPECT_TRUE(out.empty());
  a.add(state(2, 1));  // tick 2 seen: tick 0 is complete
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].tick, 0);
  EXPECT_DOUBLE_EQ(out[0].t_s, 0.0);
  EXPECT_EQ(out[0].states.size(), 1u);
  EXPECT_EQ(out[0].poses.size(), 1u);
  a.add(pose(0, 2));  // too late now
  EXPECT_EQ(a.lateMessages(), 1);
  a.finish();
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].tick, 1);
  EXPECT_EQ(out[2].tick, 2);
  EXPECT_DOUBLE_EQ(out[2].t_s, 0.02);
}

TEST(TickAssembler, ReleasesTicksInOrderEvenWhenMessagesInterleave) {
  std::vector<int64_t> order;
  TickAssembler a(2, [&](const TickSnapshot& s) { order.push_back(s.tick); });
  for (int64_t k : {1, 0, 2, 4, 3, 5, 9}) a.add(state(k, 1));
  a.finish();
  EXPECT_EQ(order, (std::vector<int64_t>{0, 1, 2, 3, 4, 5, 9}));
  EXPECT_EQ(a.lateMessages(), 0);
}

}  // namespace
}  // namespace swarm::render
