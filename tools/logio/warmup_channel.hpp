// The launcher's logger warm-up channels (tools/launch/logger_warmup.hpp): one
// empty message per mpudpm port just before the run, so that the recorder
// has joined every port when the run's first message comes. They are no
// message of the run and no LCM type decodes them: the project's recorder
// does not write them, and a reader of a log from the stock lcm-logger (which
// writes what it hears) counts them apart, never as foreign traffic.
#pragma once

#include <string_view>

namespace swarm::logio {

inline constexpr std::string_view kLoggerWarmupPrefix = "LCM_LOGGER_WARMUP_";

/// True for a warm-up channel (kLoggerWarmupPrefix and a port's number).
inline bool isLoggerWarmupChannel(std::string_view channel) {
  return channel.substr(0, kLoggerWarmupPrefix.size()) == kLoggerWarmupPrefix;
}

}  // namespace swarm::logio
