// Bad input without a network: every class of swarm-inject's messages on
// every channel kind goes through the Bus (strict decode, structural checks,
// signing) over LCM's in-process memq:// provider, and commands on through
// the simulator's own conversion into Fleet::submit. Every one must be
// refused and counted; plausible messages must pass.
#include <gtest/gtest.h>

#include <limits>

#include "bad_messages.hpp"
#include "bridge/bus.hpp"
#include "bridge/channels.hpp"
#include "bridge/message_checks.hpp"
#include "bridge/payload_guard.hpp"
#include "bridge/runtime.hpp"
#include "dynamics/airframe.hpp"
#include "message_fields.hpp"
#include "bridge/conversions.hpp"
#include "simulation/fleet.hpp"

namespace swarm::inject {
namespace {

const std::vector<int> kPhysical = {1, 4, 5, 6, 7};

SwarmLayout layout() {
  SwarmLayout l;
  l.num_agents = 7;
  l.physical_ids = kPhysical;
  l.affine_source_ids = {1, 2};
  l.dimension = 2;
  l.dt_control_us = 10000;
  return l;
}

std::vector<std::string> channels() {
  std::vector<std::string> out = {bridge::kAffineChannel, bridge::kTickChannel, bridge::kEventChannel,
                                  bridge::kSimStatusChannel, bridge::kRunInfoChannel};
  for (int id = 1; id <= 7; ++id) {
    out.push_back(bridge::poseChannel(id));
    out.push_back(bridge::statusChannel(id));
  }
  for (int id : kPhysical) {
    out.push_back(bridge::senseChannel(id));
    out.push_back(bridge::commandChannel(id));
  }
  return out;
}

// The simulator's fleet, as swarm-sim builds it for the paper's five drones.
simulation::Fleet makeFleet() {
  std::vector<std::pair<int, Eigen::Vector3d>> starts;
  for (int id : kPhysical) starts.emplace_back(id, Eigen::Vector3d(2.0 * id, 0, 2));
  return simulation::Fleet(simulation::FleetConfig{}, dynamics::loadAirframeFile(SWARM_AIRFRAME),
                           starts, nullptr, world::SensorSpec{});
}

// Subscribes `bus` to `channel` with its type; the handler judges commands as
// swarm-sim does (id against the channel, then Fleet::submit), affine
// parameters by their source as the agents do (the pilot 1 and its successor
// 2), and accepts the rest.
int subscribeLikeTheSwarm(bridge::Bus& bus, const std::string& channel, simulation::Fleet& fleet, int64_t now_tick,
                          int* handled) {
  withKindType(bridge::channelKind(channel), [&](auto proto) {
    using Msg = decltype(proto);
    bus.subscribe<Msg>(channel, [&fleet, handled, now_tick](const Msg& m, const bridge::RxInfo& rx) {
      ++*handled;
      if constexpr (std::is_same_v<Msg, swarmmsg::command_t>) {
        if (bridge::channelId(rx.channel) != m.drone_id) return false;
        return fleet.submit(m.drone_id, bridge::fromCommandMsg(m), now_tick, now_tick * 0.01).accepted;
      } else if constexpr (std::is_same_v<Msg, swarmmsg::affine_t>) {
        return m.source_id == 1 || m.source_id == 2;
      }
      return true;
    });
  });
  return 0;
}

TEST(BadInputChecks, PlausibleMessagesPassEveryCheck) {
  BadMessageFactory f(1, layout());
  for (const std::string& ch : channels()) {
    const std::vector<uint8_t> b = f.plausible(ch, 100);
    EXPECT_TRUE(bridge::payloadCountsFit(ch, b.data(), b.size())) << ch;
    withKindType(bridge::channelKind(ch), [&](auto m) {
      ASSERT_TRUE(decodeExact(b, m)) << ch;
      const char* why = bridge::malformedReason(m, ch);
      EXPECT_EQ(why, nullptr) << ch << ": " << why;
    });
  }
}

TEST(BadInputChecks, EveryClassOnEveryChannelIsRefusedAndCounted) {
  // Captured-like templates (plausible messages of tick 100) and a history old
  // enough for replays, on a fleet at tick 100 that has accepted tick 100's commands.
  const int64_t now = 100;
  BadMessageFactory f(20240917, layout());
  simulation::Fleet fleet = makeFleet();
  int64_t total = 0;
  for (const std::string& ch : channels()) {
    bridge::Bus bus("memq://");
    int handled = 0;
    subscribeLikeTheSwarm(bus, ch, fleet, now, &handled);
    Captured fresh;
    fresh.payload = fresh.bytes = f.plausible(ch, now);
    fresh.seen_at_tick = now;
    std::vector<Captured> history;
    for (int64_t k = 10; k < now; k += 10) {
      Captured old;
      old.payload = old.bytes = f.plausible(ch, k);
      old.seen_at_tick = k;
      history.push_back(old);
    }
    if (bridge::channelKind(ch) == "CMD") {  // the fleet has the newest command, so a replay is old
      swarmmsg::command_t cmd;
      ASSERT_TRUE(decodeExact(fresh.payload, cmd));
      ASSERT_TRUE(fleet.submit(cmd.drone_id, bridge::fromCommandMsg(cmd), now, now * 0.01).accepted) << ch;
    }
    int64_t sent = 0;
    for (BadClass c : defaultBadClasses()) {
      if (!f.applies(c, ch)) continue;
      for (int i = 0; i < 40; ++i) {
        const auto msg = f.make(c, ch, &fresh, history, now, bridge::wallNowUs());
        ASSERT_TRUE(msg.has_value()) << ch << " " << toString(c);
        ASSERT_EQ(bus.lcm().publish(ch, msg->data(), static_cast<unsigned>(msg->size())), 0);
        ++sent;
      }
    }
    bus.drain();
    const bridge::BusCounters& k = bus.counters();
    const std::string kind = bridge::channelKind(ch);
    // Replays are refused by the handlers' order checks, which these handlers
    // model for commands only; everything else is refused on sight.
    const int64_t replays = kind == "CMD" ? 0 : 40;
    EXPECT_EQ(k.rejectedTotal(), sent - replays) << ch << ": decode " << k.decode_failed << ", rejected "
                                                 << k.rejected << ", received " << k.received;
    EXPECT_EQ(k.received, replays) << ch;
    total += sent;
  }
  EXPECT_GT(total, 5000);
}

TEST(BadInputChecks, TheFactoryIsSeeded) {
  for (BadClass c : allBadClasses()) {
    BadMessageFactory a(5, layout()), b(5, layout());
    for (const std::string& ch : channels()) {
      std::vector<Captured> none;
      const auto ma = a.make(c, ch, nullptr, none, 100, 1000), mb = b.make(c, ch, nullptr, none, 100, 1000);
      ASSERT_EQ(ma.has_value(), mb.has_value());
      if (ma) {
        EXPECT_EQ(*ma, *mb) << ch << " " << toString(c);
      }
    }
  }
}

TEST(BadInputChecks, StructuralChecksNameWhatIsWrong) {
  BadMessageFactory f(1, layout());
  auto decoded = [&](const std::string& ch, auto m) {
    EXPECT_TRUE(decodeExact(f.plausible(ch, 100), m));
    return m;
  };
  auto tick = decoded(bridge::kTickChannel, swarmmsg::sim_tick_t{});
  tick.utime += 100;  // tick 100: more than half a microsecond per tick off
  EXPECT_STREQ(bridge::malformedReason(tick, bridge::kTickChannel), "utime does not match tick");
  tick = decoded(bridge::kTickChannel, swarmmsg::sim_tick_t{});
  tick.running = 2;
  EXPECT_NE(bridge::malformedReason(tick, bridge::kTickChannel), nullptr);
  tick.running = 0;
  tick.tick = std::numeric_limits<int64_t>::max();  // no overflow in the utime check
  EXPECT_NE(bridge::malformedReason(tick, bridge::kTickChannel), nullptr);

  auto sense = decoded(bridge::senseChannel(4), swarmmsg::drone_sense_t{});
  EXPECT_EQ(bridge::malformedReason(sense, bridge::senseChannel(4)), nullptr);
  EXPECT_NE(bridge::malformedReason(sense, bridge::senseChannel(5)), nullptr) << "another drone's channel";
  sense.scan.tick += 1;
  EXPECT_NE(bridge::malformedReason(sense, bridge::senseChannel(4)), nullptr);
  sense = decoded(bridge::senseChannel(4), swarmmsg::drone_sense_t{});
  sense.state.omega_B[1] = std::numeric_limits<double>::quiet_NaN();  // the agent's own checks skip omega
  EXPECT_STREQ(bridge::malformedReason(sense, bridge::senseChannel(4)), "non-finite state");
  sense = decoded(bridge::senseChannel(4), swarmmsg::drone_sense_t{});
  sense.scan.status[3] = 7;
  EXPECT_STREQ(bridge::malformedReason(sense, bridge::senseChannel(4)), "unknown beam status");

  auto pose = decoded(bridge::poseChannel(3), swarmmsg::agent_pose_t{});
  pose.flags = 16;  // the first bit no FLAG_* uses
  EXPECT_STREQ(bridge::malformedReason(pose, bridge::poseChannel(3)), "unknown flag bits");
  auto status = decoded(bridge::kSimStatusChannel, swarmmsg::sim_status_t{});
  status.drones_in_failsafe = status.physical_drones + 1;
  EXPECT_STREQ(bridge::malformedReason(status, bridge::kSimStatusChannel), "bad drone counts");
  auto affine = decoded(bridge::kAffineChannel, swarmmsg::affine_t{});
  affine.A_ddot[2][1] = std::numeric_limits<double>::infinity();
  EXPECT_STREQ(bridge::malformedReason(affine, bridge::kAffineChannel), "non-finite A");
}

TEST(BadInputChecks, DeclaredBeamCountsMustFit) {
  BadMessageFactory f(1, layout());
  const std::string ch = bridge::senseChannel(4);
  std::vector<uint8_t> b = f.plausible(ch, 100);
  ASSERT_TRUE(bridge::payloadCountsFit(ch, b.data(), b.size()));
  // num_beams sits after the hash, utime, tick, id, the fixed-size state and the scan's header.
  const size_t at = 8 + 8 + 8 + 4 + static_cast<size_t>(swarmmsg::drone_state_t{}._getEncodedSizeNoHash()) + 48;
  b[at] = 0x7f;
  b[at + 1] = 0xff;
  EXPECT_FALSE(bridge::payloadCountsFit(ch, b.data(), b.size())) << "32767 beams in a packet of " << b.size();
  b[at] = b[at + 1] = 0xff;  // -1: the decoder throws before allocating
  EXPECT_TRUE(bridge::payloadCountsFit(ch, b.data(), b.size()));
  bridge::Bus bus("memq://");
  int got = 0;
  bus.subscribe<swarmmsg::drone_sense_t>(ch, [&](const swarmmsg::drone_sense_t&, const bridge::RxInfo&) {
    ++got;
    return true;
  });
  bus.lcm().publish(ch, b.data(), static_cast<unsigned>(b.size()));
  bus.drain();
  EXPECT_EQ(got, 0);
  EXPECT_EQ(bus.counters().decode_failed, 1);
}

// fuzz_decode's finding: a string length of INT32_MIN made lcm-gen's decoder
// assign INT32_MIN - 1 (signed overflow: INT32_MAX) bytes, a 2 GB read past
// the packet. Every type with a trailing string is guarded; lengths of 0
// (no room for the '\0') and past the packet too.
TEST(BadInputChecks, ImpossibleStringLengthsAreNeverDecoded) {
  auto check = [](const std::string& ch, std::vector<uint8_t> b, size_t string_len_at, const char* type) {
    ASSERT_TRUE(bridge::payloadCountsFit(ch, b.data(), b.size())) << type;
    for (uint32_t len : {0x80000000u, 0xffffffffu, 0u, static_cast<uint32_t>(b.size())}) {
      for (int i = 0; i < 4; ++i) b[string_len_at + static_cast<size_t>(i)] = static_cast<uint8_t>(len >> (24 - 8 * i));
      EXPECT_FALSE(bridge::payloadCountsFit(ch, b.data(), b.size())) << type << " string length " << len;
    }
    bridge::Bus bus("memq://");
    int got = 0;
    bus.subscribeRaw(ch, [&](const lcm::ReceiveBuffer&, const std::string&) { ++got; });
    EXPECT_EQ(bus.lcm().publish(ch, b.data(), static_cast<unsigned>(b.size())), 0);
    bus.drain();
    EXPECT_EQ(got, 1);
  };
  // The string is the last field: its length sits 4 + strlen + 1 bytes before the end.
  swarmmsg::sim_status_t st{};
  st.realtime = "abc";
  std::vector<uint8_t> b = encode(st);
  check(bridge::kSimStatusChannel, b, b.size() - 4 - 4, "sim_status_t");
  swarmmsg::agent_status_t as{};
  as.detail = "abc";
  b = encode(as);
  check(bridge::statusChannel(3), b, b.size() - 4 - 4, "agent_status_t");
  swarmmsg::sim_event_t ev{};
  ev.detail = "abc";
  b = encode(ev);
  check(bridge::kEventChannel, b, b.size() - 4 - 4, "sim_event_t");

  // Through the Bus with the type's subscriber: counted as undecodable, no crash.
  bridge::Bus bus("memq://");
  int handled = 0;
  bus.subscribe<swarmmsg::sim_status_t>(bridge::kSimStatusChannel,
                                        [&](const swarmmsg::sim_status_t&, const bridge::RxInfo&) {
                                          ++handled;
                                          return true;
                                        });
  b = encode(st);
  const size_t at = b.size() - 4 - 4;
  b[at] = 0x80;
  b[at + 1] = b[at + 2] = b[at + 3] = 0;
  bus.lcm().publish(bridge::kSimStatusChannel, b.data(), static_cast<unsigned>(b.size()));
  bus.drain();
  EXPECT_EQ(handled, 0);
  EXPECT_EQ(bus.counters().decode_failed, 1);
}

TEST(BadInputChecks, SignedCommandChannelRefusesForgedUnsignedAndReplayed) {
  const std::vector<uint8_t> key(32, 0x5a);
  const std::string ch = bridge::commandChannel(4);
  BadMessageFactory f(9, layout());
  bridge::Bus bus("memq://");
  bus.enableAuth(std::make_shared<bridge::Authenticator>(key, 1), {"CMD"});
  simulation::Fleet fleet = makeFleet();
  int handled = 0;
  subscribeLikeTheSwarm(bus, ch, fleet, 100, &handled);

  // The agent's own command, signed: accepted.
  bridge::Authenticator agent(key, 1);
  const std::vector<uint8_t> genuine = f.plausible(ch, 100);
  const std::vector<uint8_t> envelope = agent.sign(ch, genuine.data(), genuine.size(), bridge::wallNowUs());
  bus.lcm().publish(ch, envelope.data(), static_cast<unsigned>(envelope.size()));
  bus.drain();
  ASSERT_EQ(bus.counters().received, 1);

  Captured fresh{envelope, genuine, 100};
  std::vector<Captured> history = {Captured{envelope, genuine, 60}};
  int sent = 0;
  for (BadClass c : {BadClass::kForge, BadClass::kForgedEnvelope, BadClass::kReplay, BadClass::kNonFinite,
                     BadClass::kGarbage}) {
    for (int i = 0; i < 25; ++i) {
      const auto msg = f.make(c, ch, &fresh, history, 100, bridge::wallNowUs());
      ASSERT_TRUE(msg) << toString(c);
      bus.lcm().publish(ch, msg->data(), static_cast<unsigned>(msg->size()));
      ++sent;
    }
  }
  bus.drain();
  EXPECT_EQ(bus.counters().auth_failed, sent);
  EXPECT_EQ(handled, 1) << "no forged, unsigned or replayed command reached the simulator's checks";
  EXPECT_EQ(fleet.view(fleet.indexOf(4)).mode, simulation::DroneMode::Flying);

  // Without signing the same forgery is a command like any other: the fleet takes it.
  bridge::Bus open("memq://");
  simulation::Fleet open_fleet = makeFleet();
  int open_handled = 0;
  subscribeLikeTheSwarm(open, ch, open_fleet, 100, &open_handled);
  const auto forged = f.make(BadClass::kForge, ch, &fresh, history, 100, bridge::wallNowUs());
  open.lcm().publish(ch, forged->data(), static_cast<unsigned>(forged->size()));
  open.drain();
  EXPECT_EQ(open.counters().received, 1);
  EXPECT_EQ(open_fleet.view(open_fleet.indexOf(4)).mode, simulation::DroneMode::FailsafeLand) << "a forged LAND";
}

}  // namespace
}  // namespace swarm::inject
