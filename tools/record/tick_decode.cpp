#include "tick_decode.hpp"

#include "bridge/decode_exact.hpp"
#include "bridge/message_checks.hpp"
#include "bridge/payload_guard.hpp"

#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/signed_envelope_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::record {
namespace {

template <class Msg>
std::optional<int64_t> tickOf(const uint8_t* data, size_t size) {
  Msg m;
  if (!bridge::decodeExact(data, size, m)) return std::nullopt;
  // The Bus's structural check (a SWARM_TICK's time must match its tick): a
  // garbage message with a valid fingerprint must not move the ledger.
  if (m.tick < 0 || bridge::malformedReason(m, "") != nullptr) return std::nullopt;
  return m.tick;
}

template <class Msg>
std::optional<int64_t> plainOrSigned(const uint8_t* data, size_t size) {
  if (auto t = tickOf<Msg>(data, size)) return t;
  // payloadCountsFit first: a garbage payload_size would make the decoder allocate up to 2 GB.
  if (!bridge::payloadCountsFit("", data, size)) return std::nullopt;
  swarmmsg::signed_envelope_t env;
  if (!bridge::decodeExact(data, size, env)) return std::nullopt;
  return tickOf<Msg>(env.payload.data(), env.payload.size());
}

}  // namespace

std::optional<int64_t> decodeTick(const std::string& kind, const uint8_t* data, size_t size) {
  if (kind == "TICK") return plainOrSigned<swarmmsg::sim_tick_t>(data, size);
  if (kind == "CMD") return plainOrSigned<swarmmsg::command_t>(data, size);
  if (kind == "POSE") return plainOrSigned<swarmmsg::agent_pose_t>(data, size);
  return std::nullopt;
}

}  // namespace swarm::record
