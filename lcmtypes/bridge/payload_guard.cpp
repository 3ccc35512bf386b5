#include "bridge/payload_guard.hpp"

#include "bridge/channels.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/recorder_ack_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/signed_envelope_t.hpp"
#include "swarmmsg/sim_event_t.hpp"
#include "swarmmsg/sim_status_t.hpp"

namespace swarm::bridge {
namespace {

// Walks the big-endian LCM encoding of run_info_t far enough to read its counts.
class Cursor {
 public:
  Cursor(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  bool skip(size_t k) {
    if (k > n_ - pos_) return false;
    pos_ += k;
    return true;
  }
  bool int64(int64_t& v) {
    if (8 > n_ - pos_) return false;
    uint64_t u = 0;
    for (size_t i = 0; i < 8; ++i) u = (u << 8) | d_[pos_ + i];
    v = static_cast<int64_t>(u);
    pos_ += 8;
    return true;
  }
  bool int32(int32_t& v) {
    if (4 > n_ - pos_) return false;
    const uint8_t* p = d_ + pos_;
    v = static_cast<int32_t>((uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]));
    pos_ += 4;
    return true;
  }
  bool string() {  // int32 length (including the NUL) then the bytes
    int32_t len = 0;
    return int32(len) && len >= 1 && skip(static_cast<size_t>(len));
  }
  bool int16(int16_t& v) {
    if (2 > n_ - pos_) return false;
    v = static_cast<int16_t>((uint16_t(d_[pos_]) << 8) | uint16_t(d_[pos_ + 1]));
    pos_ += 2;
    return true;
  }
  // A count of elements of `bytes_each` that must all fit in what is left.
  bool count(int32_t& n, size_t bytes_each) {
    return int32(n) && n >= 0 && static_cast<size_t>(n) <= (n_ - pos_) / bytes_each;
  }
  size_t left() const { return n_ - pos_; }
 private:
  const uint8_t* d_;
  size_t n_;
  size_t pos_ = 0;
};

// range_scan_t without its fingerprint, from its first field: both counts
// must fit (lcm-gen allocates a small vector per beam before reading it, so
// a garbage num_beams costs tens of thousands of allocations).
bool scanCountsFit(Cursor& c) {
  // utime, tick, drone_id, origin_W[3], max_range_m
  constexpr size_t kHead = 8 + 8 + 4 + 24 + 4;
  // per beam: dir_W[3] + range_m + status + hit_W[3]; per nearby drone: id + p[3] + v[3]
  constexpr size_t kPerBeam = 12 + 4 + 1 + 12, kPerNearby = 4 + 12 + 12;
  // Too short to hold a count: the decoder finds that out without allocating.
  int16_t beams = 0, nearby = 0;
  if (!c.skip(kHead) || !c.int16(beams)) return true;
  if (beams < 0) return true;
  if (static_cast<size_t>(beams) > c.left() / kPerBeam) return false;
  if (!c.skip(static_cast<size_t>(beams) * kPerBeam + 4) || !c.int16(nearby)) return true;  // + detect_range_m
  return nearby < 0 || static_cast<size_t>(nearby) <= c.left() / kPerNearby;
}

// A type whose one string is its last field, after fixed-size fields only
// (agent_status_t, sim_event_t, sim_status_t): the string's length must be
// at least 1 (it counts the '\0') and fit. lcm-gen's decoder assigns
// `length - 1` bytes: a length of INT32_MIN overflows to INT32_MAX, a 2 GB
// read past the packet (found by fuzz_decode).
template <class Msg>
bool lastStringFits(Cursor& c) {
  // The fixed part is the encoded size of a message with an empty string
  // (4 bytes of length + its '\0') without the string.
  static const size_t kFixed = static_cast<size_t>(Msg{}._getEncodedSizeNoHash()) - 4 - 1;
  int32_t len = 0;
  if (!c.skip(kFixed) || !c.int32(len)) return true;  // too short: the decoder refuses it safely
  return len >= 1 && static_cast<size_t>(len) <= c.left();
}

}  // namespace

bool payloadCountsFit(const std::string& channel, const uint8_t* data, size_t size) {
  Cursor c(data, size);
  int64_t hash = 0;
  if (!c.int64(hash)) return true;  // too short for any type: the decoder rejects it
  if (hash == swarmmsg::signed_envelope_t::getHash()) {
    // wall_utime, counter, key_id, then payload_size bytes and the 32-byte MAC
    int32_t payload = 0;
    return c.skip(8 + 8 + 4) && c.count(payload, 1) && static_cast<size_t>(payload) + 32 <= size;
  }
  if (hash == swarmmsg::range_scan_t::getHash()) return scanCountsFit(c);
  if (hash == swarmmsg::drone_sense_t::getHash()) {
    // utime, tick, drone_id, then the fixed-size drone_state_t, then the scan.
    static const size_t kState = static_cast<size_t>(swarmmsg::drone_state_t{}._getEncodedSizeNoHash());
    return !c.skip(8 + 8 + 4 + kState) || scanCountsFit(c);
  }
  if (hash == swarmmsg::agent_status_t::getHash()) return lastStringFits<swarmmsg::agent_status_t>(c);
  if (hash == swarmmsg::sim_event_t::getHash()) return lastStringFits<swarmmsg::sim_event_t>(c);
  if (hash == swarmmsg::sim_status_t::getHash()) return lastStringFits<swarmmsg::sim_status_t>(c);
  if (hash == swarmmsg::recorder_ack_t::getHash()) {
    // wall_utime, sim_tick, messages_written, then num_agents ids (4) and ticks (8)
    int32_t agents = 0;
    return c.skip(8 + 8 + 8) && c.count(agents, 4 + 8);
  }
  // Another type's fingerprint: the decoder rejects it before allocating anything.
  if (hash != swarmmsg::run_info_t::getHash()) return true;
  // utime, scenario_name, scenario_path, world_path, dimension
  if (!c.skip(8) || !c.string() || !c.string() || !c.string() || !c.skip(1)) return false;
  int32_t agents = 0, edges = 0;
  // per agent: agent_id (4) + role (1) + nominal (24) + body_radius_m (4)
  constexpr size_t kPerAgent = 4 + 1 + 24 + 4;
  if (!c.count(agents, kPerAgent) || !c.skip(static_cast<size_t>(agents) * kPerAgent)) return false;
  return c.count(edges, 8);
}

}  // namespace swarm::bridge
