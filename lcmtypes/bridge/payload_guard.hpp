// A check that runs before the generated LCM decoder sees a payload.
//
// Why: lcm-gen's C++ decode (LCM 1.3.1) resizes its vectors to whatever count
// the payload declares before checking that the bytes are there. A run_info_t
// whose fingerprint survived but whose int32 num_agents or num_edges is garbage
// (a corrupt log, a forged packet) makes it allocate and zero up to gigabytes
// before the length check fails: slow at best, std::bad_alloc or the OOM killer
// (which no try/catch stops) at worst, depending on the count and the machine. Negative
// counts and bad string lengths only throw (std::length_error), which the
// caller catches. signed_envelope_t (any channel) has the same problem with
// its int32 payload_size. range_scan_t and drone_sense_t (any channel) have
// int16 counts, but the decoder allocates one small vector per beam before
// the length check: a garbage num_beams of 32767 costs ~65,000 allocations per
// packet, a cheap way to load a receiver, so their counts are checked too.
// Strings: the decoder assigns `length - 1` bytes, and a length of INT32_MIN
// overflows to INT32_MAX, a 2 GB read past the packet (fuzz_decode found it
// in sim_status_t): the string lengths of agent_status_t, sim_event_t,
// sim_status_t and run_info_t must be >= 1 and fit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace swarm::bridge {

/// False when `data` (any channel) is a run_info_t whose strings or declared
/// num_agents or num_edges, a signed_envelope_t whose payload_size, a
/// recorder_ack_t whose num_agents, a range_scan_t or drone_sense_t whose
/// num_beams or num_nearby, or an
/// agent_status_t, sim_event_t or sim_status_t whose string length is
/// negative, zero where it counts a '\0', or cannot fit in its `size` bytes
/// (it must not be decoded); true for everything else (the decoder then
/// judges it).
bool payloadCountsFit(const std::string& channel, const uint8_t* data, size_t size);

}  // namespace swarm::bridge
