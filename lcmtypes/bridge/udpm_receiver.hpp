// UdpmReceiver: receives LCM 1.3.1's UDP multicast wire (udpm:// and
// mpudpm://) on sockets of its own, in the caller's thread.
//
// Why: every lcm::LCM runs a reader thread that wakes once per datagram and
// hands it to the handling thread through a pipe, so each message costs two
// wake-ups. An agent reads ~10 messages per 100 Hz tick; with 100 agent
// processes on 2 cores those wake-ups, not the control law, filled the
// machine. Here the datagrams wait in the kernel's socket buffers until the
// owner drains them: a real-time loop wakes once per tick and takes
// everything with a few recvmmsg calls; a lockstep wait wakes when data is
// there, with no hand-off.
//
// The wire format is LCM's (lcm_udpm.c / lcm_mpudpm.c): a short message is
// one datagram "LC02" | seqno | channel NUL | payload; a long one is split
// into "LC03" fragments (seqno, total size, offset, fragment number and
// count; the channel in fragment 0) and is reassembled here. Publishing
// stays with lcm::LCM, so the stock lcm-logger, lcm-spy and the mpudpm
// channel-to-port map see no difference.
//
// Ports: mpudpm sends a channel to base + djb2(channel) % nports (the same
// rule as LCM's publisher, lcm_url.hpp), udpm to the one port. One socket per
// port; datagrams of other channels that share a port are counted and skipped.
// The sockets sit in one epoll set: a drain asks it which sockets hold data
// and reads only those, and a wait sleeps on its one descriptor, so the cost
// of a wake-up follows the messages that came, not the number of ports (the
// simulator of 100 agents holds ~200 sockets and drains at 1 kHz).
//
// Threading: one thread only (like lcm::LCM's handle*).
#pragma once

#include <poll.h>
#include <sys/epoll.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

#include "bridge/lcm_url.hpp"

namespace swarm::bridge {

struct UdpmCounters {
  int64_t datagrams = 0;       // read from the sockets
  int64_t delivered = 0;       // complete messages of a subscribed channel handed on
  int64_t other_channels = 0;  // messages of channels that share a port with ours (expected with mpudpm)
  int64_t malformed = 0;       // not LCM's wire format: bad magic, no channel terminator, bad fragment
  int64_t fragments_dropped = 0;  // fragments of messages that never completed
  int64_t kernel_dropped = 0;  // datagrams the kernel dropped: socket buffer full (raise recv_buf_size=)
};

class UdpmReceiver {
 public:
  /// channel, payload, size, receive time [us, CLOCK_REALTIME, the kernel's stamp].
  using Deliver = std::function<void(const std::string&, const uint8_t*, size_t, int64_t)>;

  /// Throws std::invalid_argument for a URL that is not udpm/mpudpm.
  explicit UdpmReceiver(const std::string& url);
  ~UdpmReceiver();
  UdpmReceiver(const UdpmReceiver&) = delete;
  UdpmReceiver& operator=(const UdpmReceiver&) = delete;

  /// Receives `channel` (an exact name) from now on: opens and joins its port
  /// if no other channel of ours uses it. Throws std::runtime_error with the
  /// failing call (no multicast route, ...).
  void add(const std::string& channel);

  /// Index in pollFds() of the socket that receives `channel` (added before), -1 if none.
  int socketOf(const std::string& channel) const;

  /// The sockets, for poll() on chosen channels (socketOf).
  const std::vector<pollfd>& pollFds() const { return pollfds_; }
  /// One descriptor that polls readable while any socket holds a datagram.
  int readyFd() const { return epoll_fd_; }

  /// Reads every socket that holds data until it would block and delivers
  /// each complete message of a subscribed channel, socket by socket (in the
  /// order they were added), each in arrival order. Returns the number delivered.
  int drain(const Deliver& deliver);

  const UdpmCounters& counters() const { return counters_; }

 private:
  struct Fragmented;
  // Reads up to kSlots datagrams from one socket; returns how many.
  int readBatch(size_t socket_index);
  // Parses one datagram; returns true and fills channel, payload and receive
  // time (of a long message's first fragment) when it completes a message of
  // a subscribed channel.
  bool parse(size_t slot, std::string* channel, const uint8_t** data, size_t* size, int64_t* recv_utime);

  LcmGroup group_;
  std::unordered_set<std::string> channels_;
  std::map<int, size_t> socket_of_port_;  // port -> index in pollfds_
  std::vector<pollfd> pollfds_;
  int epoll_fd_ = -1;
  std::vector<epoll_event> ready_;    // epoll_wait's answer
  std::vector<size_t> ready_sockets_;  // its socket indices, sorted
  std::vector<int64_t> kernel_drops_seen_;  // per socket: SO_RXQ_OVFL as last reported
  // One batch of datagrams at a time (recvmmsg into fixed slots).
  static constexpr int kSlots = 16;
  static constexpr size_t kSlotBytes = 65536;
  struct Batch;
  std::unique_ptr<Batch> batch_;
  std::vector<std::unique_ptr<Fragmented>> fragments_;  // messages being reassembled
  std::vector<uint8_t> assembled_;  // the last long message completed
  UdpmCounters counters_;
};

}  // namespace swarm::bridge
