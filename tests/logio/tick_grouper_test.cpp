// The one tick grouping rule: a tick is handed on once a tick more than the
// lag newer was seen, in tick order, and a message for a tick already handed
// on is late (counted, no second frame).
#include <gtest/gtest.h>

#include <vector>

#include "tick_grouper.hpp"

namespace swarm::logio {
namespace {

struct Frame {
  int64_t tick = 0, utime = 0;
  int messages = 0;
};

void stamp(Frame& f, int64_t tick, int64_t utime) {
  f.tick = tick;
  f.utime = utime;
}

TEST(TickGrouper, MessagesAfterTheirTickStillJoinItUntilTheLag) {
  TickGrouper<Frame> g(2, &stamp);
  std::vector<Frame> out;
  auto add = [&](int64_t tick) {
    if (Frame* f = g.frameFor(tick, tick * 10000)) ++f->messages;
    g.releaseSettled([&](Frame&& f) { out.push_back(f); });
  };
  add(0);  // tick 0's state
  add(1);
  add(0);  // tick 0's pose, a tick later: still tick 0's
  add(2);
  EXPECT_TRUE(out.empty());  // 2 is not more than 2 past 0
  add(3);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].tick, 0);
  EXPECT_EQ(out[0].utime, 0);
  EXPECT_EQ(out[0].messages, 2);
  add(0);  // too late now
  EXPECT_EQ(g.late(), 1);
  g.releaseAll([&](Frame&& f) { out.push_back(f); });
  ASSERT_EQ(out.size(), 4u);
  for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].tick, static_cast<int64_t>(i));
  EXPECT_EQ(out[3].utime, 30000);
}

TEST(TickGrouper, HandsTicksOnInOrderWhateverTheArrivalOrder) {
  TickGrouper<Frame> g(3, &stamp);
  std::vector<int64_t> order;
  for (int64_t k : {1, 0, 2, 4, 3, 5, 9}) {
    g.frameFor(k, k);
    g.releaseSettled([&](Frame&& f) { order.push_back(f.tick); });
  }
  g.releaseAll([&](Frame&& f) { order.push_back(f.tick); });
  EXPECT_EQ(order, (std::vector<int64_t>{0, 1, 2, 3, 4, 5, 9}));
  EXPECT_EQ(g.late(), 0);
}

TEST(TickGrouper, ACallerMayHoldFramesBackOnItsOwnRule) {
  TickGrouper<Frame> g(0, &stamp);
  for (int64_t k = 0; k < 10; ++k) g.frameFor(k, k);
  int released = 0;
  // Held back until more than 5 are pending (what swarm-report does while run_info is unknown).
  g.releaseWhile([&] { return g.pending() > 5; }, [&](Frame&&) { ++released; });
  EXPECT_EQ(released, 5);
  EXPECT_EQ(g.pending(), 5u);
}

}  // namespace
}  // namespace swarm::logio
