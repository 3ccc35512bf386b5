// Bus: the one place where processes touch LCM.
//
// Wraps an lcm::LCM with what every swarm process needs and LCM 1.3.1 does not
// give: strict decoding (a message that does not decode to exactly its size is
// counted and dropped, never handed on), structural checks of every decoded
// message (message_checks.hpp: non-finite numbers, unknown enum values, an id
// that differs from the channel), per-handler validation (a handler
// returns false to reject, e.g. an id that does not match its channel),
// counters for everything dropped, deep subscription queues (LCM's default of
// 30 silently drops), optional HMAC signing of chosen channels, waits with
// microsecond deadlines, and announcing channels so that regex subscribers
// such as the stock lcm-logger learn an mpudpm port before the first message.
//
// Receive paths: LCM's own (its reader thread queues every datagram and
// wakes the handling thread through a pipe), or direct (ReceivePath::kDirect,
// udpm/mpudpm URLs only): exact-channel subscriptions are read from sockets
// of the Bus's own in the calling thread (udpm_receiver.hpp), so a loop that
// sleeps to its deadline and drains wakes once per tick, not twice per
// message. Publishing, regex subscriptions and announce() always use LCM.
//
// Threading: one thread only may call handle*/publish on a Bus (LCM rule).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/auth.hpp"
#include "bridge/message_checks.hpp"
#include "bridge/payload_guard.hpp"
#include "bridge/udpm_receiver.hpp"

namespace swarm::bridge {

struct BusCounters {
  int64_t received = 0;        // messages decoded and accepted by their handler
  int64_t decode_failed = 0;   // wrong fingerprint, truncated, trailing bytes
  int64_t rejected = 0;        // decoded but refused: malformed (below) or by the handler (validation)
  int64_t malformed = 0;       // of `rejected`: refused by the structural checks before the handler
  int64_t auth_failed = 0;     // unsigned, forged or replayed on a signed channel
  int64_t sent = 0;
  int64_t publish_failed = 0;
  int64_t rejectedTotal() const { return decode_failed + rejected + auth_failed; }
};

/// What one channel's publishes came to (Bus::publishedPerChannel).
struct ChannelPublishCount {
  int64_t sent = 0;    // handed to LCM successfully
  int64_t failed = 0;  // encode or LCM publish failed (never on the wire)
};

/// Receive metadata handed to handlers.
struct RxInfo {
  const std::string& channel;
  int64_t recv_utime;  // [us] wall clock when LCM received the packet
};

enum class ReceivePath {
  kLcm,     // lcm::LCM's reader thread and handle()
  kDirect,  // own sockets, read in the caller's thread (falls back to kLcm for non-multicast URLs)
};

class Bus {
 public:
  /// Opens the LCM URL; throws std::runtime_error when LCM cannot start
  /// (bad URL, no multicast route: the message says how to fix it).
  explicit Bus(const std::string& url, ReceivePath path = ReceivePath::kLcm);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  const std::string& url() const { return url_; }

  /// Signs (publish) and verifies (receive) every channel whose kind
  /// (channelKind: "POSE", "CMD", "AFFINE", ...) is in `kinds`.
  void enableAuth(std::shared_ptr<Authenticator> auth, std::set<std::string> kinds);

  /// Subscribes `handler` to an exact channel name. The handler returns true
  /// to accept the message, false to reject it (counted in `rejected`).
  template <class Msg>
  void subscribe(const std::string& channel, std::function<bool(const Msg&, const RxInfo&)> handler,
                 int queue_capacity = 4096);

  /// Raw subscription (channel may be a regex): the handler gets the bytes.
  void subscribeRaw(const std::string& channel_regex,
                    std::function<void(const lcm::ReceiveBuffer&, const std::string&)> handler,
                    int queue_capacity = 16384);

  /// Encodes and publishes; signs when the channel's kind is signed.
  template <class Msg>
  bool publish(const std::string& channel, const Msg& msg);
  bool publishBytes(const std::string& channel, const void* data, size_t size);

  /// Makes `channels` known to every mpudpm peer (subscribe + unsubscribe
  /// broadcasts the channel-to-port map), so a regex subscriber like the
  /// stock lcm-logger joins their ports before the first message is sent.
  void announce(const std::vector<std::string>& channels);

  /// Handles messages until the CLOCK_MONOTONIC deadline [ns]; returns the
  /// number of messages handled. `stop` (if set) ends the wait early when it
  /// returns true: on LCM's path it is checked after each message; on the
  /// direct path after each wake-up has handled everything queued (so a
  /// message never waits unhandled behind one that arrived after it).
  int handleUntil(int64_t deadline_mono_ns, const std::function<bool()>& stop = {});
  /// Like handleUntil, but (direct path) sleeps only until a message on one
  /// of `wake_channels` arrives, then handles what is queued on every
  /// channel; at the deadline it also handles what is queued, so nothing
  /// waits longer than that. For a lockstep loop that knows which message
  /// comes last in a tick: the others no longer wake it one by one. On LCM's
  /// path the same as handleUntil.
  int handleUntilAny(int64_t deadline_mono_ns, const std::vector<std::string>& wake_channels,
                     const std::function<bool()>& stop = {});
  /// Handles everything already queued without blocking.
  int drain();

  const BusCounters& counters() const { return counters_; }
  /// Every channel this Bus published on, with its counts (the run's audit
  /// compares them with the log: publish_report.hpp).
  const std::map<std::string, ChannelPublishCount>& publishedPerChannel() const { return per_channel_; }
  BusCounters& mutableCounters() { return counters_; }
  lcm::LCM& lcm() { return lcm_; }
  /// The direct path's socket counters (nullptr on LCM's path).
  const UdpmCounters* directCounters() const { return direct_ ? &direct_->counters() : nullptr; }

 private:
  struct Handler {
    Bus* bus;
    std::string channel;
    std::function<void(const lcm::ReceiveBuffer&, const std::string&)> fn;
    void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  };
  // Unwraps a signed envelope when the channel is signed. Returns false (and
  // counts) when verification fails; `payload`/`size` then point at the message.
  bool unwrap(const lcm::ReceiveBuffer& rbuf, const std::string& channel, const uint8_t** payload,
              size_t* size);
  bool channelSigned(const std::string& channel) const;
  void addHandler(const std::string& channel,
                  std::function<void(const lcm::ReceiveBuffer&, const std::string&)> fn, int queue_capacity,
                  bool exact_channel);
  // Hands a message read by the direct path to its channel's handlers.
  void dispatchDirect(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime);
  int drainDirect();

  std::string url_;
  lcm::LCM lcm_;
  BusCounters counters_;
  std::map<std::string, ChannelPublishCount> per_channel_;
  std::vector<std::unique_ptr<Handler>> handlers_;
  std::vector<lcm::Subscription*> subscriptions_;  // on LCM's path
  std::unique_ptr<UdpmReceiver> direct_;
  std::map<std::string, std::vector<Handler*>> direct_handlers_;
  std::vector<pollfd> wait_fds_;
  std::shared_ptr<Authenticator> auth_;
  std::set<std::string> signed_kinds_;
  std::vector<uint8_t> scratch_;
};

// ---------------------------------------------------------------------------

template <class Msg>
void Bus::subscribe(const std::string& channel, std::function<bool(const Msg&, const RxInfo&)> handler,
                    int queue_capacity) {
  addHandler(
      channel,
      [this, handler](const lcm::ReceiveBuffer& rbuf, const std::string& ch) {
        const uint8_t* data = nullptr;
        size_t size = 0;
        if (!unwrap(rbuf, ch, &data, &size)) return;
        // lcm-gen decoders size their arrays from the counts in the payload
        // before checking the bytes are there: reject impossible counts first.
        if (!payloadCountsFit(ch, data, size)) {
          ++counters_.decode_failed;
          return;
        }
        Msg msg;
        int used = -1;
        try {
          // decode() returns the bytes consumed, < 0 on a bad fingerprint or a
          // short buffer. Anything but an exact fit is a malformed message.
          used = msg.decode(data, 0, static_cast<int>(size));
        } catch (const std::exception&) {
          used = -1;  // a negative count or string length (std::length_error)
        }
        if (used < 0 || static_cast<size_t>(used) != size) {
          ++counters_.decode_failed;
          return;
        }
        if (malformedReason(msg, ch) != nullptr) {
          ++counters_.malformed;
          ++counters_.rejected;
          return;
        }
        if (handler(msg, RxInfo{ch, rbuf.recv_utime}))
          ++counters_.received;
        else
          ++counters_.rejected;
      },
      queue_capacity, /*exact_channel=*/true);
}

template <class Msg>
bool Bus::publish(const std::string& channel, const Msg& msg) {
  const int size = msg.getEncodedSize();
  scratch_.resize(static_cast<size_t>(size));
  if (msg.encode(scratch_.data(), 0, size) != size) {
    ++counters_.publish_failed;
    ++per_channel_[channel].failed;
    return false;
  }
  return publishBytes(channel, scratch_.data(), scratch_.size());
}

}  // namespace swarm::bridge
