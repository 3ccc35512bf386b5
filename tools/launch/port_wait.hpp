// Waiting for a local server to accept connections: swarm-launch --view
// starts the flight once the page can be loaded, so that the view shows the
// whole run (the Python server takes a few seconds to start on a busy machine).
#pragma once

#include <functional>

namespace swarm::launch {

/// Polls 127.0.0.1:`port` until a TCP connection succeeds (true), `alive`
/// returns false, or `timeout_s` of wall time passes (false).
bool waitForTcpPort(int port, double timeout_s, const std::function<bool()>& alive);

}  // namespace swarm::launch
