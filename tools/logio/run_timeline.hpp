// RunTimeline: a run read once, from its LCM log or from live traffic. Every
// tool that reads runs (swarm-report, swarm-render, swarm-timing, the
// launcher's log audit, the fault tests) reads them through it, so that:
//  - every event is guarded and decoded the same way (a payload whose array
//    counts cannot fit is refused, a signed envelope is unwrapped without its
//    MAC - a recording is trusted - and whatever makes a generated decoder
//    throw is caught and counted: no input ends a tool early);
//  - sequence gaps follow one rule (common/sequence_tracker.hpp: a message
//    logged after a later one of its stream is late, not lost; one logged
//    twice is a duplicate). Streams: SWARM_POSE_<id> / SWARM_CMD_<id> by seq
//    (with the tick, which tells a restarted agent), SWARM_AFFINE by seq per
//    source_id, SWARM_SENSE_<id> and SWARM_TICK by tick;
//  - the log's size is known per channel (what a recording is made of).
// Ticks are grouped by logio::TickGrouper, targets and formation errors come
// from formation_target.hpp (core/formation's target function).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "common/sequence_tracker.hpp"
#include "log_reader.hpp"
#include "run_decoder.hpp"

namespace swarm::logio {

/// Counters of the guard in front of the decoder (bridge/payload_guard.hpp).
struct GuardStats {
  int64_t rejected_by_guard = 0;    // payloads whose array counts could not fit (never decoded)
  int64_t decode_exceptions = 0;    // decoder threw on a malformed payload (caught, counted)
  int64_t unwrapped_envelopes = 0;  // signed_envelope_t payloads read without checking the MAC
  int64_t bad_envelopes = 0;        // envelopes that did not decode
};

/// What one channel takes in the log.
struct ChannelSize {
  int64_t events = 0;
  int64_t bytes = 0;  // as stored: 28-byte event header + channel name + payload
};

/// One sender's sequence on one channel, and what the log holds of it.
struct SequenceStream {
  std::string channel;  // where it is logged
  int source_id = 0;    // SWARM_AFFINE: the publishing agent; else 0
  SequenceTracker tracker;
};

/// What a pass over a log file saw.
struct LogPass {
  std::string open_error;  // non-empty when the file could not be opened (nothing else is valid then)
  int64_t file_bytes = 0;
  LogReadStats read;
  std::string damage;   // LogReader::damageReport(), "" for a clean log
  int64_t skipped = 0;  // events not decoded because the caller's `skip` said so
};

class RunTimeline {
 public:
  RunTimeline();
  RunTimeline(const RunTimeline&) = delete;
  RunTimeline& operator=(const RunTimeline&) = delete;

  /// The caller's callbacks: set them before read()/feed().
  RunHandlers on;
  /// Called after every event with its channel, its size as stored and
  /// whether it decoded as a swarm message (may be empty).
  std::function<void(const std::string& channel, int64_t bytes, bool decoded)> on_raw;

  /// Reads `path` from the start, every event through feed(), except those
  /// whose channel `skip` (may be empty) returns true for: they are counted
  /// in size and LogPass::skipped only (decoding is most of a pass's cost).
  /// on_progress (may be empty) gets the fraction read, about every 1%.
  /// Never throws for bad input: an unopenable file sets open_error.
  LogPass read(const std::string& path, const std::function<void(double)>& on_progress = {},
               const std::function<bool(const std::string&)>& skip = {});

  /// One raw event (a log's or live traffic's): sized, guarded, decoded,
  /// sequenced, handed to `on`. True when it was a well-formed swarm message.
  bool feed(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime);

  int64_t events() const { return events_; }
  const DecodeStats& decodeStats() const { return decoder_.stats(); }
  const GuardStats& guard() const { return guard_; }
  /// Per channel, every event seen (swarm or not).
  const std::map<std::string, ChannelSize>& channelSizes() const { return sizes_; }
  /// The same summed by kind ("SENSE", "POSE", ...; others under their own name).
  std::map<std::string, ChannelSize> sizesByKind() const;
  /// Bytes of the range scans inside the SWARM_SENSE_<id> payloads decoded
  /// (the scans are most of a log: 32 beams take ~0.9 kB a drone a tick).
  int64_t rangeScanBytes() const { return range_scan_bytes_; }
  /// Key: the channel, or "SWARM_AFFINE/<source_id>".
  const std::map<std::string, SequenceStream>& sequences() const { return streams_; }

 private:
  void sequence(const std::string& key, int source_id, int64_t seq, std::optional<int64_t> tick);
  int64_t countSize(const std::string& channel, size_t payload_bytes);  // returns the event's bytes
  bool decode(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime);

  RunDecoder decoder_;
  GuardStats guard_;
  int64_t events_ = 0;
  int64_t range_scan_bytes_ = 0;
  std::map<std::string, ChannelSize> sizes_;
  std::map<std::string, SequenceStream> streams_;
  const std::string* channel_ = nullptr;  // channel of the event being decoded
};

/// Bytes an event takes in an LCM log: header, channel name, payload.
constexpr int64_t kLogEventHeaderBytes = 28;

}  // namespace swarm::logio
