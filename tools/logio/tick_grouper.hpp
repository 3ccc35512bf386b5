// Groups a run's messages by control tick: the one grouping rule of every
// tool that reads runs (swarm-report's metrics, swarm-render's frames).
//
// The messages of tick k arrive spread out (states and scans before
// SWARM_TICK k, the agents' poses and the pilot's affine parameters after
// it, and a real-time recorder may reorder a little), so a tick is settled
// once a message of a tick more than `lag_ticks` newer has been seen, or at
// the end of the run. A message for a tick already handed on is late: it is
// counted and given no frame (never a second frame of the same tick).
#pragma once

#include <cstdint>
#include <map>
#include <optional>

namespace swarm::logio {

template <class Frame>
class TickGrouper {
 public:
  /// `stamp` fills a new frame's tick and time from the first message of its tick.
  using Stamp = void (*)(Frame& frame, int64_t tick, int64_t utime);

  TickGrouper(int64_t lag_ticks, Stamp stamp) : lag_ticks_(lag_ticks), stamp_(stamp) {}

  /// The frame of `tick` (made on first sight), or nullptr when that tick was
  /// already handed on (the message is late; counted in late()).
  Frame* frameFor(int64_t tick, int64_t utime) {
    if (released_up_to_ && tick <= *released_up_to_) {
      ++late_;
      return nullptr;
    }
    auto [it, inserted] = pending_.try_emplace(tick);
    if (inserted) stamp_(it->second, tick, utime);
    return &it->second;
  }

  /// Whether the oldest frame held is settled (a tick more than lag_ticks newer is held).
  bool frontSettled() const {
    return !pending_.empty() && pending_.begin()->first + lag_ticks_ < pending_.rbegin()->first;
  }

  /// Hands frames to `sink(Frame&&)` oldest first while `ready()` says so
  /// (e.g. [&] { return g.frontSettled(); }); the sink may look at this grouper.
  template <class Ready, class Sink>
  void releaseWhile(Ready&& ready, Sink&& sink) {
    while (!pending_.empty() && ready()) {
      auto node = pending_.extract(pending_.begin());
      released_up_to_ = node.key();
      sink(std::move(node.mapped()));
    }
  }
  /// Hands on every settled frame.
  template <class Sink>
  void releaseSettled(Sink&& sink) {
    releaseWhile([this] { return frontSettled(); }, sink);
  }
  /// Hands on every frame held (the end of the run).
  template <class Sink>
  void releaseAll(Sink&& sink) {
    releaseWhile([] { return true; }, sink);
  }

  size_t pending() const { return pending_.size(); }
  int64_t late() const { return late_; }

 private:
  int64_t lag_ticks_;
  Stamp stamp_;
  std::map<int64_t, Frame> pending_;       // tick -> frame not yet handed on
  std::optional<int64_t> released_up_to_;  // newest tick handed on
  int64_t late_ = 0;
};

}  // namespace swarm::logio
