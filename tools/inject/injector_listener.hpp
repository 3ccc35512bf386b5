// What swarm-inject hears of the running swarm: the simulator's tick (to pace
// and time the injection) and, per target channel, the newest message and a
// sparse history of older ones (to mutate and replay). Its own messages,
// looped back by multicast, are recognised by fingerprint and ignored.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "bad_messages.hpp"

namespace swarm::inject {

struct ChannelState {
  std::optional<Captured> fresh;
  std::vector<Captured> history;
  int64_t last_history_tick = -1000;
};

class Injector {
 public:
  /// Listens to `targets` and the simulator's tick; `signed_kinds` are the
  /// channel kinds whose messages come in signed envelopes (the payload is kept too).
  Injector(lcm::LCM& lcm, std::vector<std::string> targets, std::set<std::string> signed_kinds);
  void onMessage(const lcm::ReceiveBuffer* rb, const std::string& channel);
  /// A message this process is about to publish (not to be captured when it loops back).
  void noteSent(const std::string& channel, const std::vector<uint8_t>& bytes);

  ChannelState& state(const std::string& channel) { return channels_[channel]; }
  int64_t nowTick() const { return now_tick_; }
  int64_t ticksSeen() const { return ticks_seen_; }
  bool runEnded() const { return run_ended_; }
  const std::vector<std::string>& targets() const { return targets_; }

 private:
  lcm::LCM& lcm_;
  std::vector<std::string> targets_;
  std::set<std::string> signed_kinds_;
  std::map<std::string, ChannelState> channels_;
  std::unordered_set<uint64_t> sent_;
  int64_t now_tick_ = -1, ticks_seen_ = 0;
  bool run_ended_ = false;
};

}  // namespace swarm::inject
