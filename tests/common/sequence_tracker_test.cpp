// The sequence-number rule against hand-made arrival orders: late, duplicate
// and lost are three separate counts.
#include "common/sequence_tracker.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace swarm {
namespace {

SequenceCounts feed(const std::vector<int64_t>& seqs) {
  SequenceTracker t;
  for (int64_t s : seqs) t.observe(s);
  return t.counts();
}

// Lost, late and duplicate are three separate counts: checked together, so
// that a failure shows where an arrival was counted instead.
::testing::AssertionResult countsAre(const SequenceCounts& c, int64_t lost, int64_t late, int64_t duplicate) {
  if (c.lost == lost && c.late == late && c.duplicate == duplicate) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "lost/late/duplicate " << c.lost << "/" << c.late << "/" << c.duplicate
                                       << ", expected " << lost << "/" << late << "/" << duplicate;
}

TEST(SequenceTracker, InOrderCountsNothing) {
  const SequenceCounts c = feed({0, 1, 2, 3, 4});
  EXPECT_EQ(c.received, 5);
  EXPECT_TRUE(countsAre(c, 0, 0, 0));
}

TEST(SequenceTracker, AHoleIsLost) {
  const SequenceCounts c = feed({0, 1, 4, 5});
  EXPECT_EQ(c.lost, 2);
  EXPECT_EQ(c.late, 0);
}

TEST(SequenceTracker, APacketOvertakenIsLateNotLost) {
  SequenceTracker t;
  EXPECT_EQ(t.observe(0), SeqArrival::kFirst);
  EXPECT_EQ(t.observe(2), SeqArrival::kAfterHole);
  EXPECT_EQ(t.counts().lost, 1);  // 1 is missing for now
  EXPECT_EQ(t.observe(1), SeqArrival::kLate);
  EXPECT_EQ(t.observe(3), SeqArrival::kNext);
  EXPECT_TRUE(countsAre(t.counts(), 0, 1, 0));
}

TEST(SequenceTracker, TheFirstPacketOvertakenIsLateNotLost) {
  const SequenceCounts c = feed({3, 1, 4, 2, 5});
  EXPECT_EQ(c.late, 2);
  EXPECT_EQ(c.lost, 0) << "1 and 2 came late; 0 was never seen and is not known to exist";
  const SequenceCounts d = feed({5, 2, 6});
  EXPECT_EQ(d.late, 1);
  EXPECT_EQ(d.lost, 2) << "3 and 4 lie between numbers seen";
}

TEST(SequenceTracker, ARepeatIsADuplicateEvenWhenItComesLate) {
  SequenceTracker t;
  for (int64_t s : {0, 1, 2}) t.observe(s);
  EXPECT_EQ(t.observe(2), SeqArrival::kDuplicate);
  EXPECT_EQ(t.observe(1), SeqArrival::kDuplicate);
  EXPECT_TRUE(countsAre(t.counts(), 0, 0, 2));
}

TEST(SequenceTracker, ALatePacketDeliveredTwiceIsLateThenDuplicate) {
  const SequenceCounts c = feed({0, 3, 1, 1, 2, 4});
  EXPECT_TRUE(countsAre(c, 0, 2, 1));  // late: 1 and 2; duplicate: the second 1
}

TEST(SequenceTracker, MixedLossReorderingAndDuplication) {
  // 5 never arrives, 7 overtaken by 8, 9 twice.
  const SequenceCounts c = feed({0, 1, 2, 3, 4, 6, 8, 7, 9, 9, 10});
  EXPECT_TRUE(countsAre(c, 1, 1, 1));
  EXPECT_EQ(c.received, 11);
}

TEST(SequenceTracker, ReorderingOverAWholeRunLosesNothing) {
  // Every tenth packet held back behind the next two: 10% reordering, 0% loss.
  std::vector<int64_t> order;
  for (int64_t s = 0; s < 10000; s += 10) {
    for (int64_t k = 1; k <= 2; ++k) order.push_back(s + k);
    order.push_back(s);
    for (int64_t k = 3; k < 10; ++k) order.push_back(s + k);
  }
  const SequenceCounts c = feed(order);
  // Late: every held packet (the stream starts at 1: 0 itself comes late).
  EXPECT_TRUE(countsAre(c, 0, 1000, 0));
}

TEST(SequenceTracker, ASenderStartingAgainIsNotALoss) {
  SequenceTracker t;
  for (int64_t s = 0; s < 2 * SequenceTracker::kWindow; ++s) t.observe(s);
  EXPECT_EQ(t.observe(0), SeqArrival::kRestart);  // far below the window: began again
  EXPECT_EQ(t.observe(1), SeqArrival::kNext);
  EXPECT_TRUE(countsAre(t.counts(), 0, 0, 0));
  EXPECT_EQ(t.counts().restarts, 1);
}

TEST(SequenceTracker, ARestartTheCallerKnowsOfIsNotADuplicate) {
  SequenceTracker t;
  for (int64_t s = 0; s < 50; ++s) t.observe(s);
  t.restart();
  EXPECT_EQ(t.observe(0), SeqArrival::kRestart);
  EXPECT_EQ(t.counts().duplicate, 0);
  EXPECT_EQ(t.counts().restarts, 1);
}

TEST(SequenceTracker, ALowerNumberForANewerTickIsARestartAnOlderTickIsLate) {
  SequenceTracker t;
  for (int64_t s = 0; s < 50; ++s) t.observe(s, 100 + s);
  EXPECT_EQ(t.observe(48, 148), SeqArrival::kDuplicate);
  EXPECT_EQ(t.observe(0, 400), SeqArrival::kRestart) << "a restarted sender numbers from 0 for later ticks";
  EXPECT_EQ(t.observe(2, 402), SeqArrival::kAfterHole);
  EXPECT_EQ(t.observe(1, 401), SeqArrival::kLate);
  EXPECT_TRUE(countsAre(t.counts(), 0, 1, 1));
  EXPECT_EQ(t.counts().restarts, 1);
}

TEST(SequenceTracker, AForgedJumpIsAnotherSenderNotALoss) {
  SequenceTracker t;
  t.observe(10);
  EXPECT_EQ(t.observe(10 + 1'000'000'000), SeqArrival::kRestart);
  EXPECT_EQ(t.counts().lost, 0);
}

TEST(SequenceTracker, NumbersAtTheEndsOfTheRangeAreRestartsNotOverflows) {
  // Garbage with a valid fingerprint carries any int64 as its number.
  constexpr int64_t kMin = std::numeric_limits<int64_t>::min(), kMax = std::numeric_limits<int64_t>::max();
  const SequenceCounts c = feed({0, 1, kMin, 3576497602213798272, kMin + 1, kMax, 2, 3});
  EXPECT_EQ(c.received, 8);
  EXPECT_TRUE(countsAre(c, 0, 0, 0));
  EXPECT_EQ(c.restarts, 5);  // each jump of more than kMaxHole, up or down (the last, 2 -> 3, is next)
}

TEST(SequenceTracker, AHoleWiderThanTheWindowIsCountedAndForgotten) {
  SequenceTracker t;
  t.observe(0);
  t.observe(3 * SequenceTracker::kWindow);
  EXPECT_EQ(t.counts().lost, 3 * SequenceTracker::kWindow - 1);
  // A number inside the jump but within the window arrives late: not seen before.
  EXPECT_EQ(t.observe(3 * SequenceTracker::kWindow - 5), SeqArrival::kLate);
  EXPECT_EQ(t.counts().lost, 3 * SequenceTracker::kWindow - 2);
}

TEST(SequenceTracker, ObserveChangeSaysWhatOneArrivalDid) {
  SequenceTracker t;
  t.observe(0, 10);
  SequenceCounts d = t.observeChange(3, 13);
  EXPECT_EQ(d.lost, 2);
  EXPECT_EQ(d.received, 1);
  d = t.observeChange(1, 11);
  EXPECT_EQ(d.lost, -1) << "a late arrival fills a hole";
  EXPECT_EQ(d.late, 1);
  d = t.observeChange(1);
  EXPECT_EQ(d.duplicate, 1);
  EXPECT_EQ(d.late, 0);
}

TEST(SequenceTracker, CountsAdd) {
  SequenceCounts a = feed({0, 2, 1});
  a += feed({0, 0, 3});
  EXPECT_EQ(a.received, 6);
  EXPECT_TRUE(countsAre(a, 2, 1, 1));
}

}  // namespace
}  // namespace swarm
