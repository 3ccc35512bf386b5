// swarm-launch: runs one scenario end to end.
//
// Validates the scenario (and the formation, world and airframe it names)
// and the recorder (the lcm-logger of the LCM the project was built against,
// resolved at configure time, never from PATH: recorder_check.hpp) before
// anything starts, then starts that lcm-logger (DIR/swarm.lcmlog),
// the simulator and one process per agent; waits for the simulator to end the
// run; reports and (by default) restarts an agent that dies; stops everything
// cleanly on completion, Ctrl-C or SIGTERM (no orphans: every child dies with
// the launcher, see supervisor.hpp); audits the log on every channel against
// what each process reports having published at its exit (DIR/published/
// *.json -> DIR/log_audit.json, folded into DIR/metrics.json as "log_audit");
// then writes DIR/metrics.json, CSV series and plots (swarm-report) and, with
// --render, images (swarm-render). At the end it prints the whole command's
// real-time factor (simulated seconds / wall seconds from its start until the
// report is done) beside the simulator's own, and the wall time of each phase
// (launch_timing.hpp; also DIR/launch_timing.json).
//
// Keeping the log small: --log-scans-every N (lockstep, swarm-record) writes
// the range beams of every N-th tick only; --no-plots makes no gnuplot figures.
//
// Multi-host runs: --hosts K places agent i in the network namespace
// <host-prefix>((i-1) mod K) (made beforehand, e.g. tools/netfault/netns.sh lan),
// --sim-netns puts the simulator in one; the logger stays with the launcher.
//
// --view PORT also runs swarm-view on the run's URL (http://127.0.0.1:PORT/),
// a passive subscriber outside the lockstep barrier, at lower priority; if
// it exits the run goes on (a warning), and it stops with the run.
//
// When the simulator dies the agents are given sim_lost_exit_s (+ margin) to
// notice, report STATE_SIM_LOST and exit by themselves (recorded as
// agent_sim_lost in DIR/launch_events.jsonl) before anything left is stopped.
//
// Exit codes: 0 run completed; 1 usage; 2 invalid scenario; 3 simulator died;
// 4 run ended because an agent died (scenario asked for it); 5 logger failed;
// 6 report failed; 7 the log is incomplete (a message a process published is
// missing from it; --allow-incomplete-log for runs that drop on purpose);
// 130 interrupted.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iostream>
#include <map>
#include <thread>

#include "bridge/channels.hpp"
#include "bridge/lcm_tools.hpp"
#include "agent_command.hpp"
#include "bridge/runtime.hpp"
#include "channel_audit.hpp"
#include "formation/formation_writer.hpp"
#include "launch_timing.hpp"
#include "logger_warmup.hpp"
#include "port_wait.hpp"
#include "recorder_check.hpp"
#include "run_validation.hpp"
#include "supervisor.hpp"

namespace fs = std::filesystem;
using swarm::launch::ChildSpec;
using swarm::launch::ExitInfo;
using swarm::launch::Supervisor;

namespace {

constexpr double kViewStartTimeout_s = 20.0;  // [s wall] swarm-view's start-up, a Python server

struct Options {
  std::string scenario;
  std::optional<int> agents;
  std::string mode;
  std::optional<double> duration_s;
  std::string out_dir;
  bool render = false;
  std::string render_args;
  std::optional<std::string> lcm_url;
  std::optional<std::string> auth_key_file;
  bool no_restart = false;
  std::optional<double> restart_delay_s;
  bool end_on_agent_death = false;
  bool no_report = false;
  bool no_plots = false;
  int64_t log_scans_every = 1;
  int logger_nice = 5;
  std::string recorder = swarm::bridge::lcm_tools::kLogger;
  bool recorder_given = false;      // --recorder: record with that lcm-logger, never in the barrier
  bool no_recorder_barrier = false;
  bool allow_incomplete_log = false;
  bool quiet = false;
  std::string bin_dir;
  std::vector<std::string> sim_args, agent_args;
  std::vector<std::string> agent_cmds;  // ID=COMMAND (agent_command.hpp)
  int hosts = 0;                 // > 0: agents spread over this many network namespaces
  std::string host_prefix = "host-";
  std::string sim_netns;
  std::optional<int> view_port;  // --view PORT: swarm-view on the run's URL
};

/// The network namespace agent `id` runs in ("" = the launcher's).
std::string hostOf(const Options& o, int id) {
  if (o.hosts <= 0) return "";
  return o.host_prefix + std::to_string((id - 1) % o.hosts);
}

std::string selfDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string nowStamp() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

class EventLog {
 public:
  EventLog(const std::string& path, bool quiet) : out_(path, std::ios::app), quiet_(quiet) {}
  /// Records an event; echoes it on stderr unless quiet and only "info", or `echo` is false.
  void note(const std::string& kind, const std::string& text, const nlohmann::json& extra = {}, bool echo = true) {
    nlohmann::json j = extra.is_null() ? nlohmann::json::object() : extra;
    j["wall_utime"] = swarm::bridge::wallNowUs();
    j["kind"] = kind;
    j["text"] = text;
    out_ << j.dump() << "\n";
    out_.flush();
    if (echo && (!quiet_ || kind != "info")) std::cerr << "swarm-launch: " << text << "\n";
  }

 private:
  std::ofstream out_;
  bool quiet_;
};

void writeProcesses(const std::string& path, const Supervisor& sup) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, pid] : sup.pids()) j[name] = pid;
  std::ofstream(path + ".tmp") << j.dump(2) << "\n";
  fs::rename(path + ".tmp", path);
}

int runReport(const Options& o, const std::string& bin, EventLog& ev) {
  if (o.no_report) return 0;
  const std::string log = o.out_dir + "/swarm.lcmlog";
  Supervisor sup;
  std::vector<std::string> rep_argv{bin + "/swarm-report", log, "--out", o.out_dir};
  if (o.no_plots) rep_argv.push_back("--no-plots");
  ChildSpec rep{"report", rep_argv, o.out_dir + "/logs/report.log"};
  int rc = 0;
  auto wait_child = [&](const ChildSpec& spec) -> int {
    try {
      sup.start(spec);
    } catch (const std::exception& e) {
      ev.note("error", e.what());
      return 1;
    }
    while (true) {
      for (const ExitInfo& e : sup.reap()) return e.signaled ? 128 + e.code : e.code;
      if (swarm::bridge::stopRequested()) {
        sup.stopAll(2.0);
        return 130;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  rc = wait_child(rep);
  if (rc != 0) {
    ev.note("error", "swarm-report failed (exit " + std::to_string(rc) + "), see " + o.out_dir + "/logs/report.log");
    return rc;
  }
  if (o.render) {
    std::vector<std::string> argv{bin + "/swarm-render", log, "--out", o.out_dir + "/images"};
    std::istringstream extra(o.render_args);
    for (std::string a; extra >> a;) argv.push_back(a);
    const int rr = wait_child(ChildSpec{"render", argv, o.out_dir + "/logs/render.log"});
    if (rr != 0) {
      ev.note("error", "swarm-render failed (exit " + std::to_string(rr) + "), see " + o.out_dir + "/logs/render.log");
      return rr;
    }
  }
  return 0;
}

/// Folds the log audit into metrics.json (written by swarm-report) so every
/// table made from the run sees whether its log was complete.
/// The run's metrics.json, or nothing when swarm-report left none (or a broken one).
std::optional<nlohmann::json> readMetrics(const std::string& dir) {
  std::ifstream in(dir + "/metrics.json");
  if (!in) return std::nullopt;
  nlohmann::json m;
  try {
    in >> m;
  } catch (...) {
    return std::nullopt;
  }
  return m;
}

void foldAuditIntoMetrics(const std::string& dir, const nlohmann::json& audit) {
  const std::string path = dir + "/metrics.json";
  std::optional<nlohmann::json> m = readMetrics(dir);
  if (!m) return;
  (*m)["log_audit"] = audit;
  std::ofstream(path + ".tmp") << m->dump(2) << "\n";
  fs::rename(path + ".tmp", path);
}

void printSummary(const std::string& dir) {
  const std::optional<nlohmann::json> loaded = readMetrics(dir);
  if (!loaded) return;
  const nlohmann::json& m = *loaded;
  std::cout << "run: " << dir << "\n";
  for (const char* k : {"agents", "physical_drones", "duration_s", "collisions", "min_interdrone_distance_m",
                        "min_obstacle_clearance_m", "formation_error_max_m", "formation_error_final_m",
                        "convergence_time_s", "deadline_misses", "messages_dropped"})
    if (m.contains(k)) std::cout << "  " << k << ": " << m[k].dump() << "\n";
}

int doMain(int argc, char** argv) {
  swarm::launch::LaunchTiming timing;  // starts now
  Options o;
  CLI::App app{"Runs a swarm scenario: lcm-logger, swarm-sim and one swarm-agent per agent."};
  app.add_option("scenario", o.scenario, "scenario YAML file")->required();
  app.add_option("--agents", o.agents, "number of agents (scenarios with a scale: section)");
  app.add_option("--mode", o.mode, "lockstep or realtime (default: the scenario's)")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--duration", o.duration_s, "run length [s of simulated time]");
  app.add_option("--out", o.out_dir, "run folder (default runs/<name>-<time>)");
  app.add_flag("--render", o.render, "render images after the run (swarm-render)");
  app.add_option("--render-args", o.render_args, "extra arguments for swarm-render, e.g. \"--view chase --video\"");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL for every process (default: the scenario's)");
  app.add_option("--auth-key", o.auth_key_file,
                 "sign and check poses, commands and affine parameters with this shared key file "
                 "(HMAC-SHA256, replay-protected; for runs across a LAN; default: the scenario's security.auth_key_file)");
  app.add_flag("--no-restart", o.no_restart, "do not restart an agent that dies");
  app.add_option("--restart-delay", o.restart_delay_s, "restart a dead agent after this long [s] (default: the scenario's)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_flag("--end-on-agent-death", o.end_on_agent_death, "end the run when an agent dies");
  app.add_flag("--no-report", o.no_report, "skip swarm-report after the run");
  app.add_flag("--no-plots", o.no_plots, "swarm-report without plots (metrics.json and CSV only; for sweeps)");
  app.add_option("--log-scans-every", o.log_scans_every,
                 "lockstep with swarm-record: log the range beams of every N-th tick only (states, message counts and "
                 "the flight unchanged); the scans are ~57% of a log")
      ->check(CLI::PositiveNumber);
  app.add_option("--logger-nice", o.logger_nice,
                 "niceness of lcm-logger (default 5: it yields to the simulator and agents, and catches up in "
                 "batches; negative values need privilege)")
      ->check(CLI::Range(-20, 19));
  CLI::Option* recorder_opt = app.add_option(
      "--recorder", o.recorder,
      "record with this lcm-logger (absolute path; default in real time: the one of the LCM the build links, " +
          std::string(swarm::bridge::lcm_tools::kLogger) +
          "; in lockstep the default is swarm-record in the barrier); it must load that liblcm, or the launch "
          "stops before any process starts");
  app.add_flag("--no-recorder-barrier", o.no_recorder_barrier,
               "lockstep: record with lcm-logger outside the barrier (the simulator does not wait for the log; "
               "for comparison)");
  app.add_flag("--allow-incomplete-log", o.allow_incomplete_log,
               "exit 0 even when the log misses published messages (runs that drop packets on purpose); the run "
               "is still reported incomplete");
  app.add_flag("--quiet", o.quiet, "print only problems and the summary");
  app.add_option("--bin-dir", o.bin_dir, "where swarm-sim, swarm-agent, ... are (default: next to swarm-launch)");
  app.add_option("--sim-arg", o.sim_args, "extra argument for swarm-sim (repeatable)");
  app.add_option("--agent-arg", o.agent_args, "extra argument for every swarm-agent (repeatable)");
  app.add_option("--agent-cmd", o.agent_cmds,
                 "ID=COMMAND: run COMMAND instead of swarm-agent for agent ID, with swarm-agent's arguments "
                 "appended (--id, --scenario, --formation, --lcm-url, --mode, --duration, --publish-report); "
                 "split at whitespace, no shell (repeatable), e.g. 4=\"build/bin/swarm-python "
                 "examples/python_follower.py\"");
  app.add_option("--hosts", o.hosts,
                 "spread the agents over K network namespaces (\"hosts\", made beforehand): agent i runs in "
                 "<host-prefix>((i-1) mod K)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--host-prefix", o.host_prefix, "name prefix of the host namespaces under /run/netns");
  app.add_option("--sim-netns", o.sim_netns, "run the simulator in this network namespace (default: the launcher's)");
  app.add_option("--view", o.view_port,
                 "also serve the run live in the browser: swarm-view on http://127.0.0.1:PORT/ (stops with the run)")
      ->check(CLI::Range(1, 65535));
  CLI11_PARSE(app, argc, argv);
  o.recorder_given = recorder_opt->count() > 0;

  swarm::bridge::installStopHandlers();
  const std::string bin = o.bin_dir.empty() ? selfDir() : o.bin_dir;

  // 1. Validate everything before any process starts.
  swarm::launch::RunPlan plan;
  try {
    plan = swarm::launch::validateRun(o.scenario, o.agents, o.mode, o.duration_s, o.lcm_url, o.auth_key_file);
  } catch (const std::exception& e) {
    std::cerr << "swarm-launch: invalid scenario: " << e.what() << "\n";
    return 2;
  }
  if (o.restart_delay_s) plan.restart_delay_s = *o.restart_delay_s;
  std::map<int, std::vector<std::string>> agent_cmds;
  try {
    agent_cmds = swarm::launch::parseAgentCommands(o.agent_cmds, plan.agent_ids);
  } catch (const std::exception& e) {
    std::cerr << "swarm-launch: " << e.what() << "\n";
    return 1;
  }
  // Lockstep records with the project's recorder in the barrier (the log
  // holds every tick before the next one starts: swarm-record); real time,
  // or on request, with the stock lcm-logger of the linked LCM, which must be
  // able to take the queue shim or the log drops bursts. Refuse before
  // anything starts.
  const bool recorder_barrier = plan.mode == "lockstep" && !o.no_recorder_barrier && !o.recorder_given;
  if (recorder_barrier) o.recorder = bin + "/swarm-record";
  if (o.log_scans_every > 1 && !recorder_barrier) {
    std::cerr << "swarm-launch: --log-scans-every needs the lockstep recorder (swarm-record in the barrier); "
                 "lcm-logger writes every message as it is\n";
    return 1;
  }
  const std::string shim = bin + "/libswarm_lcm_queue_shim.so";
  const swarm::launch::RecorderCheck recorder =
      recorder_barrier ? swarm::launch::checkProjectRecorder(o.recorder, swarm::bridge::lcm_tools::kLibrary)
                       : swarm::launch::checkRecorder(o.recorder, swarm::bridge::lcm_tools::kLibrary, shim);
  if (!recorder.problem.empty()) {
    std::cerr << "swarm-launch: cannot record the run: " << recorder.problem << "\n";
    return 5;
  }
  const std::string view_exe = bin + "/swarm-view";
  if (o.view_port && !fs::exists(view_exe)) {
    std::cerr << "swarm-launch: --view: no " << view_exe << " (built with -DSWARM_PYTHON=ON)\n";
    return 1;
  }
  if (o.out_dir.empty()) o.out_dir = "runs/" + plan.name + "-" + nowStamp();
  fs::remove_all(o.out_dir + "/logs");  // one run's process logs, not appended to the last one's
  fs::create_directories(o.out_dir + "/logs");
  for (const char* f : {"swarm.lcmlog", "metrics.json", "launch_events.jsonl", "processes.json", "log_audit.json",
                        "launch_timing.json", "report_timing.json"})
    fs::remove(o.out_dir + "/" + f);
  const std::string reports_dir = fs::absolute(o.out_dir + "/published").string();
  fs::remove_all(reports_dir);
  fs::create_directories(reports_dir);
  EventLog ev(o.out_dir + "/launch_events.jsonl", o.quiet);
  const bool restart = !(o.no_restart || o.end_on_agent_death) && plan.restart_dead_agents;
  ev.note("info", "scenario " + plan.name + ": " + std::to_string(plan.agent_ids.size()) + " agents (" +
                      std::to_string(plan.physical) + " physical), " + plan.mode + ", " +
                      std::to_string(plan.duration_s) + " s, url " + plan.lcm_url + ", out " + o.out_dir);
  ev.note("recorder",
          std::string("recorder ") + o.recorder + " (LCM " + swarm::bridge::lcm_tools::kVersion + ", loads " +
              recorder.liblcm_loaded + (recorder_barrier ? ", in the lockstep barrier)" : ", queue shim " + shim + ")"),
          {{"recorder", o.recorder}, {"lcm_version", swarm::bridge::lcm_tools::kVersion},
           {"liblcm", recorder.liblcm_loaded}, {"queue_shim", recorder_barrier ? "" : shim},
           {"in_barrier", recorder_barrier}});

  // 2. Common arguments so every process loads the same scenario, and the
  // formation with the stress designed once here (a large formation takes
  // seconds to design; N processes would each pay it).
  const std::string formation_file = fs::absolute(o.out_dir + "/formation.yaml").string();
  swarm::formation::saveFormationFile(formation_file, plan.formation, &plan.stress);
  std::vector<std::string> common{"--scenario", o.scenario, "--mode", plan.mode, "--lcm-url", plan.lcm_url,
                                  "--duration", std::to_string(plan.duration_s), "--formation", formation_file};
  if (o.agents) {
    common.push_back("--agents");
    common.push_back(std::to_string(*o.agents));
  }
  if (o.auth_key_file) {
    common.push_back("--auth-key");
    common.push_back(fs::absolute(*o.auth_key_file).string());
  }

  Supervisor sup;
  const std::string processes = o.out_dir + "/processes.json";
  const std::string log_path = o.out_dir + "/swarm.lcmlog";
  try {
    if (recorder_barrier) {
      // On the lockstep critical path: at normal priority, with no queue
      // limit (the barrier bounds how far it can fall behind).
      std::vector<std::string> argv{o.recorder, "-q", "--barrier", "--out", log_path};
      if (o.log_scans_every > 1) {
        argv.push_back("--scans-every");
        argv.push_back(std::to_string(o.log_scans_every));
      }
      argv.insert(argv.end(), common.begin(), common.end());
      sup.start(ChildSpec{"logger", argv, o.out_dir + "/logs/logger.log", 2 /*SIGINT: writes what is queued*/, 0});
    } else {
      // The stock logger keeps LCM's default subscription queue of 30 messages
      // and drops the rest silently when its thread is descheduled during a
      // burst: preload the shim that raises it (lcm_queue_shim.c). With that
      // deep queue the recorder can lag, so it yields the CPU (niceness 5) to
      // the simulator and the agents, whose deadlines matter, and catches up in
      // batches, which also costs it fewer wake-ups per message. Not more:
      // at 10 it lagged so far that its socket-by-socket reads reordered the
      // log across channels (6,372 messages behind their tick in a 150 s
      // lockstep run). Measured in docs/PERFORMANCE.md ("The recorder's priority").
      ChildSpec logger{"logger",
                       {o.recorder, "-q", "--lcm-url=" + plan.lcm_url, o.out_dir + "/swarm.lcmlog"},
                       o.out_dir + "/logs/logger.log",
                       2 /*SIGINT: lcm-logger flushes and closes the log*/,
                       o.logger_nice};
      logger.env.emplace_back("LD_PRELOAD", shim);
      sup.start(logger);
    }
  } catch (const std::exception& e) {
    ev.note("error", e.what());
    return 5;
  }
  // The logger must be listening before the first channel is announced,
  // on every port of the range (logger_warmup.hpp).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  if (!sup.reap().empty()) {
    ev.note("error", "lcm-logger exited at start, see " + o.out_dir + "/logs/logger.log");
    return 5;
  }
  try {
    std::vector<std::string> channels{swarm::bridge::kAffineChannel, swarm::bridge::kTickChannel,
                                      swarm::bridge::kEventChannel, swarm::bridge::kSimStatusChannel,
                                      swarm::bridge::kRunInfoChannel};
    for (int id : plan.agent_ids)
      for (const std::string& c : {swarm::bridge::senseChannel(id), swarm::bridge::commandChannel(id),
                                   swarm::bridge::poseChannel(id), swarm::bridge::statusChannel(id)})
        channels.push_back(c);
    const int warmed = swarm::launch::warmUpLoggerPorts(plan.lcm_url, channels);
    if (warmed > 0) ev.note("info", "lcm-logger joined the run's " + std::to_string(warmed) + " ports before the run");
  } catch (const std::exception& e) {
    ev.note("warning", std::string("could not warm up the logger's ports: ") + e.what() +
                           "; the first message on each port may be missing from the log");
  }

  if (o.view_port) {
    // Niceness 5 like the stock logger: it yields the CPU to the simulator
    // and the agents; whatever it misses it drops, the run never waits for it.
    // Started after the logger's start-up check, which takes any early exit
    // for the logger's.
    try {
      sup.start(ChildSpec{"view",
                          {view_exe, "--lcm-url", plan.lcm_url, "--port", std::to_string(*o.view_port), "--scenario",
                           fs::absolute(o.scenario).string()},
                          o.out_dir + "/logs/view.log", 15, 5});
      ev.note("info", "swarm-view on http://127.0.0.1:" + std::to_string(*o.view_port) + "/ (log " + o.out_dir +
                          "/logs/view.log)");
      // The flight starts once the page can be loaded, so that it shows the whole run.
      if (!swarm::launch::waitForTcpPort(*o.view_port, kViewStartTimeout_s, [&] { return !swarm::bridge::stopRequested(); }))
        ev.note("warning", "swarm-view did not accept connections within " + std::to_string(int(kViewStartTimeout_s)) +
                               " s; the run starts without waiting for it");
    } catch (const std::exception& e) {
      ev.note("warning", std::string("swarm-view did not start (the run goes on): ") + e.what());
    }
  }

  // Every process writes what it published per channel when it exits; each
  // start of an agent its own file, so a restart does not overwrite one.
  std::vector<swarm::logio::ExpectedReport> reports;
  auto reportFor = [&](const std::string& process) {
    int n = 1;
    for (const auto& r : reports) n += r.process == process;
    const std::string path = reports_dir + "/" + process + "-" + std::to_string(n) + ".json";
    reports.push_back({process, path});
    return path;
  };
  auto agentSpec = [&](int id) {
    // A user's command (--agent-cmd) gets swarm-agent's arguments, not the
    // extra ones meant for swarm-agent (--agent-arg).
    const auto own = agent_cmds.find(id);
    std::vector<std::string> a = own != agent_cmds.end() ? own->second : std::vector<std::string>{bin + "/swarm-agent"};
    a.push_back("--id");
    a.push_back(std::to_string(id));
    a.insert(a.end(), common.begin(), common.end());
    a.push_back("--publish-report");
    a.push_back(reportFor("agent-" + std::to_string(id)));
    if (own == agent_cmds.end()) a.insert(a.end(), o.agent_args.begin(), o.agent_args.end());
    ChildSpec c{"agent-" + std::to_string(id), a, o.out_dir + "/logs/agent-" + std::to_string(id) + ".log"};
    c.netns = hostOf(o, id);
    return c;
  };
  std::vector<std::string> sim_argv{bin + "/swarm-sim"};
  sim_argv.insert(sim_argv.end(), common.begin(), common.end());
  sim_argv.push_back("--out");
  sim_argv.push_back(o.out_dir);
  sim_argv.push_back("--publish-report");
  sim_argv.push_back(reportFor("sim"));
  if (recorder_barrier) sim_argv.push_back("--recorder-barrier");
  sim_argv.insert(sim_argv.end(), o.sim_args.begin(), o.sim_args.end());
  if (o.hosts > 0 || !o.sim_netns.empty()) {
    nlohmann::json where = nlohmann::json::object();
    std::string text = "placement: simulator in " + (o.sim_netns.empty() ? std::string("the launcher's namespace") : o.sim_netns);
    for (int id : plan.agent_ids) {
      const std::string ns = hostOf(o, id);
      where[std::to_string(id)] = ns;
      text += ", agent " + std::to_string(id) + " in " + (ns.empty() ? std::string("the launcher's") : ns);
    }
    ev.note("placement", text, {{"sim_netns", o.sim_netns}, {"agent_netns", where}});
  }
  for (const auto& [id, argv0] : agent_cmds) {
    std::string text = "agent " + std::to_string(id) + " runs";
    for (const std::string& w : argv0) text += " " + w;
    ev.note("agent_command", text + " instead of swarm-agent", {{"agent_id", id}, {"argv", argv0}});
  }
  try {
    ChildSpec sim{"sim", sim_argv, o.out_dir + "/logs/sim.log"};
    sim.netns = o.sim_netns;
    timing.flight_start = swarm::launch::LaunchTiming::Clock::now();
    sup.start(sim);
    for (int id : plan.agent_ids) sup.start(agentSpec(id));
  } catch (const std::exception& e) {
    ev.note("error", e.what());
    sup.stopAll(2.0, {"logger"});
    return 3;
  }
  writeProcesses(processes, sup);

  // 3. Supervise until the simulator ends the run.
  int rc = 0;
  bool sim_done = false, sim_died = false;
  std::map<int, std::chrono::steady_clock::time_point> restart_at;
  const auto started = std::chrono::steady_clock::now();
  const double wall_limit_s = plan.start_timeout_s + 120.0 + plan.duration_s * (plan.mode == "realtime" ? 1.5 : 3.0);
  while (!sim_done) {
    for (const ExitInfo& e : sup.reap()) {
      if (e.name == "sim") {
        timing.flight_end = swarm::launch::LaunchTiming::Clock::now();
        sim_done = true;
        if (e.signaled || e.code != 0) {
          ev.note("sim_died", "simulator died: " + e.describe() + "; ending the run",
                  {{"pid", e.pid}, {"signaled", e.signaled}, {"code", e.code}});
          rc = 3;
          sim_died = true;
        } else {
          ev.note("info", "simulator finished the run");
        }
      } else if (e.name == "view") {
        ev.note("warning", "swarm-view exited (the run goes on): " + e.describe() + ", see " + o.out_dir +
                               "/logs/view.log");
      } else if (e.name == "logger") {
        ev.note("error", "lcm-logger died: " + e.describe());
        rc = 5;
        sim_done = true;
      } else if (e.name.rfind("agent-", 0) == 0) {
        const int id = std::stoi(e.name.substr(6));
        if (!e.signaled && e.code == 0) {
          ev.note("info", e.describe());
          continue;
        }
        // Exit 3: the agent lost the simulator (e.g. its host was cut off) and
        // stopped by itself; anything else is a crash or a kill.
        const bool lost_sim = !e.signaled && e.code == 3;
        ev.note(lost_sim ? "agent_sim_lost" : "agent_died",
                "agent " + std::to_string(id) + (lost_sim ? " lost the simulator and stopped: " : " died: ") + e.describe(),
                {{"agent_id", id}, {"pid", e.pid}, {"signaled", e.signaled}, {"code", e.code}});
        if (o.end_on_agent_death) {
          rc = 4;
          sim_done = true;
        } else if (restart) {
          restart_at[id] = std::chrono::steady_clock::now() +
                           std::chrono::milliseconds(static_cast<int>(plan.restart_delay_s * 1000));
        }
      }
    }
    for (auto it = restart_at.begin(); it != restart_at.end();) {
      if (sim_done || std::chrono::steady_clock::now() < it->second) {
        ++it;
        continue;
      }
      try {
        const pid_t pid = sup.start(agentSpec(it->first));
        ev.note("agent_restarted", "agent " + std::to_string(it->first) + " restarted (pid " + std::to_string(pid) + ")",
                {{"agent_id", it->first}, {"pid", pid}});
        writeProcesses(processes, sup);
      } catch (const std::exception& e) {
        ev.note("error", e.what());
      }
      it = restart_at.erase(it);
    }
    if (swarm::bridge::stopRequested()) {
      ev.note("interrupted", "stopping on signal " + std::to_string(swarm::bridge::stopSignal()));
      rc = 130;
      break;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > wall_limit_s) {
      ev.note("error", "run exceeded its wall-clock limit of " + std::to_string(wall_limit_s) + " s; stopping");
      rc = 3;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  // 4. Agents end by themselves when the simulator announces the end, or
  // sim_lost_exit_s after it died; give them that long, then stop whatever is
  // left, the logger last (it records their last status).
  if (sim_died) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<int>((plan.sim_lost_exit_s + 2.0) * 1000));
    while (sup.names().size() > 1 && std::chrono::steady_clock::now() < until && !swarm::bridge::stopRequested()) {
      for (const ExitInfo& e : sup.reap()) {
        if (e.name.rfind("agent-", 0) != 0) continue;
        const int id = std::stoi(e.name.substr(6));
        const bool lost_sim = !e.signaled && e.code == 3;
        ev.note(lost_sim ? "agent_sim_lost" : "warning",
                lost_sim ? "agent " + std::to_string(id) + " noticed the simulator was gone and stopped: " + e.describe()
                         : "after the simulator died: " + e.describe(),
                {{"agent_id", id}, {"pid", e.pid}, {"signaled", e.signaled}, {"code", e.code}});
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (const std::string& n : sup.names())
      if (n.rfind("agent-", 0) == 0)
        ev.note("agent_stopped", n + " did not stop by itself after the simulator died; stopping it");
  }
  if (rc == 0) {
    for (int i = 0; i < 150 && sup.names().size() > 1; ++i) {
      for (const ExitInfo& e : sup.reap())
        if (e.signaled || e.code != 0) ev.note("warning", "at shutdown: " + e.describe());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  // 5. Every process but the logger stops first: each writes what it
  // published (its report) as it exits. The logger lags behind a fast
  // lockstep run: the audit waits until the log holds every published
  // message (or stops growing: lost) before the logger is stopped, since
  // SIGINT stops it at once, dropping what it had not written yet. After
  // Ctrl-C, briefly.
  const bool asked_to_stop = rc == 130;
  for (const ExitInfo& e : sup.stopAllBut(3.0, {"logger"}))
    if (e.signaled && e.code != 15 && e.code != 2) ev.note("warning", "at shutdown: " + e.describe());
  swarm::logio::ChannelAudit audit =
      swarm::logio::auditWhenRecorded(o.out_dir + "/swarm.lcmlog", reports, 1.0, asked_to_stop ? 3.0 : 60.0);
  if (audit.recorder_still_writing)
    ev.note("warning", "lcm-logger was still writing when it was stopped: the log may miss the run's last messages");
  for (const ExitInfo& e : sup.stopAll(3.0, {"logger"}))
    if (e.name != "logger" && (e.signaled && e.code != 15 && e.code != 2)) ev.note("warning", "at shutdown: " + e.describe());
  fs::remove(processes);
  // The recorder may have written more between the audit and its stop.
  if (!audit.complete()) {
    const bool lagging = audit.recorder_still_writing;
    audit = swarm::logio::auditChannels(o.out_dir + "/swarm.lcmlog", reports);
    audit.recorder_still_writing = lagging && audit.missing > 0;
  }

  // 6. The audit: every channel's published count against the log.
  const nlohmann::json audit_json = audit.toJson();
  std::ofstream(o.out_dir + "/log_audit.json") << audit_json.dump(2) << "\n";
  ev.note(audit.complete() ? "info" : "log_incomplete", audit.summary(),
          {{"status", audit.status()}, {"missing", audit.missing}, {"published", audit.published},
           {"logged", audit.logged}},
          /*echo=*/false);  // printed on stdout below, quiet or not

  // After Ctrl-C the log is kept but no report is made: the user asked to stop.
  const bool interrupted = rc == 130;
  if (interrupted) std::cerr << "swarm-launch: interrupted; the log so far is " << o.out_dir << "/swarm.lcmlog\n";
  timing.report_start = swarm::launch::LaunchTiming::Clock::now();
  if (timing.flight_end < timing.flight_start) timing.flight_end = timing.report_start;  // the simulator never ended
  const int rep = interrupted ? 0 : runReport(o, bin, ev);
  foldAuditIntoMetrics(o.out_dir, audit_json);
  timing.end = swarm::launch::LaunchTiming::Clock::now();
  if (!interrupted && rep == 0 && !o.quiet) printSummary(o.out_dir);
  // Always said, quiet or not: a run whose log is incomplete is not a result.
  std::cout << (audit.complete() ? "" : "run incomplete: ") << audit.summary() << "\n";
  if (rc == 0 && rep == 0) {  // a run that flew to its end and was reported
    timing.simulated_s = plan.duration_s;
    swarm::launch::readReportFigures(o.out_dir, timing);
    std::ofstream(o.out_dir + "/launch_timing.json") << timing.toJson().dump(2) << "\n";
    ev.note("timing", timing.summary(), timing.toJson(), /*echo=*/false);
    std::cout << timing.summary() << "\n";
  }
  if (rc == 0 && rep != 0) rc = 6;
  if (rc == 0 && !audit.complete() && !o.allow_incomplete_log) rc = 7;
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return doMain(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "swarm-launch: " << e.what() << "\n";
    return 1;
  }
}
