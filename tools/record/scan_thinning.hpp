// Keeps a log small without changing the flight: the range scans are most
// of a recording (32 beams of direction, range, status and hit point take
// ~0.9 kB of each ~1.26 kB SWARM_SENSE_<id> message: 57% of the paper's 40 s
// log of 35 MB), and a sweep or a long run rarely needs every one. With
// --scans-every N the recorder writes the beams of every N-th tick only; on
// the other ticks the message keeps the drone's state, the scan's header
// (origin, range, tick) and the nearby drones, with no beams (num_beams 0).
// The message count per channel is unchanged, so the log audit still checks
// every message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::record {

/// The payload to write for a SWARM_SENSE_<id> message: nullopt to write it
/// as it came (its tick is a multiple of `every_ticks`, `every_ticks` <= 1,
/// or the bytes are not a plain drone_sense_t); else the same message without
/// its beams, re-encoded.
std::optional<std::vector<uint8_t>> thinnedSense(const uint8_t* data, size_t size, int64_t every_ticks);

}  // namespace swarm::record
