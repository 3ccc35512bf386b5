// The multicast group, port range and options of an LCM udpm:// or mpudpm://
// URL, and LCM 1.3.1's channel-to-port rule, for the code that opens sockets
// on LCM's wire itself (the Bus's direct receive path, the fault relay).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarm::bridge {

struct LcmGroup {
  std::string address = "239.255.76.67";
  int base_port = 7667;
  int nports = 1;           // mpudpm: channels hash onto base_port .. base_port + nports - 1
  bool multiport = false;   // mpudpm:// (else udpm://: every channel on base_port)
  int recv_buf_bytes = 0;   // recv_buf_size= (0: the kernel default)
};

/// Parses "udpm://A:P?..." (one port) or "mpudpm://A:P?...&nports=N...".
/// Throws std::invalid_argument for any other provider or a malformed URL.
LcmGroup parseLcmUrl(const std::string& url);

/// True for the URLs parseLcmUrl accepts (memq://, file:// ... are not).
bool isMulticastUrl(const std::string& url);

/// The UDP port LCM 1.3.1 sends `channel` to: mpudpm uses
/// base_port + djb2(channel) % nports (lcm_mpudpm.c, map_channel_to_port),
/// udpm the one port.
int portForChannel(const LcmGroup& group, const std::string& channel);

/// LCM 1.3.1's own mpudpm channels (the channel-to-port map and its self
/// test). Every lcm::LCM's reader thread listens on their ports.
const std::vector<std::string>& lcmInternalChannels();

/// The mpudpm port count in [min_ports, max_ports] that spreads `channels`
/// best: first, none of them on a port of LCM's internal channels or on the
/// base port (that traffic wakes the reader thread of every LCM process,
/// subscribed or not); then the fewest channels that share a port. Ties:
/// the smallest count.
int choosePortCount(const std::vector<std::string>& channels, int min_ports, int max_ports);

/// The LCM URL of a swarm of num_agents whose scenario names none: mpudpm
/// (one port per channel hash, so a process only receives the channels it
/// subscribes to), never leaving the host (ttl=0).
std::string defaultLcmUrl(int num_agents);

}  // namespace swarm::bridge
