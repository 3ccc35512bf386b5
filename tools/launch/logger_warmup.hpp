// Makes the stock lcm-logger listen on every port of an mpudpm URL before the
// run's processes start.
//
// Why: mpudpm maps each channel to one port of its range (djb2 hash of the
// name modulo nports). A subscriber to a regex (the logger's ".*") opens a
// port's socket only when it hears a channel-to-port mapping update for a
// channel on it, and a publisher sends that update just before the channel's
// first message: the first message on every port races the logger's join and
// was missing from the log (measured: the first status of the agents started
// first). Publishing one empty message on a channel of each port the run's
// channels use, and waiting for the logger to hear them, closes the race:
// these LCM_LOGGER_WARMUP_<k> channels (logio/warmup_channel.hpp) are the only
// extra entries a stock logger's log can hold; swarm-record does not write them.
// (Only those ports: a logger on all 1000 ports of a 100-agent range passes
// FD_SETSIZE and LCM's select() aborts.)
#pragma once

#include <string>
#include <vector>

namespace swarm::launch {

/// For an mpudpm:// URL: publishes one empty message on a channel of every
/// port that one of `channels` maps to, then waits `settle_s`; returns the
/// number of ports warmed (0 for any other provider, which needs nothing).
/// Throws std::runtime_error when LCM cannot start on the URL.
int warmUpLoggerPorts(const std::string& lcm_url, const std::vector<std::string>& channels, double settle_s = 0.3);

}  // namespace swarm::launch
