// The run's event log, DIR/launch_events.jsonl: one JSON object a line
// (wall_utime, kind, text and the event's own fields), echoed on stderr.
#pragma once

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace swarm::launch {

class EventLog {
 public:
  EventLog(const std::string& path, bool quiet);
  /// Records an event; echoes it on stderr unless `echo` is false, or quiet and of kind "info".
  void note(const std::string& kind, const std::string& text, const nlohmann::json& extra = {}, bool echo = true);

 private:
  std::ofstream out_;
  bool quiet_;
};

}  // namespace swarm::launch
