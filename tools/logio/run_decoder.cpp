#include "run_decoder.hpp"

#include <type_traits>

#include "bridge/channels.hpp"
#include "bridge/decode_exact.hpp"
#include "bridge/payload_guard.hpp"
#include "swarmmsg/signed_envelope_t.hpp"
#include "warmup_channel.hpp"

namespace swarm::logio {
namespace {

using bridge::decodeExact;

}  // namespace

bool isSignedEnvelope(const uint8_t* data, size_t size) {
  if (size < 8) return false;
  uint64_t hash = 0;
  for (int i = 0; i < 8; ++i) hash = (hash << 8) | data[i];
  return static_cast<int64_t>(hash) == swarmmsg::signed_envelope_t::getHash();
}

bool RunDecoder::feed(const std::string& channel, const uint8_t* data, size_t size, int64_t recv_utime) {
  if (isLoggerWarmupChannel(channel)) {
    ++stats_.logger_warmup;
    return false;
  }
  const std::string kind = bridge::channelKind(channel);
  const auto id = bridge::channelId(channel);
  if (!bridge::payloadCountsFit(channel, data, size)) {
    ++stats_.undecodable;
    return false;
  }
  // Signed runs carry each message inside an envelope; a recording is read
  // as trusted, so it is unwrapped without checking the MAC.
  swarmmsg::signed_envelope_t envelope;
  if (isSignedEnvelope(data, size)) {
    if (!decodeExact(data, size, envelope) ||
        !bridge::payloadCountsFit(channel, envelope.payload.data(), envelope.payload.size())) {
      ++stats_.undecodable;
      return false;
    }
    ++stats_.unwrapped_envelopes;
    data = envelope.payload.data();
    size = envelope.payload.size();
  }
  // id_of returns the id a per-drone message claims; channels without an id
  // suffix pass nullptr and are not checked.
  auto deliver = [&](auto msg, auto& callback, auto id_of) -> bool {
    if (!decodeExact(data, size, msg)) {
      ++stats_.undecodable;
      return false;
    }
    if constexpr (!std::is_same_v<decltype(id_of), std::nullptr_t>) {
      if (!id || *id != id_of(msg)) {
        ++stats_.id_mismatch;
        return false;
      }
    }
    ++stats_.decoded;
    ++stats_.per_kind[kind];
    if (callback) callback(msg, recv_utime);
    return true;
  };
  if (kind == "SENSE" && id) {
    // One message carries the drone's state and scan: hand each on.
    auto split = [this](const swarmmsg::drone_sense_t& m, int64_t t) {
      if (m.state.drone_id != m.drone_id || m.scan.drone_id != m.drone_id) {
        ++stats_.id_mismatch;
        return;
      }
      if (on_sense) on_sense(m, t);
      if (on_state) on_state(m.state, t);
      if (on_range) on_range(m.scan, t);
    };
    std::function<void(const swarmmsg::drone_sense_t&, int64_t)> cb = split;
    return deliver(swarmmsg::drone_sense_t{}, cb, [](const auto& m) { return m.drone_id; });
  }
  if (kind == "POSE" && id) return deliver(swarmmsg::agent_pose_t{}, on_pose, [](const auto& m) { return m.agent_id; });
  if (kind == "CMD" && id) return deliver(swarmmsg::command_t{}, on_command, [](const auto& m) { return m.drone_id; });
  if (kind == "STATUS" && id)
    return deliver(swarmmsg::agent_status_t{}, on_status, [](const auto& m) { return m.agent_id; });
  if (kind == "AFFINE") return deliver(swarmmsg::affine_t{}, on_affine, nullptr);
  if (kind == "TICK") return deliver(swarmmsg::sim_tick_t{}, on_tick, nullptr);
  if (kind == "EVENT") return deliver(swarmmsg::sim_event_t{}, on_event, nullptr);
  if (kind == "SIM_STATUS") return deliver(swarmmsg::sim_status_t{}, on_sim_status, nullptr);
  if (kind == "RUN_INFO") return deliver(swarmmsg::run_info_t{}, on_run_info, nullptr);
  ++stats_.foreign_channel;
  return false;
}

}  // namespace swarm::logio
