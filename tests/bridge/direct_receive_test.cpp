// The Bus's direct receive path (udpm_receiver.hpp) against real LCM
// publishers over loopback multicast. Runs inside tests/netns_run.sh.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <numeric>
#include <set>

#include "bridge/bus.hpp"
#include "bridge/channels.hpp"
#include "bridge/lcm_url.hpp"
#include "bridge/runtime.hpp"
#include "bridge/udpm_receiver.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::bridge {
namespace {

const std::string kUrl = "mpudpm://239.255.76.67:7667?ttl=0&nports=64";
constexpr int64_t kSecond = 1'000'000'000;

swarmmsg::agent_pose_t makePose(int id, int64_t seq) {
  swarmmsg::agent_pose_t p{};
  p.agent_id = id;
  p.seq = seq;
  p.tick = seq;
  return p;
}

// A channel other than `channel` that LCM sends to the same port.
std::string portMate(const std::string& url, const std::string& channel) {
  const LcmGroup g = parseLcmUrl(url);
  for (int i = 0;; ++i) {
    const std::string c = "MATE_" + std::to_string(i);
    if (portForChannel(g, c) == portForChannel(g, channel)) return c;
  }
}

// Drains `rx` until `n` messages arrived or a second passed.
std::vector<std::vector<uint8_t>> receive(UdpmReceiver& rx, size_t n) {
  std::vector<std::vector<uint8_t>> got;
  const int64_t give_up = monoNowNs() + kSecond;
  while (got.size() < n && monoNowNs() < give_up) {
    rx.drain([&](const std::string&, const uint8_t* d, size_t s, int64_t) { got.emplace_back(d, d + s); });
    usleep(1000);
  }
  return got;
}

TEST(DirectReceive, MessagesPublishedByLcmArriveInOrderWithTheKernelsStamp) {
  Bus pub(kUrl);
  Bus sub(kUrl, ReceivePath::kDirect);
  ASSERT_NE(sub.directCounters(), nullptr);
  std::vector<int64_t> seqs;
  int64_t first_stamp = 0;
  sub.subscribe<swarmmsg::agent_pose_t>(poseChannel(3), [&](const swarmmsg::agent_pose_t& m, const RxInfo& rx) {
    if (seqs.empty()) first_stamp = rx.recv_utime;
    seqs.push_back(m.seq);
    return true;
  });
  const int64_t t0_us = wallNowUs();
  const std::string mate = portMate(kUrl, poseChannel(3));
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(pub.publish(poseChannel(3), makePose(3, i)));
    ASSERT_TRUE(pub.publish(mate, makePose(3, i)));  // same port, not subscribed
  }
  sub.handleUntil(monoNowNs() + 2 * kSecond, [&] { return seqs.size() == 100; });
  ASSERT_EQ(seqs.size(), 100u);
  std::vector<int64_t> expected(100);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(seqs, expected);
  EXPECT_GE(first_stamp, t0_us);
  EXPECT_LE(first_stamp, wallNowUs());
  EXPECT_EQ(sub.counters().received, 100);
  sub.drain();
  EXPECT_GE(sub.directCounters()->other_channels, 1);
  EXPECT_EQ(sub.directCounters()->malformed, 0);
}

TEST(DirectReceive, LongMessagesAreReassembledFromLcmsFragments) {
  const std::string url = kUrl + "&recv_buf_size=2097152";  // the socket buffer is the only queue
  lcm::LCM pub(url);
  UdpmReceiver rx(url);
  rx.add("BIG");
  std::vector<uint8_t> big(300'000);
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<uint8_t>(i * 7 + (i >> 11));
  ASSERT_EQ(pub.publish("BIG", big.data(), static_cast<unsigned>(big.size())), 0);
  const std::vector<uint8_t> small{1, 2, 3};
  ASSERT_EQ(pub.publish("BIG", small.data(), 3), 0);
  const auto got = receive(rx, 2);
  ASSERT_EQ(got.size(), 2u) << "datagrams " << rx.counters().datagrams << ", kernel drops "
                            << rx.counters().kernel_dropped;
  EXPECT_EQ(got[0], big);
  EXPECT_EQ(got[1], small);
  EXPECT_EQ(rx.counters().fragments_dropped, 0);
  EXPECT_EQ(rx.counters().kernel_dropped, 0);
}

TEST(DirectReceive, DatagramsTheKernelDropsAreCounted) {
  // A 64 KiB socket buffer cannot hold a 300 kB burst that nobody reads
  // meanwhile: the kernel drops fragments, the receiver says how many, and
  // the incomplete message is never delivered.
  const std::string url = kUrl + "&recv_buf_size=65536";
  lcm::LCM pub(url);
  UdpmReceiver rx(url);
  rx.add("BIG");
  const std::vector<uint8_t> big(300'000, 5), small{1, 2, 3};
  ASSERT_EQ(pub.publish("BIG", big.data(), static_cast<unsigned>(big.size())), 0);
  const auto first = receive(rx, 1);  // whatever fragments fitted: nothing complete
  EXPECT_TRUE(first.empty());
  ASSERT_EQ(pub.publish("BIG", small.data(), 3), 0);  // carries the drop count
  const auto got = receive(rx, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], small);
  EXPECT_GE(rx.counters().kernel_dropped, 1);
}

TEST(DirectReceive, ForeignAndBrokenDatagramsAreCountedAndDropped) {
  UdpmReceiver rx(kUrl);
  rx.add("SWARM_TICK");
  const LcmGroup g = parseLcmUrl(kUrl);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  inet_aton(g.address.c_str(), &to.sin_addr);
  to.sin_port = htons(static_cast<uint16_t>(portForChannel(g, "SWARM_TICK")));
  auto send = [&](const std::vector<uint8_t>& d) {
    ASSERT_EQ(sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(d.size()));
  };
  send({'h', 'e', 'l', 'l', 'o'});                                 // not LCM at all
  std::vector<uint8_t> no_nul{'L', 'C', '0', '2', 0, 0, 0, 1};
  no_nul.resize(8 + 100, 'x');                                     // channel never terminated
  send(no_nul);
  std::vector<uint8_t> bad_frag{'L', 'C', '0', '3', 0, 0, 0, 2, 0, 0, 0, 10, 0, 0, 0, 50, 0, 1, 0, 2};
  bad_frag.resize(bad_frag.size() + 20, 'y');                      // offset 50 past a 10-byte message
  send(bad_frag);
  close(fd);
  lcm::LCM pub(kUrl);
  const uint8_t ok[4] = {9, 8, 7, 6};
  ASSERT_EQ(pub.publish("SWARM_TICK", ok, 4), 0);
  const auto got = receive(rx, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], std::vector<uint8_t>(ok, ok + 4));
  EXPECT_EQ(rx.counters().malformed, 3);
}

// One sender's two long messages on two ports: the second (on the socket
// read first) arrives while the first is still half in. Both complete.
TEST(DirectReceive, ALongMessageSurvivesItsSendersNextOneOnAnotherPort) {
  UdpmReceiver rx(kUrl);
  const LcmGroup g = parseLcmUrl(kUrl);
  const std::string a = "LONG_A", b = "LONG_B";
  ASSERT_NE(portForChannel(g, a), portForChannel(g, b));
  rx.add(b);  // socket 0: read before a's
  rx.add(a);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  // An LC03 fragment: seqno, total size, offset, fragment number and count;
  // fragment 0 carries the channel.
  auto fragment = [&](const std::string& channel, uint32_t seqno, const std::vector<uint8_t>& body, uint32_t offset,
                      uint16_t no, uint16_t count) {
    std::vector<uint8_t> d{'L', 'C', '0', '3'};
    for (uint32_t v : {seqno, static_cast<uint32_t>(body.size()), offset})
      for (int k = 3; k >= 0; --k) d.push_back(static_cast<uint8_t>(v >> (8 * k)));
    for (uint16_t v : {no, count})
      for (int k = 1; k >= 0; --k) d.push_back(static_cast<uint8_t>(v >> (8 * k)));
    if (no == 0) d.insert(d.end(), channel.begin(), channel.end() + 1);
    const size_t half = body.size() / 2;
    d.insert(d.end(), body.begin() + (no == 0 ? 0 : half), no == 0 ? body.begin() + half : body.end());
    sockaddr_in to{};
    to.sin_family = AF_INET;
    inet_aton(g.address.c_str(), &to.sin_addr);
    to.sin_port = htons(static_cast<uint16_t>(portForChannel(g, channel)));
    ASSERT_EQ(sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(d.size()));
  };
  std::vector<uint8_t> body_a(2000), body_b(3000);
  std::iota(body_a.begin(), body_a.end(), 0);
  std::iota(body_b.begin(), body_b.end(), 7);
  std::vector<std::pair<std::string, std::vector<uint8_t>>> got;
  const auto drain = [&] {
    usleep(20000);  // loopback delivery
    rx.drain([&](const std::string& c, const uint8_t* d, size_t n, int64_t) { got.emplace_back(c, std::vector<uint8_t>(d, d + n)); });
  };
  fragment(a, 1, body_a, 0, 0, 2);  // a's first half...
  drain();
  fragment(b, 2, body_b, 0, 0, 2);  // ...the sender's next message, whole...
  fragment(b, 2, body_b, 1500, 1, 2);
  fragment(a, 1, body_a, 1000, 1, 2);  // ...and a's second half
  drain();
  close(fd);
  ASSERT_EQ(got.size(), 2u) << "fragments dropped " << rx.counters().fragments_dropped;
  EXPECT_EQ(got[0], std::make_pair(b, body_b));
  EXPECT_EQ(got[1], std::make_pair(a, body_a));
  EXPECT_EQ(rx.counters().fragments_dropped, 0);
}

// readyFd() polls readable while any socket holds data, and a drain reads
// what the sockets that hold data have, in the order the channels were added,
// whichever of many ports they came on.
TEST(DirectReceive, ReadyFdWakesForAnyOfManySocketsAndDrainTakesWhatTheyHold) {
  Bus pub(kUrl);
  UdpmReceiver rx(kUrl);
  const LcmGroup g = parseLcmUrl(kUrl);
  std::vector<std::string> channels;  // one per port
  std::set<int> ports;
  for (int id = 1; ports.size() < 40; ++id)
    if (ports.insert(portForChannel(g, poseChannel(id))).second) channels.push_back(poseChannel(id));
  for (const std::string& c : channels) rx.add(c);
  ASSERT_EQ(rx.pollFds().size(), channels.size());
  const auto readable = [&](int timeout_ms) {
    pollfd p{rx.readyFd(), POLLIN, 0};
    return poll(&p, 1, timeout_ms) == 1;
  };
  EXPECT_FALSE(readable(0));
  // Published last-added first: the drain still hands them on in added order.
  const std::vector<size_t> sent{39, 20, 3};
  for (size_t i : sent) pub.publish(channels[i], makePose(static_cast<int>(i), 0));
  EXPECT_TRUE(readable(1000));
  std::vector<std::string> got;
  const int64_t give_up = monoNowNs() + kSecond;
  while (got.size() < sent.size() && monoNowNs() < give_up) {
    rx.drain([&](const std::string& c, const uint8_t*, size_t, int64_t) { got.push_back(c); });
    if (got.size() < sent.size()) usleep(1000);
  }
  EXPECT_EQ(got, (std::vector<std::string>{channels[3], channels[20], channels[39]}));
  EXPECT_FALSE(readable(0)) << "nothing left once drained";
  EXPECT_EQ(rx.drain([](const std::string&, const uint8_t*, size_t, int64_t) {}), 0);
}

TEST(DirectReceive, HandleUntilAnySleepsThroughOtherChannelsButHandlesThem) {
  Bus pub(kUrl);
  Bus sub(kUrl, ReceivePath::kDirect);
  int ticks = 0, poses = 0;
  sub.subscribe<swarmmsg::sim_tick_t>(kTickChannel, [&](const swarmmsg::sim_tick_t&, const RxInfo&) { return ++ticks > 0; });
  sub.subscribe<swarmmsg::agent_pose_t>(poseChannel(1), [&](const swarmmsg::agent_pose_t&, const RxInfo&) {
    return ++poses > 0;
  });
  ASSERT_NE(portForChannel(parseLcmUrl(kUrl), kTickChannel), portForChannel(parseLcmUrl(kUrl), poseChannel(1)));
  pub.publish(poseChannel(1), makePose(1, 0));
  int64_t t0 = monoNowNs();
  sub.handleUntilAny(t0 + kSecond / 10, {kTickChannel}, [&] { return ticks > 0; });
  EXPECT_GE(monoNowNs() - t0, kSecond / 10);  // the pose did not end the wait...
  EXPECT_EQ(poses, 1);                          // ...but was handled by its end
  swarmmsg::sim_tick_t tick{};
  tick.dt_control_us = 10000;
  pub.publish(kTickChannel, tick);
  t0 = monoNowNs();
  sub.handleUntilAny(t0 + 5 * kSecond, {kTickChannel}, [&] { return ticks > 0; });
  EXPECT_EQ(ticks, 1);
  EXPECT_LT(monoNowNs() - t0, kSecond);
  EXPECT_THROW(sub.handleUntilAny(monoNowNs(), {"NOT_SUBSCRIBED"}), std::logic_error);
}

TEST(DirectReceive, WorksOnASingleGroupPortAndBesideRegexSubscriptions) {
  const std::string url = "udpm://239.255.76.67:7667?ttl=0";
  Bus pub(url);
  Bus sub(url, ReceivePath::kDirect);
  int poses = 0, statuses = 0;
  sub.subscribe<swarmmsg::agent_pose_t>(poseChannel(2), [&](const swarmmsg::agent_pose_t& m, const RxInfo&) {
    poses += m.agent_id == 2;
    return true;
  });
  // A regex subscription stays on LCM's path; handleUntil serves both.
  sub.subscribeRaw("SWARM_STATUS_.*", [&](const lcm::ReceiveBuffer&, const std::string&) { ++statuses; });
  for (int i = 0; i < 10; ++i) {
    pub.publish(poseChannel(2), makePose(2, i));
    pub.publish(poseChannel(5), makePose(5, i));  // same port (udpm), other channel
    const uint8_t b = 1;
    pub.publishBytes(statusChannel(4), &b, 1);
  }
  sub.handleUntil(monoNowNs() + 2 * kSecond, [&] { return poses == 10 && statuses == 10; });
  EXPECT_EQ(poses, 10);
  EXPECT_EQ(statuses, 10);
  // The other channels on the one port: the 10 poses of agent 5, the 10
  // statuses (LCM's subscription, not the direct path's) and LCM's self test.
  EXPECT_GE(sub.directCounters()->other_channels, 20);
}

}  // namespace
}  // namespace swarm::bridge
