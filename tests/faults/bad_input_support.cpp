#include "bad_input_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "autonomy/brain.hpp"
#include "bridge/channels.hpp"
#include "dynamics/airframe.hpp"
#include "formation/stress.hpp"
#include "log_reader.hpp"
#include "run_helpers.hpp"
#include "swarmmsg/signed_envelope_t.hpp"

namespace swarm::badinput {
namespace {

std::string key(const std::string& channel, const std::vector<uint8_t>& data) {
  std::string k = channel;
  k.push_back('\0');
  k.append(data.begin(), data.end());
  return k;
}

bool unwrapEnvelope(std::vector<uint8_t>& data) {
  if (data.size() < 8) return false;
  int64_t h = 0;
  for (int i = 0; i < 8; ++i) h = static_cast<int64_t>((static_cast<uint64_t>(h) << 8) | data[static_cast<size_t>(i)]);
  if (h != swarmmsg::signed_envelope_t::getHash()) return false;
  swarmmsg::signed_envelope_t env;
  if (env.decode(data.data(), 0, static_cast<int>(data.size())) != static_cast<int>(data.size())) return false;
  data = env.payload;
  return true;
}

}  // namespace

int runTool(const std::string& binary, const std::vector<std::string>& args, const std::string& log_path,
            double timeout_s) {
  return systest::waitChild(systest::startBinary(binary, args, log_path), timeout_s);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

InjectRun flyWithInjection(const std::vector<std::string>& launch_args, const std::vector<std::string>& inject_args,
                           const std::string& dir, int* launch_exit, double timeout_s) {
  InjectRun r;
  r.record = dir + ".injected.lcmlog";
  const std::string summary = dir + ".inject.json", inject_log = dir + ".inject.txt";
  std::vector<std::string> la = launch_args;
  la.push_back("--no-report");
  const pid_t launch = systest::startLaunch(la, dir, dir + ".launch.txt");
  std::vector<std::string> ia = inject_args;
  for (const std::string& a : {std::string("--summary"), summary, std::string("--record"), r.record}) ia.push_back(a);
  r.exit_code = runTool("swarm-inject", ia, inject_log, timeout_s);
  *launch_exit = systest::waitChild(launch, timeout_s);
  r.output = readText(inject_log);
  try {
    r.summary = systest::readJson(summary);
  } catch (const std::exception&) {
    r.summary = nlohmann::json::object();
  }
  return r;
}

int64_t withoutInjected(const std::string& run_log, const std::string& injected_log, const std::string& out_log) {
  std::map<std::string, int64_t> injected, seen;
  {
    logio::LogReader in(injected_log);
    logio::LogEvent ev;
    while (in.next(ev)) ++injected[key(ev.channel, ev.data)];
  }
  {
    logio::LogReader in(run_log);
    logio::LogEvent ev;
    while (in.next(ev)) ++seen[key(ev.channel, ev.data)];
  }
  // Keep the first (seen - injected) occurrences of each message.
  std::map<std::string, int64_t> keep;
  for (const auto& [k, n] : seen) {
    auto it = injected.find(k);
    keep[k] = it == injected.end() ? n : std::max<int64_t>(0, n - it->second);
  }
  logio::LogReader in(run_log);
  logio::LogWriter out(out_log);
  logio::LogEvent ev;
  int64_t removed = 0;
  while (in.next(ev)) {
    int64_t& left = keep[key(ev.channel, ev.data)];
    if (left > 0) {
      --left;
      out.write(ev.log_utime, ev.channel, ev.data.data(), ev.data.size());
    } else {
      ++removed;
    }
  }
  return removed;
}

nlohmann::json report(const std::string& log, const std::string& dir) {
  // Metrics only (the tests read nothing else): with plots, the report of the
  // 200 s soak flight did not finish within 120 s on a loaded machine.
  const int rc = runTool("swarm-report", {log, "--out", dir, "--no-plots"}, dir + ".report.txt", 120);
  if (rc != 0) throw std::runtime_error("swarm-report failed (" + std::to_string(rc) + "): " + readText(dir + ".report.txt"));
  return systest::readJson(dir + "/metrics.json");
}

FinalCounters finalCounters(const std::string& log) {
  FinalCounters out;
  logio::LogReader in(log);
  logio::LogEvent ev;
  while (in.next(ev)) {
    const std::string kind = bridge::channelKind(ev.channel);
    if (kind == "STATUS") {
      swarmmsg::agent_status_t s;
      if (s.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) == static_cast<int>(ev.data.size()) &&
          bridge::channelId(ev.channel) == s.agent_id)
        out.agents[s.agent_id] = s;
    } else if (kind == "SIM_STATUS") {
      swarmmsg::sim_status_t s;
      if (s.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) == static_cast<int>(ev.data.size())) {
        out.sim = s;
        out.sim_seen = true;
      }
    }
  }
  return out;
}

std::map<std::string, std::set<std::string>> subscriptions(const scenario::ScenarioSpec& spec) {
  std::map<std::string, std::set<std::string>> subs;
  auto& sim = subs["sim"];
  for (int id : spec.physicalIds()) sim.insert(bridge::commandChannel(id));
  for (int id : spec.allIds()) sim.insert(bridge::statusChannel(id));
  // Lockstep: the simulator's barrier also waits for the virtual leaders' poses (sim_node.cpp).
  if (spec.lockstep)
    for (int id : spec.allIds())
      if (!spec.isPhysical(id)) sim.insert(bridge::poseChannel(id));
  const formation::StressDesign stress = formation::designStress(spec.formation);
  const dynamics::Airframe airframe = dynamics::loadAirframeFile(spec.airframe_path);
  for (int id : spec.allIds()) {
    const autonomy::AgentBrain brain(spec, stress, airframe, id);
    auto& a = subs["agent-" + std::to_string(id)];
    if (brain.physical()) a.insert(bridge::senseChannel(id));
    for (const std::string& ch : {bridge::kTickChannel, bridge::kSimStatusChannel, bridge::kAffineChannel}) a.insert(ch);
    for (int j : brain.neighbourIds()) a.insert(bridge::poseChannel(j));
  }
  return subs;
}

std::map<std::string, int64_t> expectedRejections(const std::map<std::string, std::set<std::string>>& subs,
                                                  const nlohmann::json& summary, int pilot_id,
                                                  const std::set<std::string>& signed_kinds) {
  std::map<std::string, int64_t> out;
  const std::string pilot = "agent-" + std::to_string(pilot_id);
  for (const auto& [process, channels] : subs) {
    int64_t n = 0;
    for (const std::string& ch : channels) {
      if (!summary.contains("per_channel") || !summary["per_channel"].contains(ch)) continue;
      const std::string kind = bridge::channelKind(ch);
      const bool is_signed = signed_kinds.count(kind) > 0;
      for (const auto& [cls, count] : summary["per_channel"][ch].items()) {
        if (!is_signed && cls == "replay" && (kind == "STATUS" || kind == "SIM_STATUS")) continue;  // accepted: harmless
        if (!is_signed && cls == "replay" && kind == "AFFINE" && process == pilot) continue;       // its own, looped back
        n += count.get<int64_t>();
      }
    }
    out[process] = n;
  }
  return out;
}

std::map<std::string, int64_t> actualRejections(const FinalCounters& c) {
  std::map<std::string, int64_t> out;
  for (const auto& [id, s] : c.agents) out["agent-" + std::to_string(id)] = s.msgs_rejected;
  if (c.sim_seen) out["sim"] = c.sim.msgs_rejected + c.sim.commands_rejected;
  return out;
}

std::map<std::string, std::vector<std::vector<uint8_t>>> payloadsByChannel(const std::string& log,
                                                                           const std::vector<std::string>& kinds) {
  std::map<std::string, std::vector<std::vector<uint8_t>>> out;
  logio::LogReader in(log);
  logio::LogEvent ev;
  while (in.next(ev)) {
    const std::string kind = bridge::channelKind(ev.channel);
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) continue;
    unwrapEnvelope(ev.data);
    out[ev.channel].push_back(ev.data);
  }
  return out;
}

std::string firstDifference(const std::map<std::string, std::vector<std::vector<uint8_t>>>& a,
                            const std::map<std::string, std::vector<std::vector<uint8_t>>>& b) {
  for (const auto& [ch, pa] : a) {
    auto it = b.find(ch);
    if (it == b.end()) return ch + " missing from the second run";
    const auto& pb = it->second;
    for (size_t i = 0; i < std::min(pa.size(), pb.size()); ++i)
      if (pa[i] != pb[i]) return ch + " message " + std::to_string(i);
    if (pa.size() != pb.size())
      return ch + ": " + std::to_string(pa.size()) + " vs " + std::to_string(pb.size()) + " messages";
  }
  for (const auto& [ch, pb] : b)
    if (!a.count(ch)) return ch + " missing from the first run";
  return "";
}

std::string firstDifferenceInCommonPrefix(const std::map<std::string, std::vector<std::vector<uint8_t>>>& a,
                                          const std::map<std::string, std::vector<std::vector<uint8_t>>>& b,
                                          size_t* shortest) {
  *shortest = SIZE_MAX;
  for (const auto& [ch, pa] : a) {
    auto it = b.find(ch);
    if (it == b.end()) return ch + " missing from the second run";
    const size_t n = std::min(pa.size(), it->second.size());
    *shortest = std::min(*shortest, n);
    for (size_t i = 0; i < n; ++i)
      if (pa[i] != it->second[i]) return ch + " message " + std::to_string(i);
  }
  for (const auto& [ch, pb] : b)
    if (!a.count(ch)) return ch + " missing from the first run";
  if (a.empty()) *shortest = 0;
  return "";
}

std::string describeCounts(const std::map<std::string, int64_t>& m) {
  std::string s;
  for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k + ": " + std::to_string(v);
  return s;
}

}  // namespace swarm::badinput
