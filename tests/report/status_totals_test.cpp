// Cumulative per-process counters: the latest wins, restarts add up.
#include <gtest/gtest.h>

#include "status_totals.hpp"

using namespace swarm::logio;

namespace {
AgentCounters misses(int64_t n) {
  AgentCounters c;
  c.deadline_misses = n;
  c.msgs_lost = 2 * n;
  return c;
}
}  // namespace

TEST(StatusTotals, LatestStatusOfAProcessWins) {
  StatusTotals s;
  s.add(1, 100, 2'000'000, misses(5));
  s.add(1, 100, 1'000'000, misses(9));  // older, arrived late
  EXPECT_EQ(s.agent(1).deadline_misses, 5);
  EXPECT_EQ(s.processes(1), 1);
}

TEST(StatusTotals, RestartedAgentSumsItsProcesses) {
  StatusTotals s;
  s.add(3, 100, 1'000'000, misses(4));
  s.add(3, 200, 9'000'000, misses(1));
  s.add(4, 300, 9'000'000, misses(10));
  EXPECT_EQ(s.agent(3).deadline_misses, 5);
  EXPECT_EQ(s.agent(3).msgs_lost, 10);
  EXPECT_EQ(s.processes(3), 2);
  EXPECT_EQ(s.total().deadline_misses, 15);
  EXPECT_EQ(s.agent(99).deadline_misses, 0);
}
