// swarm-inject: publishes bad messages onto a running swarm's channels, to
// show that every process refuses and counts them and that the flight goes on.
//
// It listens to the channels it targets (to capture real messages to mutate
// and replay, and SWARM_TICK to know the simulator's tick), then publishes a
// chosen number of messages, each of a class drawn at random from the enabled
// ones (bad_messages.hpp: garbage bodies with valid fingerprints, random
// bytes, other types, truncated and padded messages, huge counts and packets,
// NaN/inf numbers, wrong ids, out-of-range commands, replays, envelopes signed
// with a foreign key, and, only when asked, plausible forgeries), onto a
// channel drawn at random from the targets. Seeded: the same seed and the same
// captured traffic give the same messages.
//
// Reads:  the target channels and SWARM_TICK. Writes: the target channels.
// Prints what it sent (per class and channel kind); --summary writes it as
// JSON, --record writes every message sent as an LCM log.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <unordered_set>

#include "bad_messages.hpp"
#include "bridge/auth.hpp"
#include "bridge/channels.hpp"
#include "bridge/load_scenario.hpp"
#include "bridge/message_checks.hpp"
#include "bridge/runtime.hpp"
#include "log_reader.hpp"
#include "message_fields.hpp"
#include "scenario/scenario.hpp"
#include "swarmmsg/signed_envelope_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace {

using swarm::inject::BadClass;
using swarm::inject::Captured;

constexpr size_t kHistory = 64;         // captured messages kept per channel for replays
constexpr int64_t kHistoryEveryTicks = 5;

uint64_t fingerprint(const std::string& channel, const void* data, size_t size) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a
  auto mix = [&](const uint8_t* p, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  };
  mix(reinterpret_cast<const uint8_t*>(channel.data()), channel.size());
  mix(static_cast<const uint8_t*>(data), size);
  return h;
}

struct ChannelState {
  std::optional<Captured> fresh;
  std::vector<Captured> history;
  int64_t last_history_tick = -1000;
};

class Injector {
 public:
  Injector(lcm::LCM& lcm, std::vector<std::string> targets, std::set<std::string> signed_kinds)
      : lcm_(lcm), targets_(std::move(targets)), signed_kinds_(std::move(signed_kinds)) {
    std::set<std::string> listen(targets_.begin(), targets_.end());
    listen.insert(swarm::bridge::kTickChannel);
    for (const auto& ch : listen) {
      lcm::Subscription* s = lcm_.subscribe(ch, &Injector::onMessage, this);
      if (s) s->setQueueCapacity(16384);
    }
  }

  void onMessage(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    if (sent_.count(fingerprint(channel, rb->data, rb->data_size))) return;  // our own, looped back
    const auto* data = static_cast<const uint8_t*>(rb->data);
    std::vector<uint8_t> bytes(data, data + rb->data_size);
    if (channel == swarm::bridge::kTickChannel) {
      swarmmsg::sim_tick_t t;
      if (swarm::inject::decodeExact(bytes, t) && swarm::bridge::malformedReason(t, channel) == nullptr) {
        now_tick_ = std::max(now_tick_, t.tick);
        ++ticks_seen_;
        if (!t.running) run_ended_ = true;
      }
    }
    Captured c;
    c.bytes = bytes;
    c.payload = bytes;
    c.seen_at_tick = now_tick_;
    if (signed_kinds_.count(swarm::bridge::channelKind(channel))) {
      swarmmsg::signed_envelope_t env;
      if (!swarm::inject::decodeExact(bytes, env)) return;
      c.payload = env.payload;
    }
    ChannelState& st = channels_[channel];
    if (now_tick_ - st.last_history_tick >= kHistoryEveryTicks) {
      st.history.push_back(c);
      if (st.history.size() > kHistory) st.history.erase(st.history.begin());
      st.last_history_tick = now_tick_;
    }
    st.fresh = std::move(c);
  }

  void noteSent(const std::string& channel, const std::vector<uint8_t>& bytes) {
    sent_.insert(fingerprint(channel, bytes.data(), bytes.size()));
  }

  ChannelState& state(const std::string& channel) { return channels_[channel]; }
  int64_t nowTick() const { return now_tick_; }
  int64_t ticksSeen() const { return ticks_seen_; }
  bool runEnded() const { return run_ended_; }
  const std::vector<std::string>& targets() const { return targets_; }

 private:
  lcm::LCM& lcm_;
  std::vector<std::string> targets_;
  std::set<std::string> signed_kinds_;
  std::map<std::string, ChannelState> channels_;
  std::unordered_set<uint64_t> sent_;
  int64_t now_tick_ = -1, ticks_seen_ = 0;
  bool run_ended_ = false;
};

// Every channel of the scenario, or those of the listed kinds (or exact
// names), restricted to `ids` for per-drone channels when given.
std::vector<std::string> targetChannels(const swarm::scenario::ScenarioSpec& spec, const std::vector<std::string>& sel,
                                        const std::vector<int>& ids) {
  namespace b = swarm::bridge;
  std::vector<std::string> all;
  for (int id : spec.allIds()) {
    if (!ids.empty() && std::find(ids.begin(), ids.end(), id) == ids.end()) continue;
    if (spec.isPhysical(id)) all.push_back(b::senseChannel(id));
    if (spec.isPhysical(id)) all.push_back(b::commandChannel(id));
    all.push_back(b::poseChannel(id));
    all.push_back(b::statusChannel(id));
  }
  for (const std::string& ch : {b::kAffineChannel, b::kTickChannel, b::kEventChannel, b::kSimStatusChannel,
                                b::kRunInfoChannel})
    all.push_back(ch);
  if (sel.empty()) return all;
  std::vector<std::string> out;
  for (const std::string& ch : all)
    for (const std::string& s : sel)
      if (s == ch || s == b::channelKind(ch)) {
        out.push_back(ch);
        break;
      }
  for (const std::string& s : sel)  // exact names outside the scenario's set
    if (s.rfind("SWARM_", 0) == 0 && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  return out;
}

int doMain(int argc, char** argv) {
  std::string scenario_path, lcm_url, summary_path, record_path, forge_key_file;
  std::vector<std::string> channel_sel, class_names;
  std::vector<int> ids;
  int64_t count = 1000, start_tick = 0, end_tick = -1, min_replay_age = 20;
  double rate = 0, per_tick = 0, duration_s = 0, wait_s = 30;
  uint64_t seed = 1;
  size_t max_huge = 262144;
  bool verbose = false, quiet = false;

  CLI::App app{"swarm-inject: publishes random and mutated messages onto a running swarm's channels."};
  app.add_option("--scenario", scenario_path, "scenario YAML (ids, roles, LCM URL, signing)")->required();
  app.add_option("--lcm-url", lcm_url, "LCM URL (default: the scenario's)");
  app.add_option("--channels", channel_sel,
                 "channel kinds (SENSE,CMD,POSE,STATUS,AFFINE,TICK,EVENT,SIM_STATUS,RUN_INFO) or exact names; "
                 "default: every channel of the scenario")
      ->delimiter(',');
  app.add_option("--ids", ids, "only the per-drone channels of these ids")->delimiter(',');
  std::string classes_help = "classes to draw from (default: all but forge):";
  for (BadClass c : swarm::inject::allBadClasses()) classes_help += std::string(" ") + swarm::inject::toString(c);
  app.add_option("--classes", class_names, classes_help)->delimiter(',');
  app.add_option("--count", count, "messages to send")->check(CLI::NonNegativeNumber);
  app.add_option("--rate", rate, "messages per second of wall time (0: as fast as possible)");
  app.add_option("--per-tick", per_tick, "messages per simulator tick (paces the injection with the flight)");
  app.add_option("--duration", duration_s, "stop after this many seconds of wall time (0: no limit)");
  app.add_option("--start-tick", start_tick, "wait until the simulator reaches this tick");
  app.add_option("--end-tick", end_tick, "stop when the simulator reaches this tick");
  app.add_option("--wait", wait_s, "give up when no simulator tick arrives within this many seconds");
  app.add_option("--seed", seed, "random seed");
  app.add_option("--min-replay-age", min_replay_age, "replays are at least this many ticks old");
  app.add_option("--max-huge-bytes", max_huge, "largest packet of the huge class");
  app.add_option("--forge-key-file", forge_key_file, "key that signs forged envelopes (default: a random one)");
  app.add_option("--summary", summary_path, "write what was sent as JSON");
  app.add_option("--record", record_path, "write every message sent to this LCM log");
  app.add_flag("--verbose", verbose, "print every message");
  app.add_flag("--quiet", quiet, "print only the totals");
  CLI11_PARSE(app, argc, argv);

  swarm::bridge::installStopHandlers();
  const swarm::scenario::ScenarioSpec spec = swarm::bridge::loadScenario(scenario_path);
  if (lcm_url.empty()) lcm_url = spec.lcm_url;
  std::vector<BadClass> classes;
  for (const std::string& n : class_names) {
    const auto c = swarm::inject::parseBadClass(n);
    if (!c) throw CLI::ValidationError("--classes", "unknown class '" + n + "'");
    classes.push_back(*c);
  }
  if (classes.empty()) classes = swarm::inject::defaultBadClasses();
  const std::vector<std::string> targets = targetChannels(spec, channel_sel, ids);
  if (targets.empty()) throw CLI::ValidationError("--channels", "selects no channel of this scenario");

  swarm::inject::SwarmLayout layout;
  layout.num_agents = spec.numAgents();
  layout.physical_ids = spec.physicalIds();
  layout.affine_source_ids.push_back(spec.roles.pilot_id);
  for (int s : spec.roles.successor_ids) layout.affine_source_ids.push_back(s);
  layout.dimension = spec.formation.dimension;
  layout.dt_control_us = static_cast<int>(std::lround(spec.timing.dt_control_s * 1e6));
  swarm::inject::FactoryOptions fo;
  fo.min_replay_age_ticks = min_replay_age;
  fo.max_huge_bytes = max_huge;
  if (!forge_key_file.empty()) fo.forge_key = swarm::bridge::Authenticator::readKeyFile(forge_key_file);
  swarm::inject::BadMessageFactory factory(seed, layout, fo);

  std::set<std::string> signed_kinds;
  if (!spec.security.auth_key_file.empty())
    signed_kinds.insert(spec.security.signed_kinds.begin(), spec.security.signed_kinds.end());

  lcm::LCM lcm(lcm_url);
  if (!lcm.good()) throw std::runtime_error("LCM could not start on '" + lcm_url + "'");
  Injector inj(lcm, targets, signed_kinds);
  std::unique_ptr<swarm::logio::LogWriter> record;
  if (!record_path.empty()) record = std::make_unique<swarm::logio::LogWriter>(record_path);

  auto handlePending = [&] {
    while (lcm.handleTimeout(0) > 0) {
    }
  };
  // Wait for the flight.
  const int64_t wait_until = swarm::bridge::monoNowNs() + static_cast<int64_t>(wait_s * 1e9);
  while (!swarm::bridge::stopRequested() && inj.nowTick() < start_tick && !inj.runEnded()) {
    if (swarm::bridge::monoNowNs() > wait_until) {
      std::cerr << "swarm-inject: no simulator tick >= " << start_tick << " within " << wait_s << " s\n";
      return 3;
    }
    lcm.handleTimeout(5);
  }

  std::map<std::string, std::map<std::string, int64_t>> per_channel;  // channel -> class -> count
  std::map<std::string, int64_t> per_class;
  int64_t sent = 0, publish_failed = 0, bytes = 0;
  const int64_t first_tick = inj.nowTick();
  const int64_t t0 = swarm::bridge::monoNowNs();
  int64_t last_tick_budgeted = inj.nowTick();
  double budget = per_tick > 0 ? per_tick : 0;
  std::string stop_reason = "count reached";
  std::mt19937_64& rng = factory.rng();

  while (sent < count) {
    if (swarm::bridge::stopRequested()) {
      stop_reason = "interrupted";
      break;
    }
    handlePending();
    if (inj.runEnded()) {
      stop_reason = "the run ended";
      break;
    }
    if (end_tick >= 0 && inj.nowTick() >= end_tick) {
      stop_reason = "end tick reached";
      break;
    }
    const double elapsed_s = (swarm::bridge::monoNowNs() - t0) * 1e-9;
    if (duration_s > 0 && elapsed_s >= duration_s) {
      stop_reason = "duration reached";
      break;
    }
    // Pacing: by simulator ticks, by wall time, or none.
    if (per_tick > 0) {
      if (inj.nowTick() > last_tick_budgeted) {
        budget += per_tick * static_cast<double>(inj.nowTick() - last_tick_budgeted);
        last_tick_budgeted = inj.nowTick();
      }
      if (budget < 1) {
        lcm.handleTimeout(2);
        continue;
      }
    } else if (rate > 0 && static_cast<double>(sent) >= rate * elapsed_s) {
      lcm.handleTimeout(1);
      continue;
    }
    const std::string& channel = targets[rng() % targets.size()];
    std::vector<BadClass> usable;
    for (BadClass c : classes)
      if (factory.applies(c, channel)) usable.push_back(c);
    if (usable.empty()) continue;
    ChannelState& st = inj.state(channel);
    std::optional<std::vector<uint8_t>> msg;
    BadClass cls = usable.front();
    std::string detail;
    for (int attempt = 0; attempt < 8 && !msg; ++attempt) {  // a replay may have nothing old enough yet
      cls = usable[rng() % usable.size()];
      msg = factory.make(cls, channel, st.fresh ? &*st.fresh : nullptr, st.history, inj.nowTick(),
                         swarm::bridge::wallNowUs(), &detail);
    }
    if (!msg) continue;
    inj.noteSent(channel, *msg);
    if (lcm.publish(channel, msg->data(), static_cast<unsigned>(msg->size())) != 0) {
      ++publish_failed;
      continue;
    }
    if (record) record->write(swarm::bridge::wallNowUs(), channel, msg->data(), msg->size());
    ++sent;
    bytes += static_cast<int64_t>(msg->size());
    ++per_channel[channel][swarm::inject::toString(cls)];
    ++per_class[swarm::inject::toString(cls)];
    if (per_tick > 0) budget -= 1;
    if (verbose)
      std::cout << "tick " << inj.nowTick() << " " << channel << " " << swarm::inject::toString(cls) << " "
                << msg->size() << " B: " << detail << "\n";
  }
  handlePending();
  const double wall_s = (swarm::bridge::monoNowNs() - t0) * 1e-9;

  if (!quiet) {
    std::map<std::string, int64_t> per_kind;
    for (const auto& [ch, m] : per_channel)
      for (const auto& [c, n] : m) per_kind[swarm::bridge::channelKind(ch)] += n;
    std::cout << "swarm-inject: per class:";
    for (const auto& [c, n] : per_class) std::cout << " " << c << "=" << n;
    std::cout << "\nswarm-inject: per channel kind:";
    for (const auto& [k, n] : per_kind) std::cout << " " << k << "=" << n;
    std::cout << "\n";
  }
  std::cout << "swarm-inject: sent " << sent << " messages (" << bytes << " bytes) onto " << targets.size()
            << " channels in " << wall_s << " s, simulator ticks " << first_tick << ".." << inj.nowTick() << ", seed "
            << seed << " (" << stop_reason << ")";
  if (publish_failed) std::cout << ", " << publish_failed << " publish failures";
  std::cout << "\n";

  if (!summary_path.empty()) {
    nlohmann::json j;
    j["sent"] = sent;
    j["bytes"] = bytes;
    j["publish_failed"] = publish_failed;
    j["seed"] = seed;
    j["first_tick"] = first_tick;
    j["last_tick"] = inj.nowTick();
    j["wall_s"] = wall_s;
    j["stop_reason"] = stop_reason;
    j["per_class"] = per_class;
    j["per_channel"] = per_channel;
    std::ofstream(summary_path) << j.dump(2) << "\n";
  }
  return sent == count || stop_reason == "duration reached" || stop_reason == "end tick reached" ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return doMain(argc, argv);
  } catch (const CLI::Error& e) {
    std::cerr << "swarm-inject: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "swarm-inject: " << e.what() << "\n";
    return 2;
  }
}
