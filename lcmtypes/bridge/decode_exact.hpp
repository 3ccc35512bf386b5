// Decodes an lcm-gen message exactly: every byte used and no exception (a
// negative count or string length makes lcm-gen's decoder throw
// std::length_error). Where the bytes may be garbage, run payloadCountsFit
// first (payload_guard.hpp): the decoder allocates whatever a count declares
// before it checks that the bytes are there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>

namespace swarm::bridge {

template <class Msg>
bool decodeExact(const uint8_t* data, size_t size, Msg& out) {
  try {
    const int used = out.decode(data, 0, static_cast<int>(size));
    return used >= 0 && static_cast<size_t>(used) == size;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace swarm::bridge
