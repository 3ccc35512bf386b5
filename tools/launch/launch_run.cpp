#include "launch_run.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "after_flight.hpp"
#include "agent_command.hpp"
#include "bridge/channels.hpp"
#include "bridge/lcm_tools.hpp"
#include "bridge/runtime.hpp"
#include "formation/formation_writer.hpp"
#include "logger_warmup.hpp"
#include "port_wait.hpp"
#include "recorder_ready.hpp"

namespace fs = std::filesystem;

namespace swarm::launch {
namespace {

constexpr double kViewStartTimeout_s = 20.0;  // [s wall] swarm-view's start-up, a Python server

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

nlohmann::json exitFields(const ExitInfo& e) {
  return {{"pid", e.pid}, {"signaled", e.signaled}, {"code", e.code}};
}

bool isAgent(const std::string& name) { return name.rfind("agent-", 0) == 0; }
int agentIdOf(const std::string& name) { return std::stoi(name.substr(6)); }

void pause20ms() { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }

}  // namespace

LaunchRun::LaunchRun(LaunchOptions o, LaunchTiming& timing) : o_(std::move(o)), timing_(timing) {}

int LaunchRun::run() {
  bin_ = o_.bin_dir.empty() ? selfDir() : o_.bin_dir;
  if (const int rc = prepare()) return rc;
  if (const int rc = startRecorder()) return rc;
  warmUpRecorder();
  if (o_.view_port) startView();
  if (const int rc = startFlight()) return rc;
  int rc = supervise();
  if (sim_died_) awaitAgentsAfterSimDied();
  if (rc == 0) awaitAgentsAtEnd();
  const logio::ChannelAudit audit = stopAndAudit(rc == 130);
  return finish(rc, audit);
}

// 1. Validate everything before any process starts.
int LaunchRun::prepare() {
  try {
    plan_ = validateRun(o_.scenario, o_.overrides);
  } catch (const std::exception& e) {
    std::cerr << "swarm-launch: invalid scenario: " << e.what() << "\n";
    return 2;
  }
  if (o_.restart_delay_s) plan_.restart_delay_s = *o_.restart_delay_s;
  try {
    agent_cmds_ = parseAgentCommands(o_.agent_cmds, plan_.agent_ids);
  } catch (const std::exception& e) {
    std::cerr << "swarm-launch: " << e.what() << "\n";
    return 1;
  }
  // Lockstep records with the project's recorder in the barrier (the log
  // holds every tick before the next one starts: swarm-record); real time,
  // or on request, with the stock lcm-logger of the linked LCM, which must be
  // able to take the queue shim or the log drops bursts. Refuse before
  // anything starts.
  recorder_barrier_ = plan_.mode == "lockstep" && !o_.no_recorder_barrier && !o_.recorder_given;
  if (recorder_barrier_) o_.recorder = bin_ + "/swarm-record";
  if (o_.log_scans_every > 1 && !recorder_barrier_) {
    std::cerr << "swarm-launch: --log-scans-every needs the lockstep recorder (swarm-record in the barrier); "
                 "lcm-logger writes every message as it is\n";
    return 1;
  }
  shim_ = bin_ + "/libswarm_lcm_queue_shim.so";
  recorder_ = recorder_barrier_ ? checkProjectRecorder(o_.recorder, bridge::lcm_tools::kLibrary)
                                : checkRecorder(o_.recorder, bridge::lcm_tools::kLibrary, shim_);
  if (!recorder_.problem.empty()) {
    std::cerr << "swarm-launch: cannot record the run: " << recorder_.problem << "\n";
    return 5;
  }
  view_exe_ = bin_ + "/swarm-view";
  if (o_.view_port && !fs::exists(view_exe_)) {
    std::cerr << "swarm-launch: --view: no " << view_exe_ << " (built with -DSWARM_PYTHON=ON)\n";
    return 1;
  }

  if (o_.out_dir.empty()) o_.out_dir = "runs/" + plan_.name + "-" + nowStamp();
  fs::remove_all(o_.out_dir + "/logs");  // one run's process logs, not appended to the last one's
  fs::create_directories(o_.out_dir + "/logs");
  for (const char* f : {"swarm.lcmlog", "metrics.json", "launch_events.jsonl", "processes.json", "log_audit.json",
                        "launch_timing.json", "report_timing.json"})
    fs::remove(o_.out_dir + "/" + f);
  reports_dir_ = fs::absolute(o_.out_dir + "/published").string();
  fs::remove_all(reports_dir_);
  fs::create_directories(reports_dir_);
  processes_path_ = o_.out_dir + "/processes.json";
  log_path_ = o_.out_dir + "/swarm.lcmlog";
  ev_ = std::make_unique<EventLog>(o_.out_dir + "/launch_events.jsonl", o_.quiet);
  restart_ = !(o_.no_restart || o_.end_on_agent_death) && plan_.restart_dead_agents;
  ev_->note("info", "scenario " + plan_.name + ": " + std::to_string(plan_.agent_ids.size()) + " agents (" +
                        std::to_string(plan_.physical) + " physical), " + plan_.mode + ", " +
                        std::to_string(plan_.duration_s) + " s, url " + plan_.lcm_url + ", out " + o_.out_dir);
  ev_->note("recorder",
            std::string("recorder ") + o_.recorder + " (LCM " + bridge::lcm_tools::kVersion + ", loads " +
                recorder_.liblcm_loaded +
                (recorder_barrier_ ? ", in the lockstep barrier)" : ", queue shim " + shim_ + ")"),
            {{"recorder", o_.recorder}, {"lcm_version", bridge::lcm_tools::kVersion},
             {"liblcm", recorder_.liblcm_loaded}, {"queue_shim", recorder_barrier_ ? "" : shim_},
             {"in_barrier", recorder_barrier_}});

  // Common arguments so every process loads the same scenario, and the
  // formation with the stress designed once here (a large formation takes
  // seconds to design; N processes would each pay it).
  const std::string formation_file = fs::absolute(o_.out_dir + "/formation.yaml").string();
  formation::saveFormationFile(formation_file, plan_.formation, &plan_.stress);
  common_ = {"--scenario", o_.scenario, "--mode", plan_.mode, "--lcm-url", plan_.lcm_url,
             "--duration", std::to_string(plan_.duration_s), "--formation", formation_file};
  if (o_.overrides.agents) {
    common_.push_back("--agents");
    common_.push_back(std::to_string(*o_.overrides.agents));
  }
  if (o_.overrides.auth_key_file) {
    common_.push_back("--auth-key");
    common_.push_back(fs::absolute(*o_.overrides.auth_key_file).string());
  }
  return 0;
}

int LaunchRun::startRecorder() {
  // The recorder must be listening before the first channel is announced, on
  // every port of the range (logger_warmup.hpp). swarm-record says so (its
  // first acknowledgement); the stock logger cannot, so it gets the pause.
  constexpr double kRecorderListens_s = 0.3;
  std::unique_ptr<RecorderReady> ready;
  try {
    if (recorder_barrier_) {
      ready = std::make_unique<RecorderReady>(plan_.lcm_url);
      // On the lockstep critical path: at normal priority, with no queue
      // limit (the barrier bounds how far it can fall behind).
      std::vector<std::string> argv{o_.recorder, "-q", "--barrier", "--out", log_path_};
      if (o_.log_scans_every > 1) {
        argv.push_back("--scans-every");
        argv.push_back(std::to_string(o_.log_scans_every));
      }
      argv.insert(argv.end(), common_.begin(), common_.end());
      sup_.start(ChildSpec{"logger", argv, o_.out_dir + "/logs/logger.log", 2 /*SIGINT: writes what is queued*/, 0});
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
                       {o_.recorder, "-q", "--lcm-url=" + plan_.lcm_url, log_path_},
                       o_.out_dir + "/logs/logger.log",
                       2 /*SIGINT: lcm-logger flushes and closes the log*/,
                       o_.logger_nice};
      logger.env.emplace_back("LD_PRELOAD", shim_);
      sup_.start(logger);
    }
  } catch (const std::exception& e) {
    ev_->note("error", e.what());
    return 5;
  }
  if (ready)
    ready->await(kRecorderListens_s);  // not heard by then: go on, as after the pause
  else
    std::this_thread::sleep_for(std::chrono::duration<double>(kRecorderListens_s));
  if (!sup_.reap().empty()) {
    ev_->note("error", "lcm-logger exited at start, see " + o_.out_dir + "/logs/logger.log");
    return 5;
  }
  return 0;
}

void LaunchRun::warmUpRecorder() {
  try {
    // Agents are numbered 1..N (ScenarioSpec::allIds).
    const int warmed =
        warmUpLoggerPorts(plan_.lcm_url, bridge::swarmChannels(static_cast<int>(plan_.agent_ids.size())));
    if (warmed > 0) ev_->note("info", "lcm-logger joined the run's " + std::to_string(warmed) + " ports before the run");
  } catch (const std::exception& e) {
    ev_->note("warning", std::string("could not warm up the logger's ports: ") + e.what() +
                             "; the first message on each port may be missing from the log");
  }
}

void LaunchRun::startView() {
  // Niceness 5 like the stock logger: it yields the CPU to the simulator
  // and the agents; whatever it misses it drops, the run never waits for it.
  // Started after the logger's start-up check, which takes any early exit
  // for the logger's.
  try {
    sup_.start(ChildSpec{"view",
                         {view_exe_, "--lcm-url", plan_.lcm_url, "--port", std::to_string(*o_.view_port), "--scenario",
                          fs::absolute(o_.scenario).string()},
                         o_.out_dir + "/logs/view.log", 15, 5});
    ev_->note("info", "swarm-view on http://127.0.0.1:" + std::to_string(*o_.view_port) + "/ (log " + o_.out_dir +
                          "/logs/view.log)");
    // The flight starts once the page can be loaded, so that it shows the whole run.
    if (!waitForTcpPort(*o_.view_port, kViewStartTimeout_s, [] { return !bridge::stopRequested(); }))
      ev_->note("warning", "swarm-view did not accept connections within " +
                               std::to_string(int(kViewStartTimeout_s)) + " s; the run starts without waiting for it");
  } catch (const std::exception& e) {
    ev_->note("warning", std::string("swarm-view did not start (the run goes on): ") + e.what());
  }
}

std::string LaunchRun::reportFor(const std::string& process) {
  int n = 1;
  for (const auto& r : reports_) n += r.process == process;
  const std::string path = reports_dir_ + "/" + process + "-" + std::to_string(n) + ".json";
  reports_.push_back({process, path});
  return path;
}

ChildSpec LaunchRun::agentSpec(int id) {
  // A user's command (--agent-cmd) gets swarm-agent's arguments, not the
  // extra ones meant for swarm-agent (--agent-arg).
  const auto own = agent_cmds_.find(id);
  std::vector<std::string> a = own != agent_cmds_.end() ? own->second : std::vector<std::string>{bin_ + "/swarm-agent"};
  a.push_back("--id");
  a.push_back(std::to_string(id));
  a.insert(a.end(), common_.begin(), common_.end());
  a.push_back("--publish-report");
  a.push_back(reportFor("agent-" + std::to_string(id)));
  if (own == agent_cmds_.end()) a.insert(a.end(), o_.agent_args.begin(), o_.agent_args.end());
  ChildSpec c{"agent-" + std::to_string(id), a, o_.out_dir + "/logs/agent-" + std::to_string(id) + ".log"};
  c.netns = o_.hostOf(id);
  return c;
}

ChildSpec LaunchRun::simSpec() {
  std::vector<std::string> argv{bin_ + "/swarm-sim"};
  argv.insert(argv.end(), common_.begin(), common_.end());
  argv.push_back("--out");
  argv.push_back(o_.out_dir);
  argv.push_back("--publish-report");
  argv.push_back(reportFor("sim"));
  if (recorder_barrier_) argv.push_back("--recorder-barrier");
  argv.insert(argv.end(), o_.sim_args.begin(), o_.sim_args.end());
  ChildSpec sim{"sim", argv, o_.out_dir + "/logs/sim.log"};
  sim.netns = o_.sim_netns;
  return sim;
}

void LaunchRun::writeProcesses() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, pid] : sup_.pids()) j[name] = pid;
  std::ofstream(processes_path_ + ".tmp") << j.dump(2) << "\n";
  fs::rename(processes_path_ + ".tmp", processes_path_);
}

int LaunchRun::startFlight() {
  const ChildSpec sim = simSpec();
  if (o_.hosts > 0 || !o_.sim_netns.empty()) {
    nlohmann::json where = nlohmann::json::object();
    std::string text =
        "placement: simulator in " + (o_.sim_netns.empty() ? std::string("the launcher's namespace") : o_.sim_netns);
    for (int id : plan_.agent_ids) {
      const std::string ns = o_.hostOf(id);
      where[std::to_string(id)] = ns;
      text += ", agent " + std::to_string(id) + " in " + (ns.empty() ? std::string("the launcher's") : ns);
    }
    ev_->note("placement", text, {{"sim_netns", o_.sim_netns}, {"agent_netns", where}});
  }
  for (const auto& [id, argv0] : agent_cmds_) {
    std::string text = "agent " + std::to_string(id) + " runs";
    for (const std::string& w : argv0) text += " " + w;
    ev_->note("agent_command", text + " instead of swarm-agent", {{"agent_id", id}, {"argv", argv0}});
  }
  try {
    timing_.flight_start = LaunchTiming::Clock::now();
    sup_.start(sim);
    for (int id : plan_.agent_ids) sup_.start(agentSpec(id));
  } catch (const std::exception& e) {
    ev_->note("error", e.what());
    sup_.stopAll(2.0, {"logger"});
    return 3;
  }
  writeProcesses();
  return 0;
}

// Until the simulator ends the run.
int LaunchRun::supervise() {
  int rc = 0;
  bool sim_done = false;
  std::map<int, std::chrono::steady_clock::time_point> restart_at;
  const auto started = std::chrono::steady_clock::now();
  const double wall_limit_s =
      plan_.start_timeout_s + 120.0 + plan_.duration_s * (plan_.mode == "realtime" ? 1.5 : 3.0);
  while (!sim_done) {
    for (const ExitInfo& e : sup_.reap()) {
      if (e.name == "sim") {
        timing_.flight_end = LaunchTiming::Clock::now();
        sim_done = true;
        if (e.signaled || e.code != 0) {
          ev_->note("sim_died", "simulator died: " + e.describe() + "; ending the run", exitFields(e));
          rc = 3;
          sim_died_ = true;
        } else {
          ev_->note("info", "simulator finished the run");
        }
      } else if (e.name == "view") {
        ev_->note("warning", "swarm-view exited (the run goes on): " + e.describe() + ", see " + o_.out_dir +
                                 "/logs/view.log");
      } else if (e.name == "logger") {
        ev_->note("error", "lcm-logger died: " + e.describe());
        rc = 5;
        sim_done = true;
      } else if (isAgent(e.name)) {
        const int id = agentIdOf(e.name);
        if (!e.signaled && e.code == 0) {
          ev_->note("info", e.describe());
          continue;
        }
        // Exit 3: the agent lost the simulator (e.g. its host was cut off) and
        // stopped by itself; anything else is a crash or a kill.
        const bool lost_sim = !e.signaled && e.code == 3;
        nlohmann::json fields = exitFields(e);
        fields["agent_id"] = id;
        ev_->note(lost_sim ? "agent_sim_lost" : "agent_died",
                  "agent " + std::to_string(id) + (lost_sim ? " lost the simulator and stopped: " : " died: ") +
                      e.describe(),
                  fields);
        if (o_.end_on_agent_death) {
          rc = 4;
          sim_done = true;
        } else if (restart_) {
          restart_at[id] = std::chrono::steady_clock::now() +
                           std::chrono::milliseconds(static_cast<int>(plan_.restart_delay_s * 1000));
        }
      }
    }
    for (auto it = restart_at.begin(); it != restart_at.end();) {
      if (sim_done || std::chrono::steady_clock::now() < it->second) {
        ++it;
        continue;
      }
      try {
        const pid_t pid = sup_.start(agentSpec(it->first));
        ev_->note("agent_restarted",
                  "agent " + std::to_string(it->first) + " restarted (pid " + std::to_string(pid) + ")",
                  {{"agent_id", it->first}, {"pid", pid}});
        writeProcesses();
      } catch (const std::exception& e) {
        ev_->note("error", e.what());
      }
      it = restart_at.erase(it);
    }
    if (bridge::stopRequested()) {
      ev_->note("interrupted", "stopping on signal " + std::to_string(bridge::stopSignal()));
      return 130;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > wall_limit_s) {
      ev_->note("error", "run exceeded its wall-clock limit of " + std::to_string(wall_limit_s) + " s; stopping");
      return 3;
    }
    pause20ms();
  }
  return rc;
}

// Agents end sim_lost_exit_s after the simulator died: give them that long
// (then whatever is left is stopped, the logger last: it records their last status).
void LaunchRun::awaitAgentsAfterSimDied() {
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::milliseconds(static_cast<int>((plan_.sim_lost_exit_s + 2.0) * 1000));
  while (sup_.names().size() > 1 && std::chrono::steady_clock::now() < until && !bridge::stopRequested()) {
    for (const ExitInfo& e : sup_.reap()) {
      if (!isAgent(e.name)) continue;
      const int id = agentIdOf(e.name);
      const bool lost_sim = !e.signaled && e.code == 3;
      nlohmann::json fields = exitFields(e);
      fields["agent_id"] = id;
      ev_->note(lost_sim ? "agent_sim_lost" : "warning",
                lost_sim ? "agent " + std::to_string(id) + " noticed the simulator was gone and stopped: " + e.describe()
                         : "after the simulator died: " + e.describe(),
                fields);
    }
    pause20ms();
  }
  for (const std::string& n : sup_.names())
    if (isAgent(n)) ev_->note("agent_stopped", n + " did not stop by itself after the simulator died; stopping it");
}

// Agents end by themselves when the simulator announces the end.
void LaunchRun::awaitAgentsAtEnd() {
  for (int i = 0; i < 150 && sup_.names().size() > 1; ++i) {
    for (const ExitInfo& e : sup_.reap())
      if (e.signaled || e.code != 0) ev_->note("warning", "at shutdown: " + e.describe());
    pause20ms();
  }
}

// Every process but the logger stops first: each writes what it published
// (its report) as it exits. The logger lags behind a fast lockstep run: the
// audit waits until the log holds every published message (or stops
// growing: lost) before the logger is stopped, since SIGINT stops it at
// once, dropping what it had not written yet. After Ctrl-C, briefly.
logio::ChannelAudit LaunchRun::stopAndAudit(bool asked_to_stop) {
  for (const ExitInfo& e : sup_.stopAllBut(3.0, {"logger"}))
    if (e.signaled && e.code != 15 && e.code != 2) ev_->note("warning", "at shutdown: " + e.describe());
  logio::ChannelAudit audit = logio::auditWhenRecorded(log_path_, reports_, 1.0, asked_to_stop ? 3.0 : 60.0);
  if (audit.recorder_still_writing)
    ev_->note("warning", "lcm-logger was still writing when it was stopped: the log may miss the run's last messages");
  for (const ExitInfo& e : sup_.stopAll(3.0, {"logger"}))
    if (e.name != "logger" && (e.signaled && e.code != 15 && e.code != 2))
      ev_->note("warning", "at shutdown: " + e.describe());
  fs::remove(processes_path_);
  // The recorder may have written more between the audit and its stop.
  if (!audit.complete()) {
    const bool lagging = audit.recorder_still_writing;
    audit = logio::auditChannels(log_path_, reports_);
    audit.recorder_still_writing = lagging && audit.missing > 0;
  }
  return audit;
}

int LaunchRun::finish(int rc, const logio::ChannelAudit& audit) {
  // The audit: every channel's published count against the log.
  const nlohmann::json audit_json = audit.toJson();
  std::ofstream(o_.out_dir + "/log_audit.json") << audit_json.dump(2) << "\n";
  ev_->note(audit.complete() ? "info" : "log_incomplete", audit.summary(),
            {{"status", audit.status()}, {"missing", audit.missing}, {"published", audit.published},
             {"logged", audit.logged}},
            /*echo=*/false);  // printed on stdout below, quiet or not

  // After Ctrl-C the log is kept but no report is made: the user asked to stop.
  const bool interrupted = rc == 130;
  if (interrupted) std::cerr << "swarm-launch: interrupted; the log so far is " << log_path_ << "\n";
  timing_.report_start = LaunchTiming::Clock::now();
  if (timing_.flight_end < timing_.flight_start) timing_.flight_end = timing_.report_start;  // the simulator never ended
  const int rep = interrupted ? 0 : runReport(o_, bin_, *ev_);
  foldAuditIntoMetrics(o_.out_dir, audit_json);
  timing_.end = LaunchTiming::Clock::now();
  if (!interrupted && rep == 0 && !o_.quiet) printSummary(o_.out_dir);
  // Always said, quiet or not: a run whose log is incomplete is not a result.
  std::cout << (audit.complete() ? "" : "run incomplete: ") << audit.summary() << "\n";
  if (rc == 0 && rep == 0) {  // a run that flew to its end and was reported
    timing_.simulated_s = plan_.duration_s;
    readReportFigures(o_.out_dir, timing_);
    std::ofstream(o_.out_dir + "/launch_timing.json") << timing_.toJson().dump(2) << "\n";
    ev_->note("timing", timing_.summary(), timing_.toJson(), /*echo=*/false);
    std::cout << timing_.summary() << "\n";
  }
  if (rc == 0 && rep != 0) rc = 6;
  if (rc == 0 && !audit.complete() && !o_.allow_incomplete_log) rc = 7;
  return rc;
}

}  // namespace swarm::launch
