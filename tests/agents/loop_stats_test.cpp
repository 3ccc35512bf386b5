// LoopStats driven through a fake sequence of wake-up and done times (no
// clock): every deadline that passes without its tick's output is a miss.
#include "loop_stats.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace swarm::agent {
namespace {

constexpr int64_t kPeriod_ns = 10'000'000;  // 100 Hz
constexpr int64_t kCompute_ns = 200'000;

// Runs `ticks` punctual ticks from deadline d; returns the next deadline.
int64_t punctual(LoopStats& s, int64_t d, int ticks, int64_t late_ns = 50'000) {
  for (int i = 0; i < ticks; ++i) d = s.recordPeriodic(d, d + late_ns, d + late_ns + kCompute_ns, kPeriod_ns);
  return d;
}

TEST(LoopStats, PunctualLoopMissesNothing) {
  LoopStats s;
  const int64_t d = punctual(s, 0, 100);
  EXPECT_EQ(d, 100 * kPeriod_ns);
  EXPECT_EQ(s.ticks, 100);
  EXPECT_EQ(s.deadline_misses, 0);
  EXPECT_EQ(s.deadlines_skipped, 0);
  EXPECT_EQ(s.deadlines(), 100);
  EXPECT_NEAR(s.tickRateHz(), 100.0, 1e-9);
  EXPECT_NEAR(s.lateness_us.percentile(0.99), 50.0, 1.0);
}

TEST(LoopStats, AStallOfFivePeriodsIsFiveMisses) {
  LoopStats s;
  int64_t d = punctual(s, 0, 10);
  // The 11th tick wakes on time and is stalled for five periods.
  const int64_t stalled_deadline = d;
  d = s.recordPeriodic(d, d, d + 5 * kPeriod_ns + kPeriod_ns / 2, kPeriod_ns);
  EXPECT_EQ(s.deadline_misses, 5);   // its own output late, and four periods that never had a tick
  EXPECT_EQ(s.deadlines_skipped, 4);
  // It resumes in the period that is still running, late, rather than bursting.
  EXPECT_EQ(d, stalled_deadline + 5 * kPeriod_ns);
  const int64_t resumed_wake = d + kPeriod_ns / 2;
  d = s.recordPeriodic(d, resumed_wake, resumed_wake + kCompute_ns, kPeriod_ns);
  EXPECT_EQ(s.deadline_misses, 5) << "the resumed tick ends within its period";
  d = punctual(s, d, 10);
  EXPECT_EQ(s.ticks, 22);
  EXPECT_EQ(s.deadlines(), 26);
  EXPECT_NEAR(s.lateness_us.max(), kPeriod_ns / 2 * 1e-3, 0.01 * kPeriod_ns / 2 * 1e-3);
  // 22 ticks over 25 periods (plus the late and early wake-ups): about 84 Hz, not 100.
  EXPECT_LT(s.tickRateHz(), 90.0);
  EXPECT_GT(s.tickRateHz(), 80.0);
}

TEST(LoopStats, AStallOfExactlyOnePeriodBoundary) {
  LoopStats s;
  // Done exactly at the next deadline: the output is on time.
  int64_t d = s.recordPeriodic(0, 0, kPeriod_ns, kPeriod_ns);
  EXPECT_EQ(s.deadline_misses, 0);
  EXPECT_EQ(d, kPeriod_ns);
  // Done 1 ns after the next deadline: one miss, nothing skipped.
  d = s.recordPeriodic(d, d, d + kPeriod_ns + 1, kPeriod_ns);
  EXPECT_EQ(s.deadline_misses, 1);
  EXPECT_EQ(s.deadlines_skipped, 0);
  EXPECT_EQ(d, 2 * kPeriod_ns);
}

TEST(LoopStats, AWakeUpLateByThreePeriodsMissesThree) {
  LoopStats s;
  int64_t d = punctual(s, 0, 5);
  // Preempted in the sleep: wakes 3.2 periods after its deadline.
  const int64_t wake = d + 3 * kPeriod_ns + kPeriod_ns / 5;
  d = s.recordPeriodic(d, wake, wake + kCompute_ns, kPeriod_ns);
  EXPECT_EQ(s.deadline_misses, 3);
  EXPECT_EQ(s.deadlines_skipped, 2);
  EXPECT_NEAR(s.lateness_us.max(), (3 * kPeriod_ns + kPeriod_ns / 5) * 1e-3, 0.01 * 3.2 * kPeriod_ns * 1e-3);
}

TEST(LoopStats, ComputeLongerThanAPeriodMissesEveryDeadline) {
  LoopStats s;
  int64_t d = 0, done = 0;
  // Every tick's compute takes 1.5 periods, and the next one wakes when the
  // last is done: two ticks per three periods, each tick late and every
  // third period without a tick.
  for (int i = 0; i < 100; ++i) {
    const int64_t wake = std::max(d, done);
    done = wake + kPeriod_ns * 3 / 2;
    d = s.recordPeriodic(d, wake, done, kPeriod_ns);
  }
  EXPECT_EQ(s.ticks, 100);
  EXPECT_EQ(s.deadlines_skipped, 50);
  EXPECT_EQ(s.deadline_misses, 150);
  EXPECT_EQ(s.deadlines(), 150) << "no deadline was met";
  EXPECT_NEAR(s.tickRateHz(), 100.0 * 2 / 3, 0.5);
}

TEST(LoopStats, UnpacedTicksAreNeverMisses) {
  LoopStats s;
  for (int i = 0; i < 10; ++i) s.recordUnpaced(i * 50 * kPeriod_ns, i * 50 * kPeriod_ns + kCompute_ns);
  EXPECT_EQ(s.ticks, 10);
  EXPECT_EQ(s.deadline_misses, 0);
  EXPECT_EQ(s.lateness_us.max(), 0.0);
}

}  // namespace
}  // namespace swarm::agent
