// swarm-replay-agent: re-runs one agent against a recorded flight.
//
// Replays (paced_player.hpp: tick by tick, as fast as the agent answers)
// exactly what agent I received in the recorded run (its SWARM_SENSE_I, every other agent's SWARM_POSE, the
// SWARM_AFFINE parameters, the simulator's SWARM_TICK and SWARM_SIM_STATUS)
// into a fresh swarm-agent --id I (the recorded one, or a changed build:
// --agent-bin), records what it publishes with the stock lcm-logger, and
// compares its commands with the recorded ones tick by tick. In lockstep the
// agent waits for exactly the inputs it had, so an unchanged agent reproduces
// the recorded commands bit for bit; a changed controller shows how its
// commands differ on the same flight (open loop: the recorded drone does not
// react to the new commands).
//
// Run it where LCM multicast works (as root: inside tests/netns_run.sh).
#include <CLI/CLI.hpp>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "bridge/bus.hpp"
#include "bridge/channels.hpp"
#include "bridge/lcm_tools.hpp"
#include "bridge/runtime.hpp"
#include "child_process.hpp"
#include "channel_audit.hpp"
#include "log_reader.hpp"
#include "paced_player.hpp"
#include "scenario/scenario.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "guarded_main.hpp"

namespace fs = std::filesystem;

namespace {

// A child's exit code, or -1 when it had to be killed after timeout_s.
int waitFor(pid_t pid, double timeout_s) {
  if (const auto e = swarm::process::waitFor(pid, timeout_s)) return e->shellCode();
  swarm::process::stop(pid, SIGKILL, 0.0);
  return -1;
}

std::map<int64_t, swarmmsg::command_t> commandsOf(const std::string& log, const std::string& channel) {
  std::map<int64_t, swarmmsg::command_t> out;
  swarm::logio::LogReader r(log);
  swarm::logio::LogEvent ev;
  while (r.next(ev)) {
    if (ev.channel != channel) continue;
    swarmmsg::command_t c;
    if (c.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) == static_cast<int>(ev.data.size()))
      out[c.tick] = c;  // the last command computed for a tick
  }
  return out;
}

int doMain(int argc, char** argv) {
  std::string log, scenario, formation, agent_bin, out_dir;
  int id = 0;
  double answer_timeout_s = 2.0;
  std::string url = "udpm://239.255.76.68:7668?ttl=0&recv_buf_size=4194304";
  CLI::App app{"swarm-replay-agent: replay a recorded flight into one agent process and compare its commands."};
  app.add_option("log", log, "the run's swarm.lcmlog")->required()->check(CLI::ExistingFile);
  app.add_option("--id", id, "agent to re-run")->required();
  app.add_option("--scenario", scenario, "scenario of the run")->required()->check(CLI::ExistingFile);
  app.add_option("--formation", formation, "formation file of the run (default: formation.yaml next to the log)");
  app.add_option("--agent-bin", agent_bin, "swarm-agent to run (default: the one next to this tool)");
  app.add_option("--out", out_dir, "folder for the replay's log and process logs (default: <log dir>/replay-<id>)");
  app.add_option("--answer-timeout", answer_timeout_s,
                 "[s] wait at most this long for the agent's pose of a tick before playing the next");
  app.add_option("--lcm-url", url, "LCM URL of the replay (plain udpm: every channel on one port)");
  CLI11_PARSE(app, argc, argv);
  // A signed run's envelopes carry the recording's wall clock: replayed now
  // they fall outside the agent's max_age_s window and would all be refused.
  if (!swarm::scenario::loadScenario(scenario).security.auth_key_file.empty())
    throw std::runtime_error(scenario + " signs its messages (security.auth_key_file): replaying a signed run is not "
                             "supported (its envelopes are too old for the agent's replay protection)");

  const fs::path run_dir = fs::path(log).parent_path();
  if (formation.empty()) formation = (run_dir / "formation.yaml").string();
  const std::string self_dir = fs::read_symlink("/proc/self/exe").parent_path().string();
  if (agent_bin.empty()) agent_bin = self_dir + "/swarm-agent";
  if (out_dir.empty()) out_dir = (run_dir / ("replay-" + std::to_string(id))).string();
  fs::create_directories(out_dir);
  const std::string out_log = out_dir + "/replay.lcmlog";
  fs::remove(out_log);

  // What agent `id` heard: its own sense channel, everybody else's poses,
  // the affine parameters and the simulator's clock and heartbeat.
  std::set<std::string> poses;
  {
    swarm::logio::LogReader r(log);
    swarm::logio::LogEvent ev;
    while (r.next(ev))
      if (ev.channel.rfind("SWARM_POSE_", 0) == 0 && ev.channel != "SWARM_POSE_" + std::to_string(id)) poses.insert(ev.channel);
  }
  // The stock logger with the launcher's queue shim (tools/launch/lcm_queue_shim.c): the
  // replay runs as fast as the agent answers, and LCM's 30-message queue dropped bursts.
  // The logger is the one of the LCM the build links (resolved at configure
  // time: bridge/lcm_tools.hpp), never whatever lcm-logger PATH offers: the
  // shim only reaches a logger that loads that liblcm.
  const std::string shim = self_dir + "/libswarm_lcm_queue_shim.so";
  if (!fs::exists(shim)) throw std::runtime_error("no " + shim + " (build swarm_lcm_queue_shim): the logger would drop bursts");
  swarm::process::SpawnOptions logger_opt;
  logger_opt.output_path = out_dir + "/logger.log";
  logger_opt.env = {{"LD_PRELOAD", shim}};
  const pid_t logger =
      swarm::process::spawn({swarm::bridge::lcm_tools::kLogger, "-q", "--lcm-url=" + url, out_log}, logger_opt);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  swarm::process::SpawnOptions agent_opt;
  agent_opt.output_path = out_dir + "/agent.log";
  const std::string agent_report = out_dir + "/agent-published.json";
  fs::remove(agent_report);
  const pid_t agent = swarm::process::spawn({agent_bin, "--scenario", scenario, "--formation", formation, "--id",
                                             std::to_string(id), "--mode", "lockstep", "--lcm-url", url,
                                             "--publish-report", agent_report},
                                            agent_opt);
  // Replay only once the agent says it is subscribed (STATE_READY).
  {
    swarm::bridge::Bus bus(url);
    bool ready = false;
    bus.subscribe<swarmmsg::agent_status_t>(swarm::bridge::statusChannel(id),
                                            [&](const swarmmsg::agent_status_t& m, const swarm::bridge::RxInfo&) {
                                              ready |= m.state == swarmmsg::agent_status_t::STATE_READY;
                                              return true;
                                            });
    bus.handleUntil(swarm::bridge::monoNowNs() + 30'000'000'000LL, [&] { return ready; });
    if (!ready) throw std::runtime_error("the agent did not become ready (see " + out_dir + "/agent.log)");
  }
  swarm::replay::PacedReplay play;
  play.log = log;
  play.channels = poses;
  for (const std::string& ch : {"SWARM_SENSE_" + std::to_string(id), std::string("SWARM_AFFINE"),
                                std::string("SWARM_TICK"), std::string("SWARM_SIM_STATUS")})
    play.channels.insert(ch);
  play.clock_channels = {"SWARM_SENSE_" + std::to_string(id), "SWARM_TICK"};
  play.agent_id = id;
  play.lcm_url = url;
  play.answer_timeout_s = answer_timeout_s;
  const swarm::replay::PacedReplayStats ps = swarm::replay::playPaced(play, swarm::bridge::stopRequested);
  const int agent_rc = waitFor(agent, 10);
  // The logger lags behind a replay that runs as fast as the agent answers:
  // stop it once its log holds everything the agent reports having published
  // (a quiet log is no proof: a loaded machine can stall the logger longer
  // than any quiet period; it cut a replay's log at half its commands).
  const swarm::logio::ChannelAudit logged =
      swarm::logio::auditWhenRecorded(out_log, {{"agent-" + std::to_string(id), agent_report}}, 2.0, 60.0);
  if (!logged.complete()) std::cerr << "swarm-replay-agent: the replay's log: " << logged.summary() << "\n";
  kill(logger, SIGINT);
  waitFor(logger, 10);
  std::cout << "replayed " << log << " into agent " << id << " (" << agent_bin << "): " << ps.published
            << " messages, " << ps.clock_ticks << " ticks, " << ps.answer_timeouts
            << " ticks the agent did not answer in time; agent exit " << agent_rc << "; its output: " << out_log
            << "\n";

  const std::string ch = "SWARM_CMD_" + std::to_string(id);
  const auto recorded = commandsOf(log, ch), replayed = commandsOf(out_log, ch);
  if (recorded.empty()) {
    std::cout << "agent " << id << " sent no commands in the recording (a virtual leader?); compare its poses in "
              << out_log << "\n";
    return 0;
  }
  std::string missing;
  for (const auto& kv : recorded)
    if (!replayed.count(kv.first) && missing.size() < 80) missing += " " + std::to_string(kv.first);
  if (!missing.empty()) std::cout << "ticks without a replayed command:" << missing << "\n";
  int64_t same = 0, compared = 0;
  double max_thrust = 0, max_angle = 0;
  for (const auto& [tick, r] : recorded) {
    auto it = replayed.find(tick);
    if (it == replayed.end()) continue;
    ++compared;
    const swarmmsg::command_t& p = it->second;
    std::vector<uint8_t> a(static_cast<size_t>(r.getEncodedSize())), b(static_cast<size_t>(p.getEncodedSize()));
    r.encode(a.data(), 0, static_cast<int>(a.size()));
    p.encode(b.data(), 0, static_cast<int>(b.size()));
    same += a == b;
    max_thrust = std::max(max_thrust, std::abs(r.thrust_N - p.thrust_N));
    double dot = 0;
    for (int i = 0; i < 4; ++i) dot += r.q_sp_WB[i] * p.q_sp_WB[i];
    max_angle = std::max(max_angle, 2.0 * std::acos(std::min(1.0, std::abs(dot))) * 180.0 / M_PI);
  }
  std::cout << "commands: recorded " << recorded.size() << ", replayed " << replayed.size() << ", compared " << compared
            << ", identical " << same << "; max |thrust difference| " << max_thrust << " N, max attitude difference "
            << max_angle << " deg\n";
  return compared > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return swarm::process::guardedMain("swarm-replay-agent", 2, doMain, argc, argv); }
