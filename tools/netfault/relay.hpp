// The fault-injecting relay between network namespaces (swarm-netfault).
//
// Each member namespace has only its loopback (with the multicast route), so
// nothing crosses between members but what this relay carries. In every
// member the relay joins the LCM multicast group on every port of the URL's
// range (mpudpm: base .. base+nports-1; udpm: the one port), receives what the
// member's processes publish, and re-publishes it into every other member
// from a socket of its own there (ttl 0, loopback on), after the link's
// seeded faults (fault_model.hpp). Packets that come from the relay's own
// sending socket are recognised by their source port and never forwarded
// back, so nothing loops. Links to or from a `clean` member (the recorder:
// lcm-logger) carry everything at once and unfaulted, so the log holds what
// was published, not what survived the faults.
//
// One thread: epoll over all sockets, a timerfd for the next due delivery,
// a signalfd for SIGINT/SIGTERM (ends the loop; the counters are written).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bridge/lcm_url.hpp"
#include "fault_model.hpp"

namespace swarm::netfault {

using bridge::LcmGroup;
using bridge::parseLcmUrl;

struct MemberSpec {
  std::string netns;  // name under /run/netns, or "self" for the relay's own namespace
  bool clean = false; // links to/from it are never faulted (the recorder)
};

struct RelayOptions {
  LcmGroup group;
  std::vector<MemberSpec> members;
  FaultSpec faults;
  uint64_t seed = 1;
  std::string stats_path;       // JSON counters, rewritten every stats_every_s and at exit ("" = none)
  double stats_every_s = 1.0;
  std::string ready_path;       // written once every socket is open ("" = none)
  int recv_buf_bytes = 4 << 20;
};

class Relay {
 public:
  /// Opens every socket in every member namespace; throws std::runtime_error
  /// naming the namespace and the call that failed.
  explicit Relay(const RelayOptions& opt);
  ~Relay();
  Relay(const Relay&) = delete;
  Relay& operator=(const Relay&) = delete;

  /// Relays until SIGINT/SIGTERM. Returns 0.
  int run();
  /// The counters as JSON text (what --stats writes).
  std::string statsJson() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::netfault
