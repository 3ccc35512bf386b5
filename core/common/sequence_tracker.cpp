#include "common/sequence_tracker.hpp"

#include <algorithm>
#include <limits>

namespace swarm {
namespace {

// a - b, saturated: sequence numbers come off the wire and may be any int64
// (a garbage message with a valid fingerprint), and an overflowing difference
// turned a jump from -9e18 to 3e18 into a loop over 1e19 numbers.
int64_t difference(int64_t a, int64_t b) {
  int64_t d = 0;
  if (__builtin_sub_overflow(a, b, &d)) return a > b ? std::numeric_limits<int64_t>::max() : std::numeric_limits<int64_t>::min();
  return d;
}

}  // namespace

SequenceCounts& SequenceCounts::operator+=(const SequenceCounts& o) {
  received += o.received;
  lost += o.lost;
  late += o.late;
  duplicate += o.duplicate;
  restarts += o.restarts;
  return *this;
}

void SequenceTracker::restart() { started_ = false; }

SequenceCounts SequenceTracker::observeChange(int64_t seq, std::optional<int64_t> tick) {
  const SequenceCounts before = counts_;
  if (tick) observe(seq, *tick);
  else observe(seq);
  SequenceCounts d = counts_;
  d.received -= before.received;
  d.lost -= before.lost;
  d.late -= before.late;
  d.duplicate -= before.duplicate;
  d.restarts -= before.restarts;
  return d;
}

SeqArrival SequenceTracker::observe(int64_t seq, int64_t tick) {
  if (started_ && seq <= highest_ && tick > highest_tick_) restart();
  const bool newer = isNewer(seq);
  const SeqArrival a = observe(seq);
  if (newer || a == SeqArrival::kRestart) highest_tick_ = tick;
  return a;
}

void SequenceTracker::startAt(int64_t seq) {
  started_ = true;
  highest_ = lowest_ = seq;
  seen_.reset();
  seen_.set(slot(seq));
}

SeqArrival SequenceTracker::observe(int64_t seq) {
  ++counts_.received;
  if (!started_) {
    const bool again = counts_.received > 1;
    startAt(seq);
    if (again) ++counts_.restarts;
    return again ? SeqArrival::kRestart : SeqArrival::kFirst;
  }
  if (seq > highest_) {
    const int64_t hole = difference(seq, highest_) - 1;
    if (hole > kMaxHole) {
      startAt(seq);
      ++counts_.restarts;
      return SeqArrival::kRestart;
    }
    // Forget the numbers that leave the window; the new ones are unseen.
    const int64_t clear = std::min(hole, kWindow);
    for (int64_t n = seq - clear; n < seq; ++n) seen_.reset(slot(n));
    seen_.set(slot(seq));
    highest_ = seq;
    counts_.lost += hole;
    return hole > 0 ? SeqArrival::kAfterHole : SeqArrival::kNext;
  }
  if (difference(highest_, seq) >= kWindow) {
    startAt(seq);
    ++counts_.restarts;
    return SeqArrival::kRestart;
  }
  if (seen_.test(slot(seq))) {
    ++counts_.duplicate;
    return SeqArrival::kDuplicate;
  }
  seen_.set(slot(seq));
  ++counts_.late;
  if (seq > lowest_) {
    --counts_.lost;  // it was counted lost when a higher number jumped over it
  } else {
    // Below the stream's first number: overtaken by it; the numbers between
    // it and the old lowest are now known to be missing.
    counts_.lost += lowest_ - seq - 1;
    lowest_ = seq;
  }
  return SeqArrival::kLate;
}

}  // namespace swarm
