#include "event_log.hpp"

#include <iostream>

#include "bridge/runtime.hpp"

namespace swarm::launch {

EventLog::EventLog(const std::string& path, bool quiet) : out_(path, std::ios::app), quiet_(quiet) {}

void EventLog::note(const std::string& kind, const std::string& text, const nlohmann::json& extra, bool echo) {
  nlohmann::json j = extra.is_null() ? nlohmann::json::object() : extra;
  j["wall_utime"] = bridge::wallNowUs();
  j["kind"] = kind;
  j["text"] = text;
  out_ << j.dump() << "\n";
  out_.flush();
  if (echo && (!quiet_ || kind != "info")) std::cerr << "swarm-launch: " << text << "\n";
}

}  // namespace swarm::launch
