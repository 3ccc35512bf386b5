// Turns raw LCM events (from a log file or live traffic) into typed swarm
// messages, by channel kind. Anything else is counted, never fatal: a foreign
// channel, a message of another program's types, an undecodable payload.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_event_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::logio {

struct DecodeStats {
  int64_t decoded = 0;
  int64_t foreign_channel = 0;  // not a SWARM_* channel we know
  int64_t logger_warmup = 0;    // the launcher's warm-up messages a stock logger wrote (warmup_channel.hpp)
  int64_t undecodable = 0;      // a known channel whose payload does not decode exactly
  int64_t id_mismatch = 0;      // per-drone message whose id differs from its channel (or is < 1)
  int64_t unwrapped_envelopes = 0;  // signed messages read through their envelope
  std::map<std::string, int64_t> per_kind;  // decoded count per channel kind
};

/// What a reader of runs is told, one callback per message kind (any may be
/// empty); the int64_t is the logger's (or receiver's) wall time [us].
struct RunHandlers {
  std::function<void(const swarmmsg::run_info_t&, int64_t)> on_run_info;
  // SWARM_SENSE_<id> is split into its state and scan (on_state, on_range);
  // on_sense sees the whole message first.
  std::function<void(const swarmmsg::drone_sense_t&, int64_t)> on_sense;
  std::function<void(const swarmmsg::drone_state_t&, int64_t)> on_state;
  std::function<void(const swarmmsg::range_scan_t&, int64_t)> on_range;
  std::function<void(const swarmmsg::agent_pose_t&, int64_t)> on_pose;
  std::function<void(const swarmmsg::command_t&, int64_t)> on_command;
  std::function<void(const swarmmsg::affine_t&, int64_t)> on_affine;
  std::function<void(const swarmmsg::sim_tick_t&, int64_t)> on_tick;
  std::function<void(const swarmmsg::agent_status_t&, int64_t)> on_status;
  std::function<void(const swarmmsg::sim_event_t&, int64_t)> on_event;
  std::function<void(const swarmmsg::sim_status_t&, int64_t)> on_sim_status;
};

/// True when `data` starts with signed_envelope_t's fingerprint (a signed run's message).
bool isSignedEnvelope(const uint8_t* data, size_t size);

class RunDecoder : public RunHandlers {
 public:
  /// Decodes one event; `recv_utime` is the logger's (or receiver's) wall time.
  /// Returns true when the event was a known, well-formed swarm message.
  bool feed(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime);
  const DecodeStats& stats() const { return stats_; }

 private:
  DecodeStats stats_;
};

}  // namespace swarm::logio
