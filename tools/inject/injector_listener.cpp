#include "injector_listener.hpp"

#include <algorithm>

#include "bridge/channels.hpp"
#include "bridge/message_checks.hpp"
#include "message_fields.hpp"
#include "swarmmsg/signed_envelope_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::inject {
namespace {

constexpr size_t kHistory = 64;         // captured messages kept per channel for replays
constexpr int64_t kHistoryEveryTicks = 5;

uint64_t fingerprint(const std::string& channel, const void* data, size_t size) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a
  auto mix = [&](const uint8_t* p, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  };
  mix(reinterpret_cast<const uint8_t*>(channel.data()), channel.size());
  mix(static_cast<const uint8_t*>(data), size);
  return h;
}

}  // namespace

Injector::Injector(lcm::LCM& lcm, std::vector<std::string> targets, std::set<std::string> signed_kinds)
    : lcm_(lcm), targets_(std::move(targets)), signed_kinds_(std::move(signed_kinds)) {
  std::set<std::string> listen(targets_.begin(), targets_.end());
  listen.insert(bridge::kTickChannel);
  for (const auto& ch : listen) {
    lcm::Subscription* s = lcm_.subscribe(ch, &Injector::onMessage, this);
    if (s) s->setQueueCapacity(16384);
  }
}

void Injector::onMessage(const lcm::ReceiveBuffer* rb, const std::string& channel) {
  if (sent_.count(fingerprint(channel, rb->data, rb->data_size))) return;  // our own, looped back
  const auto* data = static_cast<const uint8_t*>(rb->data);
  std::vector<uint8_t> bytes(data, data + rb->data_size);
  if (channel == bridge::kTickChannel) {
    swarmmsg::sim_tick_t t;
    if (decodeExact(bytes, t) && bridge::malformedReason(t, channel) == nullptr) {
      now_tick_ = std::max(now_tick_, t.tick);
      ++ticks_seen_;
      if (!t.running) run_ended_ = true;
    }
  }
  Captured c;
  c.bytes = bytes;
  c.payload = bytes;
  c.seen_at_tick = now_tick_;
  if (signed_kinds_.count(bridge::channelKind(channel))) {
    swarmmsg::signed_envelope_t env;
    if (!decodeExact(bytes, env)) return;
    c.payload = env.payload;
  }
  ChannelState& st = channels_[channel];
  if (now_tick_ - st.last_history_tick >= kHistoryEveryTicks) {
    st.history.push_back(c);
    if (st.history.size() > kHistory) st.history.erase(st.history.begin());
    st.last_history_tick = now_tick_;
  }
  st.fresh = std::move(c);
}

void Injector::noteSent(const std::string& channel, const std::vector<uint8_t>& bytes) {
  sent_.insert(fingerprint(channel, bytes.data(), bytes.size()));
}

}  // namespace swarm::inject
