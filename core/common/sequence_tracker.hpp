// The one rule for sequence numbers seen on one stream (one sender's
// per-channel counter): each arrival is new, late, or a duplicate, and the
// numbers never seen are lost. Pure: no middleware, no clock; bounded memory.
//
//  - a number above every number seen so far is new; the numbers it jumps
//    over are counted lost until they arrive;
//  - a number below the highest, not seen before, is late (it fills a hole:
//    one lost fewer): a packet that arrives after a later one is late, not lost;
//  - a number seen before is a duplicate.
//
// A number more than kWindow below the highest, or a jump of more than
// kMaxHole above it, is the sender starting again (a restarted process, or
// another sender on the same channel), not a loss: the stream restarts there.
// Messages that also carry the tick they were computed for say so exactly: a
// number not above the highest with a tick above the highest's is the sender
// starting again (a restarted agent numbers from 0 again, for later ticks).
#pragma once

#include <bitset>
#include <cstdint>
#include <optional>

namespace swarm {

struct SequenceCounts {
  int64_t received = 0;   // every arrival, duplicates included
  int64_t lost = 0;       // numbers jumped over that have not arrived (yet)
  int64_t late = 0;       // arrived after a higher number
  int64_t duplicate = 0;  // arrived before
  int64_t restarts = 0;   // times the stream began again

  SequenceCounts& operator+=(const SequenceCounts& o);
};

enum class SeqArrival {
  kFirst,      // first number of the stream (or after a restart)
  kNext,       // highest + 1
  kAfterHole,  // above highest + 1: the numbers between are counted lost
  kLate,       // below the highest, not seen before
  kDuplicate,  // seen before
  kRestart,    // the sender began again (see above)
};

class SequenceTracker {
 public:
  static constexpr int64_t kWindow = 4096;     // numbers remembered below the highest (~41 s at 100 Hz)
  static constexpr int64_t kMaxHole = 100000;  // a longer jump is another sender (a forged seq), not a loss

  /// Classifies one arrival and updates the counts.
  SeqArrival observe(int64_t seq);
  /// The same for a message that carries its tick (see above).
  SeqArrival observe(int64_t seq, int64_t tick);
  /// observe(seq, *tick) or observe(seq), returning how this one arrival
  /// changed the counts (for callers that attribute counts elsewhere).
  SequenceCounts observeChange(int64_t seq, std::optional<int64_t> tick = std::nullopt);
  /// The caller knows the sender began again (e.g. a newer tick with a lower
  /// seq): the next number starts the stream afresh, nothing counted lost.
  void restart();
  const SequenceCounts& counts() const { return counts_; }
  /// Highest number seen since the last restart; -1 before any.
  int64_t highest() const { return started_ ? highest_ : -1; }
  /// True when observe(seq) would call it new (above everything seen).
  bool isNewer(int64_t seq) const { return !started_ || seq > highest_; }

 private:
  void startAt(int64_t seq);
  static size_t slot(int64_t seq) { return static_cast<size_t>(((seq % kWindow) + kWindow) % kWindow); }
  SequenceCounts counts_;
  bool started_ = false;
  int64_t highest_ = 0;
  int64_t lowest_ = 0;        // lowest number since the start: below it, nothing was counted lost
  int64_t highest_tick_ = 0;  // tick of the highest number (observe(seq, tick))
  std::bitset<kWindow> seen_;  // seen_[n mod kWindow] for n in (highest - kWindow, highest]
};

}  // namespace swarm
