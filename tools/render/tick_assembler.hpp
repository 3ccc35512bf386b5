// Groups a run's messages by control tick into the snapshots frames are drawn
// from, with the one grouping rule of the tools (logio::TickGrouper): a tick
// is released once a message of a tick more than `lag_ticks` newer has been
// seen, or at the end of the log.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "run_decoder.hpp"
#include "tick_grouper.hpp"

namespace swarm::render {

// Messages of tick k arrive up to a couple of ticks after SWARM_TICK k
// (agents answer the states of k): a tick is complete once one 3 ticks newer arrived.
constexpr int64_t kFrameLagTicks = 2;

struct TickSnapshot {
  int64_t tick = 0;
  double t_s = 0.0;  // [s] simulation time of the tick
  std::map<int, swarmmsg::drone_state_t> states;  // by drone id
  std::map<int, swarmmsg::agent_pose_t> poses;    // by agent id
  std::map<int, swarmmsg::range_scan_t> ranges;   // by drone id
  std::optional<swarmmsg::affine_t> affine;
  std::vector<swarmmsg::sim_event_t> events;
};

class TickAssembler {
 public:
  using Sink = std::function<void(const TickSnapshot&)>;
  /// `sink` receives every tick once, in increasing tick order.
  TickAssembler(int64_t lag_ticks, Sink sink) : grouper_(lag_ticks, &stamp), sink_(std::move(sink)) {}

  void add(const swarmmsg::drone_state_t& m) { slot(m.tick, m.utime, [&](TickSnapshot& s) { s.states[m.drone_id] = m; }); }
  void add(const swarmmsg::agent_pose_t& m) { slot(m.tick, m.utime, [&](TickSnapshot& s) { s.poses[m.agent_id] = m; }); }
  void add(const swarmmsg::range_scan_t& m) { slot(m.tick, m.utime, [&](TickSnapshot& s) { s.ranges[m.drone_id] = m; }); }
  void add(const swarmmsg::affine_t& m) { slot(m.tick, m.utime, [&](TickSnapshot& s) { s.affine = m; }); }
  void add(const swarmmsg::sim_event_t& m) { slot(m.tick, m.utime, [&](TickSnapshot& s) { s.events.push_back(m); }); }
  void add(const swarmmsg::sim_tick_t& m) { slot(m.tick, m.utime, [](TickSnapshot&) {}); }

  /// Releases every tick still held (end of the log).
  void finish() { grouper_.releaseAll([this](TickSnapshot&& s) { sink_(s); }); }

  /// Messages that arrived after their tick had been released (dropped).
  int64_t lateMessages() const { return grouper_.late(); }

 private:
  static void stamp(TickSnapshot& s, int64_t tick, int64_t utime) {
    s.tick = tick;
    s.t_s = static_cast<double>(utime) * 1e-6;
  }
  template <class Fill>
  void slot(int64_t tick, int64_t utime, Fill&& fill) {
    if (TickSnapshot* s = grouper_.frameFor(tick, utime)) fill(*s);
    grouper_.releaseSettled([this](TickSnapshot&& s) { sink_(s); });
  }

  logio::TickGrouper<TickSnapshot> grouper_;
  Sink sink_;
};

}  // namespace swarm::render
