// The LCM URL and port rules the direct receive path depends on (no sockets).
#include <gtest/gtest.h>

#include <algorithm>

#include <map>
#include <stdexcept>

#include "bridge/channels.hpp"
#include "bridge/lcm_url.hpp"

namespace swarm::bridge {
namespace {

TEST(LcmUrl, ParsesUdpmAndMpudpm) {
  const LcmGroup u = parseLcmUrl("udpm://239.255.76.67:7667?ttl=0");
  EXPECT_FALSE(u.multiport);
  EXPECT_EQ(u.nports, 1);
  EXPECT_EQ(u.base_port, 7667);
  const LcmGroup m = parseLcmUrl("mpudpm://239.255.1.2:9000?ttl=0&nports=64&recv_buf_size=4096");
  EXPECT_TRUE(m.multiport);
  EXPECT_EQ(m.address, "239.255.1.2");
  EXPECT_EQ(m.nports, 64);
  EXPECT_EQ(m.recv_buf_bytes, 4096);
  EXPECT_TRUE(isMulticastUrl("udpm://239.255.76.67:7667"));
  EXPECT_FALSE(isMulticastUrl("memq://"));
}

TEST(LcmUrl, RejectsWhatItCannotReceive) {
  EXPECT_THROW(parseLcmUrl("memq://"), std::invalid_argument);
  EXPECT_THROW(parseLcmUrl("udpm://10.0.0.1:7667"), std::invalid_argument);         // not multicast
  EXPECT_THROW(parseLcmUrl("mpudpm://239.255.76.67:7667?ttl=0"), std::invalid_argument);  // no nports
  EXPECT_THROW(parseLcmUrl("mpudpm://239.255.76.67:65500?nports=100"), std::invalid_argument);
  EXPECT_THROW(parseLcmUrl("mpudpm://239.255.76.67:7667?nports=x"), std::invalid_argument);
}

TEST(LcmUrl, PortsFollowLcmsDjb2Rule) {
  // Reference values: djb2 as lcm_mpudpm.c computes it, by hand for "A"
  // (5381 * 33 + 65 = 177638) and checked against a Python reimplementation
  // for SWARM_TICK (2059892441, 145 modulo 172).
  const LcmGroup g = parseLcmUrl("mpudpm://239.255.76.67:7667?nports=172");
  EXPECT_EQ(portForChannel(g, "A"), 7667 + 177638 % 172);
  EXPECT_EQ(portForChannel(g, "SWARM_TICK"), 7667 + 145);
  EXPECT_EQ(portForChannel(parseLcmUrl("udpm://239.255.76.67:7000"), "SWARM_TICK"), 7000);
}

// How many channels share a port with another, counting each channel on a
// port of LCM's internal channels 1000 times.
int sharedPorts(const std::vector<std::string>& channels, int nports) {
  LcmGroup g;
  g.multiport = true;
  g.nports = nports;
  std::map<int, int> load;
  load[g.base_port] = 1000;
  for (const auto& c : lcmInternalChannels()) load[portForChannel(g, c)] = 1000;
  int shared = 0;
  for (const auto& c : channels) shared += load[portForChannel(g, c)]++;
  return shared;
}

TEST(LcmUrl, ChosenPortCountKeepsTheSwarmOffLcmsInternalPorts) {
  for (int n : {5, 7, 25, 50, 100, 200, 250}) {
    const std::vector<std::string> channels = swarmChannels(n);
    const int lo = 4 * static_cast<int>(channels.size());
    const int nports = choosePortCount(channels, lo, lo + 100);
    EXPECT_GE(nports, lo);
    EXPECT_LE(nports, lo + 100);
    const int shared = sharedPorts(channels, nports);
    EXPECT_LT(shared, 1000) << n << " agents: a swarm channel shares a port with LCM's internal channels";
    // The choice is never worse than the range's first count.
    EXPECT_LE(shared, sharedPorts(channels, lo));
  }
  // 50 agents: without the base port kept free, 875 ports put SWARM_CMD_13 on
  // it, and every process's LCM thread woke at each of its commands.
  {
    const std::vector<std::string> channels = swarmChannels(50);
    const int lo = std::clamp(4 * static_cast<int>(channels.size()), 64, 900);
    const int nports = choosePortCount(channels, lo, lo + 100);
    EXPECT_NE(nports, 875);
    LcmGroup g;
    g.multiport = true;
    g.nports = nports;
    for (const std::string& c : channels) EXPECT_NE(portForChannel(g, c), g.base_port) << c << " on the base port";
  }
  // 7 agents at the old fixed count (4 ports per channel = 172): SWARM_TICK
  // landed on #!mpudpm_CH2PRT_REQ's port and woke every process's LCM thread.
  LcmGroup old;
  old.multiport = true;
  old.nports = 172;
  EXPECT_EQ(portForChannel(old, "SWARM_TICK"), portForChannel(old, "#!mpudpm_CH2PRT_REQ"));
  EXPECT_THROW(choosePortCount({"A"}, 0, 10), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::bridge
