// Lockstep: swarm-record publishes a recorder_ack_t as soon as it listens on
// every channel (and every 200 ms after), so the launcher can go on once it
// has heard one instead of after a fixed pause. Subscribe before the
// recorder starts, then await().
#pragma once

#include <string>

#include "bridge/bus.hpp"

namespace swarm::launch {

class RecorderReady {
 public:
  /// Listens on the run's recorder channel (throws like bridge::Bus).
  explicit RecorderReady(const std::string& lcm_url);
  /// Waits until the recorder's first acknowledgement or `max_wait_s` [s
  /// wall]; true when it was heard.
  bool await(double max_wait_s);

 private:
  bridge::Bus bus_;
  bool heard_ = false;
};

}  // namespace swarm::launch
