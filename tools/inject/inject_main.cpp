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
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "bad_messages.hpp"
#include "bridge/auth.hpp"
#include "bridge/channels.hpp"
#include "bridge/load_scenario.hpp"
#include "bridge/runtime.hpp"
#include "injector_listener.hpp"
#include "log_reader.hpp"
#include "scenario/scenario.hpp"

namespace {

using swarm::inject::BadClass;
using swarm::inject::Injector;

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

struct InjectOptions {
  std::string scenario_path, lcm_url, summary_path, record_path, forge_key_file;
  std::vector<std::string> channel_sel, class_names;
  std::vector<int> ids;
  int64_t count = 1000, start_tick = 0, end_tick = -1, min_replay_age = 20;
  double rate = 0, per_tick = 0, duration_s = 0, wait_s = 30;
  uint64_t seed = 1;
  size_t max_huge = 262144;
  bool verbose = false, quiet = false;
};

void addOptions(CLI::App& app, InjectOptions& o) {
  app.add_option("--scenario", o.scenario_path, "scenario YAML (ids, roles, LCM URL, signing)")->required();
  app.add_option("--lcm-url", o.lcm_url, "LCM URL (default: the scenario's)");
  app.add_option("--channels", o.channel_sel,
                 "channel kinds (SENSE,CMD,POSE,STATUS,AFFINE,TICK,EVENT,SIM_STATUS,RUN_INFO) or exact names; "
                 "default: every channel of the scenario")
      ->delimiter(',');
  app.add_option("--ids", o.ids, "only the per-drone channels of these ids")->delimiter(',');
  std::string classes_help = "classes to draw from (default: all but forge):";
  for (BadClass c : swarm::inject::allBadClasses()) classes_help += std::string(" ") + swarm::inject::toString(c);
  app.add_option("--classes", o.class_names, classes_help)->delimiter(',');
  app.add_option("--count", o.count, "messages to send")->check(CLI::NonNegativeNumber);
  app.add_option("--rate", o.rate, "messages per second of wall time (0: as fast as possible)");
  app.add_option("--per-tick", o.per_tick, "messages per simulator tick (paces the injection with the flight)");
  app.add_option("--duration", o.duration_s, "stop after this many seconds of wall time (0: no limit)");
  app.add_option("--start-tick", o.start_tick, "wait until the simulator reaches this tick");
  app.add_option("--end-tick", o.end_tick, "stop when the simulator reaches this tick");
  app.add_option("--wait", o.wait_s, "give up when no simulator tick arrives within this many seconds");
  app.add_option("--seed", o.seed, "random seed");
  app.add_option("--min-replay-age", o.min_replay_age, "replays are at least this many ticks old");
  app.add_option("--max-huge-bytes", o.max_huge, "largest packet of the huge class");
  app.add_option("--forge-key-file", o.forge_key_file, "key that signs forged envelopes (default: a random one)");
  app.add_option("--summary", o.summary_path, "write what was sent as JSON");
  app.add_option("--record", o.record_path, "write every message sent to this LCM log");
  app.add_flag("--verbose", o.verbose, "print every message");
  app.add_flag("--quiet", o.quiet, "print only the totals");
}

std::vector<BadClass> chosenClasses(const std::vector<std::string>& names) {
  std::vector<BadClass> classes;
  for (const std::string& n : names) {
    const auto c = swarm::inject::parseBadClass(n);
    if (!c) throw CLI::ValidationError("--classes", "unknown class '" + n + "'");
    classes.push_back(*c);
  }
  return classes.empty() ? swarm::inject::defaultBadClasses() : classes;
}

swarm::inject::SwarmLayout layoutOf(const swarm::scenario::ScenarioSpec& spec) {
  swarm::inject::SwarmLayout layout;
  layout.num_agents = spec.numAgents();
  layout.physical_ids = spec.physicalIds();
  layout.affine_source_ids.push_back(spec.roles.pilot_id);
  for (int s : spec.roles.successor_ids) layout.affine_source_ids.push_back(s);
  layout.dimension = spec.formation.dimension;
  layout.dt_control_us = static_cast<int>(std::lround(spec.timing.dt_control_s * 1e6));
  return layout;
}

// What was sent, and why the injection stopped.
struct Sent {
  std::map<std::string, std::map<std::string, int64_t>> per_channel;  // channel -> class -> count
  std::map<std::string, int64_t> per_class;
  int64_t sent = 0, publish_failed = 0, bytes = 0;
  int64_t first_tick = -1, last_tick = -1;
  double wall_s = 0;
  std::string stop_reason = "count reached";
};
// The summary's keys are Sent's field names.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Sent, sent, bytes, publish_failed, first_tick, last_tick, wall_s, stop_reason,
                                   per_class, per_channel)

// Publishes until the count, the end tick or the duration is reached, the
// run ends or a signal asks to stop; paced by simulator ticks, by wall time,
// or not at all.
Sent inject(const InjectOptions& o, lcm::LCM& lcm, Injector& inj, swarm::inject::BadMessageFactory& factory,
            const std::vector<BadClass>& classes, swarm::logio::LogWriter* record) {
  const std::vector<std::string>& targets = inj.targets();
  auto handlePending = [&] {
    while (lcm.handleTimeout(0) > 0) {
    }
  };
  Sent out;
  out.first_tick = inj.nowTick();
  const int64_t t0 = swarm::bridge::monoNowNs();
  int64_t last_tick_budgeted = inj.nowTick();
  double budget = o.per_tick > 0 ? o.per_tick : 0;
  std::mt19937_64& rng = factory.rng();

  while (out.sent < o.count) {
    if (swarm::bridge::stopRequested()) {
      out.stop_reason = "interrupted";
      break;
    }
    handlePending();
    if (inj.runEnded()) {
      out.stop_reason = "the run ended";
      break;
    }
    if (o.end_tick >= 0 && inj.nowTick() >= o.end_tick) {
      out.stop_reason = "end tick reached";
      break;
    }
    const double elapsed_s = (swarm::bridge::monoNowNs() - t0) * 1e-9;
    if (o.duration_s > 0 && elapsed_s >= o.duration_s) {
      out.stop_reason = "duration reached";
      break;
    }
    if (o.per_tick > 0) {
      if (inj.nowTick() > last_tick_budgeted) {
        budget += o.per_tick * static_cast<double>(inj.nowTick() - last_tick_budgeted);
        last_tick_budgeted = inj.nowTick();
      }
      if (budget < 1) {
        lcm.handleTimeout(2);
        continue;
      }
    } else if (o.rate > 0 && static_cast<double>(out.sent) >= o.rate * elapsed_s) {
      lcm.handleTimeout(1);
      continue;
    }
    const std::string& channel = targets[rng() % targets.size()];
    std::vector<BadClass> usable;
    for (BadClass c : classes)
      if (factory.applies(c, channel)) usable.push_back(c);
    if (usable.empty()) continue;
    swarm::inject::ChannelState& st = inj.state(channel);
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
      ++out.publish_failed;
      continue;
    }
    if (record) record->write(swarm::bridge::wallNowUs(), channel, msg->data(), msg->size());
    ++out.sent;
    out.bytes += static_cast<int64_t>(msg->size());
    ++out.per_channel[channel][swarm::inject::toString(cls)];
    ++out.per_class[swarm::inject::toString(cls)];
    if (o.per_tick > 0) budget -= 1;
    if (o.verbose)
      std::cout << "tick " << inj.nowTick() << " " << channel << " " << swarm::inject::toString(cls) << " "
                << msg->size() << " B: " << detail << "\n";
  }
  handlePending();
  out.wall_s = (swarm::bridge::monoNowNs() - t0) * 1e-9;
  out.last_tick = inj.nowTick();
  return out;
}

void printSent(const InjectOptions& o, const Sent& s, size_t targets) {
  if (!o.quiet) {
    std::map<std::string, int64_t> per_kind;
    for (const auto& [ch, m] : s.per_channel)
      for (const auto& [c, n] : m) per_kind[swarm::bridge::channelKind(ch)] += n;
    std::cout << "swarm-inject: per class:";
    for (const auto& [c, n] : s.per_class) std::cout << " " << c << "=" << n;
    std::cout << "\nswarm-inject: per channel kind:";
    for (const auto& [k, n] : per_kind) std::cout << " " << k << "=" << n;
    std::cout << "\n";
  }
  std::cout << "swarm-inject: sent " << s.sent << " messages (" << s.bytes << " bytes) onto " << targets
            << " channels in " << s.wall_s << " s, simulator ticks " << s.first_tick << ".." << s.last_tick
            << ", seed " << o.seed << " (" << s.stop_reason << ")";
  if (s.publish_failed) std::cout << ", " << s.publish_failed << " publish failures";
  std::cout << "\n";
}

void writeSummary(const std::string& path, const InjectOptions& o, const Sent& s) {
  nlohmann::json j = s;
  j["seed"] = o.seed;
  std::ofstream(path) << j.dump(2) << "\n";
}

int doMain(int argc, char** argv) {
  InjectOptions o;
  CLI::App app{"swarm-inject: publishes random and mutated messages onto a running swarm's channels."};
  addOptions(app, o);
  CLI11_PARSE(app, argc, argv);

  swarm::bridge::installStopHandlers();
  const swarm::scenario::ScenarioSpec spec = swarm::bridge::loadScenario(o.scenario_path);
  if (o.lcm_url.empty()) o.lcm_url = spec.lcm_url;
  const std::vector<BadClass> classes = chosenClasses(o.class_names);
  const std::vector<std::string> targets = targetChannels(spec, o.channel_sel, o.ids);
  if (targets.empty()) throw CLI::ValidationError("--channels", "selects no channel of this scenario");

  swarm::inject::FactoryOptions fo;
  fo.min_replay_age_ticks = o.min_replay_age;
  fo.max_huge_bytes = o.max_huge;
  if (!o.forge_key_file.empty()) fo.forge_key = swarm::bridge::Authenticator::readKeyFile(o.forge_key_file);
  swarm::inject::BadMessageFactory factory(o.seed, layoutOf(spec), fo);

  std::set<std::string> signed_kinds;
  if (!spec.security.auth_key_file.empty())
    signed_kinds.insert(spec.security.signed_kinds.begin(), spec.security.signed_kinds.end());

  lcm::LCM lcm(o.lcm_url);
  if (!lcm.good()) throw std::runtime_error("LCM could not start on '" + o.lcm_url + "'");
  Injector inj(lcm, targets, signed_kinds);
  std::unique_ptr<swarm::logio::LogWriter> record;
  if (!o.record_path.empty()) record = std::make_unique<swarm::logio::LogWriter>(o.record_path);

  // Wait for the flight.
  const int64_t wait_until = swarm::bridge::monoNowNs() + static_cast<int64_t>(o.wait_s * 1e9);
  while (!swarm::bridge::stopRequested() && inj.nowTick() < o.start_tick && !inj.runEnded()) {
    if (swarm::bridge::monoNowNs() > wait_until) {
      std::cerr << "swarm-inject: no simulator tick >= " << o.start_tick << " within " << o.wait_s << " s\n";
      return 3;
    }
    lcm.handleTimeout(5);
  }

  const Sent s = inject(o, lcm, inj, factory, classes, record.get());
  printSent(o, s, targets.size());
  if (!o.summary_path.empty()) writeSummary(o.summary_path, o, s);
  return s.sent == o.count || s.stop_reason == "duration reached" || s.stop_reason == "end tick reached" ? 0 : 3;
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
