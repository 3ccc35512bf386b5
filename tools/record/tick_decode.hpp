// The tick a barrier message stands for, read from its bytes: SWARM_TICK's
// sim_tick_t, a command_t or an agent_pose_t, also inside a signed envelope
// (the recorder holds no key: the simulator verifies, the recorder only
// needs to know which tick a message it has written belongs to).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace swarm::record {

/// `kind` is AnswerLedger::answerKind's: "TICK", "CMD" or "POSE". nullopt
/// when the bytes are not that type (plain or signed).
std::optional<int64_t> decodeTick(const std::string& kind, const uint8_t* data, size_t size);

}  // namespace swarm::record
