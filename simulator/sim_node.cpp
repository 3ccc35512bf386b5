#include "sim_node.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "bridge/channels.hpp"
#include "bridge/conversions.hpp"
#include "dynamics/airframe.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"
#include "world/world_spec.hpp"

namespace swarm::sim {
using bridge::fromCommandMsg;
using bridge::toEventMsg;
using bridge::toRunInfo;
using bridge::toSenseMsg;
using bridge::toUtime;
namespace {
constexpr int64_t kHeartbeatNs = 50'000'000;  // agents call the simulator lost after 100 ms of silence
}

SimNode::SimNode(const scenario::ScenarioSpec& spec, const SimOptions& opt)
    : SimNode(spec, opt, nullptr) {}

SimNode::SimNode(const scenario::ScenarioSpec& spec, const SimOptions& opt, std::unique_ptr<simulation::SimCore> core)
    : spec_(spec), opt_(opt), core_(std::move(core)) {
  // Scheduling and affinity are per thread on Linux and threads inherit them
  // when created: apply them before the bus starts LCM's reader thread, so
  // that the thread which receives every command runs with the same policy.
  realtime_ = bridge::applyRealtime(opt_.realtime);
  if (!core_) core_ = std::make_unique<simulation::SimCore>(spec_);
  world_path_ = chooseWorldPath();
  latency_ = std::make_unique<CommandLatency>(core_->fleet().size());

  bus_ = std::make_unique<bridge::Bus>(spec_.lcm_url, bridge::ReceivePath::kDirect);
  if (!spec_.security.auth_key_file.empty()) {
    std::set<std::string> kinds(spec_.security.signed_kinds.begin(), spec_.security.signed_kinds.end());
    bus_->enableAuth(std::make_shared<bridge::Authenticator>(
                         bridge::Authenticator::readKeyFile(spec_.security.auth_key_file), 1, spec_.security.max_age_s),
                     kinds);
  }
  std::vector<std::string> published{bridge::kTickChannel, bridge::kEventChannel, bridge::kSimStatusChannel,
                                     bridge::kRunInfoChannel};
  for (int id : spec_.physicalIds()) {
    published.push_back(bridge::senseChannel(id));
    bus_->subscribe<swarmmsg::command_t>(
        bridge::commandChannel(id), [this](const swarmmsg::command_t& m, const bridge::RxInfo& rx) {
          onCommand(m, rx);
          return true;  // counted by the handler itself
        });
  }
  // Lockstep waits for the virtual leaders too (their pose of each tick):
  // they have no body, hence no command, but every follower computes from
  // their poses; a virtual leader left behind by a loaded machine would make
  // the run depend on timing (the agents stop waiting for a neighbour three
  // ticks behind).
  if (spec_.lockstep)
    for (int id : spec_.allIds())
      if (!spec_.isPhysical(id))
        bus_->subscribe<swarmmsg::agent_pose_t>(bridge::poseChannel(id),
                                                [this](const swarmmsg::agent_pose_t& m, const bridge::RxInfo& rx) {
                                                  return onVirtualPose(m, rx);
                                                });
  if (spec_.lockstep && opt_.recorder_barrier) {
    recorder_.emplace();
    bus_->subscribe<swarmmsg::recorder_ack_t>(bridge::kRecorderChannel,
                                              [this](const swarmmsg::recorder_ack_t& m, const bridge::RxInfo&) {
                                                onRecorderAck(m);
                                                return true;
                                              });
  }
  for (int id : spec_.allIds())
    bus_->subscribe<swarmmsg::agent_status_t>(bridge::statusChannel(id),
                                              [this](const swarmmsg::agent_status_t& m, const bridge::RxInfo& rx) {
                                                onStatus(m, rx);
                                                return bridge::channelId(rx.channel) == m.agent_id;
                                              });
  bus_->announce(published);
}

std::string SimNode::chooseWorldPath() {
  if (opt_.out_dir.empty()) return "";
  std::filesystem::create_directories(opt_.out_dir);
  const std::string path = std::filesystem::absolute(opt_.out_dir + "/world.bt").string();
  core_->world().saveBt(path);
  return path;
}

void SimNode::onCommand(const swarmmsg::command_t& m, const bridge::RxInfo& rx) {
  const auto id = bridge::channelId(rx.channel);
  if (!id || *id != m.drone_id) {
    core_->rejectCommand();
    if (opt_.verbose) std::cerr << "swarm-sim: command on " << rx.channel << " claims id " << m.drone_id << "\n";
    return;
  }
  const simulation::SimCore::Submitted r = core_->submit(*id, fromCommandMsg(m));
  if (!r.check.accepted) {
    if (opt_.verbose) std::cerr << "swarm-sim: rejected command for drone " << *id << ": " << r.check.reason << "\n";
    return;
  }
  latency_->answered(core_->fleet().indexOf(*id), m.tick, rx.recv_utime);
  if (r.rejoined) publishRejoined(*id);
}

bool SimNode::onVirtualPose(const swarmmsg::agent_pose_t& m, const bridge::RxInfo& rx) {
  // The same acceptance as an agent's for its neighbours' poses (agent_node.cpp).
  if (bridge::channelId(rx.channel) != m.agent_id) return false;
  auto finite = [](const double (&v)[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  if (!finite(m.p_W) || !finite(m.v_W) || !finite(m.v_cmd_W) || !finite(m.a_W)) return false;
  bool rejoined = false;
  if (!core_->virtualPose(m.agent_id, m.tick, m.seq, &rejoined)) return false;
  if (rejoined) publishRejoined(m.agent_id);
  return true;
}

void SimNode::publishRejoined(int id) {
  simulation::FleetEvent e{simulation::FleetEvent::Kind::CommandResumed, id};
  e.detail = "agent rejoined the lockstep barrier";
  swarmmsg::sim_event_t ev = toEventMsg(e, core_->tick(), core_->t_s());
  ev.kind = swarmmsg::sim_event_t::KIND_AGENT_REJOINED;
  bus_->publish(bridge::kEventChannel, ev);
}

void SimNode::onRecorderAck(const swarmmsg::recorder_ack_t& m) {
  RecorderTrack& r = *recorder_;
  r.heard = true;
  r.sim_tick = std::max(r.sim_tick, m.sim_tick);
  const size_t n = std::min(m.agent_id.size(), m.answered_tick.size());
  for (size_t i = 0; i < n; ++i) {
    int64_t& newest = r.answered[m.agent_id[i]];
    newest = std::max(newest, m.answered_tick[i]);
  }
  r.misses = 0;
}

bool SimNode::recorderHolds(int64_t k) const {
  if (!recorder_ || !recorder_->live) return true;
  if (recorder_->sim_tick < k) return false;
  for (const auto& [id, a] : core_->agents()) {
    if (a.cmd_tick < k) continue;  // not answered here either (timed out or lost)
    const auto it = recorder_->answered.find(id);
    if (it == recorder_->answered.end() || it->second < k) return false;
  }
  return true;
}

void SimNode::onStatus(const swarmmsg::agent_status_t& m, const bridge::RxInfo&) {
  if (m.state == swarmmsg::agent_status_t::STATE_READY || m.state == swarmmsg::agent_status_t::STATE_RUNNING)
    core_->markReady(m.agent_id);
}

void SimNode::publishSimStatus(int64_t k, double t_s) {
  swarmmsg::sim_status_t s{};
  s.utime = toUtime(t_s);
  s.wall_utime = bridge::wallNowUs();
  s.tick = k;
  s.physical_drones = core_->fleet().size();
  s.drones_in_failsafe = core_->fleet().dronesInFailsafe();
  const double wall_s = (bridge::monoNowNs() - start_wall_ns_) * 1e-9;
  s.realtime_factor = wall_s > 0 ? static_cast<float>(t_s / wall_s) : 0.f;
  s.tick_cost_mean_us = static_cast<float>(tick_cost_us_.mean());
  s.tick_cost_max_us = static_cast<float>(tick_cost_us_.max());
  s.commands_applied = core_->commandsApplied();
  s.commands_rejected = core_->commandsRejected();
  s.barrier_timeouts = core_->barrierTimeouts();
  const SequenceCounts cmds = core_->commandCounts();
  s.commands_lost = cmds.lost;
  s.commands_late = cmds.late;
  s.commands_duplicate = cmds.duplicate;
  s.msgs_rejected = bus_->counters().rejectedTotal();
  s.msgs_sent = bus_->counters().sent + 1;  // this status message included
  s.msgs_publish_failed = bus_->counters().publish_failed;
  s.tick_cost_p99_us = static_cast<float>(tick_cost_us_.percentile(0.99));
  s.tick_late_p50_us = static_cast<float>(tick_late_us_.percentile(0.5));
  s.tick_late_p99_us = static_cast<float>(tick_late_us_.percentile(0.99));
  s.tick_late_max_us = static_cast<float>(tick_late_us_.max());
  s.ticks_overrun = ticks_overrun_;
  const Histogram& lat = latency_->latency_us();
  s.cmd_latency_p50_us = static_cast<float>(lat.percentile(0.5));
  s.cmd_latency_p99_us = static_cast<float>(lat.percentile(0.99));
  s.cmd_latency_max_us = static_cast<float>(lat.max());
  s.cmd_latency_samples = lat.count();
  s.realtime = realtime_;
  bus_->publish(bridge::kSimStatusChannel, s);
  last_publish_wall_ns_ = bridge::monoNowNs();
}

void SimNode::heartbeatIfQuiet(int64_t k, double t_s) {
  if (bridge::monoNowNs() - last_publish_wall_ns_ >= kHeartbeatNs) publishSimStatus(k, t_s);
}

bool SimNode::waitForAgents() {
  const swarmmsg::run_info_t info = toRunInfo(spec_, world_path_, core_->airframe().body_radius_m);
  const int64_t deadline = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.start_timeout_s * 1e9);
  int64_t next_info = 0;
  while (bridge::monoNowNs() < deadline && !bridge::stopRequested()) {
    if (bridge::monoNowNs() >= next_info) {
      bus_->publish(bridge::kRunInfoChannel, info);
      next_info = bridge::monoNowNs() + 1'000'000'000;
    }
    publishSimStatus(0, 0);
    bus_->handleUntil(bridge::monoNowNs() + kHeartbeatNs, [] { return bridge::stopRequested(); });
    if ((!recorder_ || recorder_->heard) && core_->allReady()) return true;
  }
  if (recorder_ && !recorder_->heard) {
    std::cerr << "swarm-sim: the recorder did not answer within " << spec_.timing.start_timeout_s
              << " s; starting without waiting for it (the log may fall behind)\n";
    recorder_->live = false;
  }
  for (int id : core_->dropUnready())
    std::cerr << "swarm-sim: agent " << id << " not ready after " << spec_.timing.start_timeout_s
              << " s; starting without it\n";
  return !bridge::stopRequested();
}

void SimNode::publishTick(int64_t k, double t_s, bool running) {
  // The end-of-run tick carries no data, so no agent computes a step for it:
  // every agent's last step is the same in every run.
  for (int i = 0; running && i < core_->fleet().size(); ++i) {
    core_->sense(i, sense_);
    toSenseMsg(sense_, sense_msg_);
    bus_->publish(bridge::senseChannel(sense_.drone_id), sense_msg_);
    latency_->published(i, k, bridge::wallNowUs());
  }
  swarmmsg::sim_tick_t tick{};
  tick.utime = toUtime(t_s);
  tick.tick = k;
  tick.wall_utime = bridge::wallNowUs();
  tick.dt_control_us = static_cast<int32_t>(std::lround(spec_.timing.dt_control_s * 1e6));
  tick.lockstep = spec_.lockstep ? 1 : 0;
  tick.running = running ? 1 : 0;
  bus_->publish(bridge::kTickChannel, tick);
  last_publish_wall_ns_ = bridge::monoNowNs();
}

void SimNode::lockstepBarrier(int64_t k, double t_s) {
  auto agents_in = [&]() { return core_->agentsIn(k); };
  auto all_in = [&]() { return agents_in() && recorderHolds(k); };
  const int64_t deadline = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.lockstep_timeout_s * 1e9);
  while (!all_in() && !bridge::stopRequested()) {
    const int64_t now = bridge::monoNowNs();
    if (now >= deadline) break;
    bus_->handleUntil(std::min(deadline, now + kHeartbeatNs), [&] { return all_in() || bridge::stopRequested(); });
    heartbeatIfQuiet(k, t_s);
  }
  if (all_in()) return;
  if (agents_in() && recorder_ && recorder_->live) {
    ++recorder_timeouts_;
    if (++recorder_->misses >= spec_.timing.lockstep_dead_after) {
      recorder_->live = false;
      std::cerr << "swarm-sim: the recorder did not hold tick " << k << " for " << recorder_->misses
                << " barrier timeouts: no longer waiting for it (the log may fall behind)\n";
    }
    return;
  }
  for (const simulation::SimCore::LostAgent& a : core_->barrierTimedOut(k)) {
    swarmmsg::sim_event_t ev{};
    ev.utime = toUtime(t_s);
    ev.tick = k;
    ev.kind = swarmmsg::sim_event_t::KIND_AGENT_LOST;
    ev.drone_id = a.id;
    ev.value = a.misses * spec_.timing.lockstep_timeout_s;
    ev.detail = std::string(a.physical ? "no command" : "no pose") + " for " + std::to_string(a.misses) +
                " ticks: no longer waiting for it";
    bus_->publish(bridge::kEventChannel, ev);
    std::cerr << "swarm-sim: agent " << a.id << " lost (" << ev.detail << ")\n";
  }
}

void SimNode::publishRunEnd(int64_t k, double t_s, bool interrupted) {
  publishTick(k, t_s, false);
  swarmmsg::sim_event_t end{};
  end.utime = toUtime(t_s);
  end.tick = k;
  end.kind = swarmmsg::sim_event_t::KIND_RUN_END;
  end.detail = interrupted ? "stopped by signal" : "duration reached";
  bus_->publish(bridge::kEventChannel, end);
  // Last, so that its msgs_sent counts every message of the run: a log that
  // holds fewer lost some (swarm-timing's audit compares them).
  publishSimStatus(k, t_s);
}

void SimNode::publishEvents(int64_t k, double t_s) {
  for (const auto& e : events_) {
    bus_->publish(bridge::kEventChannel, toEventMsg(e, k, t_s));
    if (opt_.verbose || e.kind == simulation::FleetEvent::Kind::CollisionObstacle ||
        e.kind == simulation::FleetEvent::Kind::CollisionDrone)
      std::cerr << "swarm-sim: t=" << t_s << " drone " << e.drone_id << ": " << e.detail << "\n";
  }
  events_.clear();
}

int SimNode::run() {
  std::cerr << "swarm-sim: " << spec_.name << ", " << core_->fleet().size() << " physical drones, "
            << (spec_.lockstep ? "lockstep" : "realtime") << ", " << spec_.duration_s << " s, " << realtime_ << "\n";
  if (!waitForAgents()) return 130;

  const double dt_c = spec_.timing.dt_control_s, dt_p = spec_.timing.dt_physics_s;
  const int substeps = core_->substeps();
  const int64_t ticks = core_->ticks();
  const int64_t status_every = std::max<int64_t>(1, std::llround(1.0 / dt_c));
  const int64_t info_every = std::max<int64_t>(1, std::llround(5.0 / dt_c));
  const swarmmsg::run_info_t info = toRunInfo(spec_, world_path_, core_->airframe().body_radius_m);
  start_wall_ns_ = bridge::monoNowNs();
  const int64_t dt_p_ns = static_cast<int64_t>(std::llround(dt_p * 1e9));
  const int64_t dt_c_ns = substeps * dt_p_ns;

  for (int64_t k = 0; k < ticks && !bridge::stopRequested(); ++k) {
    core_->beginTick(k);
    const double now_s = core_->t_s();
    if (k % info_every == 0) bus_->publish(bridge::kRunInfoChannel, info);
    const int64_t cost_start = bridge::monoNowNs();
    if (!spec_.lockstep) {
      const int64_t late_ns = cost_start - (start_wall_ns_ + k * dt_c_ns);
      tick_late_us_.add(late_ns > 0 ? late_ns * 1e-3 : 0.0);
      if (late_ns >= dt_c_ns) ++ticks_overrun_;
    }
    publishTick(k, now_s, true);
    double cost_us = (bridge::monoNowNs() - cost_start) * 1e-3;
    if (k % status_every == 0) publishSimStatus(k, now_s);

    if (spec_.lockstep) lockstepBarrier(k, now_s);
    for (int s = 0; s < substeps; ++s) {
      if (!spec_.lockstep) {
        // Real time: each physics step on its own wall deadline. Sleeping to
        // the deadline and then draining applies the same commands to the
        // same step as handling each on arrival (a command only acts at a
        // step), with one wake-up per step instead of one per command; and a
        // simulator that is behind still takes its commands.
        bridge::sleepUntilMono(start_wall_ns_ + (k * substeps + s + 1) * dt_p_ns);
        bus_->drain();
      }
      const int64_t c0 = bridge::monoNowNs();
      core_->physicsStep(s, events_);
      cost_us += (bridge::monoNowNs() - c0) * 1e-3;
    }
    const int64_t c1 = bridge::monoNowNs();
    core_->endTick(events_);
    cost_us += (bridge::monoNowNs() - c1) * 1e-3;
    tick_cost_us_.add(cost_us);
    publishEvents(k, now_s + dt_c);
  }
  const bool interrupted = bridge::stopRequested();
  // The last tick tells every agent that the run is over.
  core_->beginTick(ticks);
  const double end_s = core_->t_s();
  publishRunEnd(ticks, end_s, interrupted);
  const double wall_s = (bridge::monoNowNs() - start_wall_ns_) * 1e-9;
  std::cerr << "swarm-sim: done: " << end_s << " s simulated in " << wall_s << " s wall (x" << (end_s / wall_s)
            << "), commands applied " << core_->commandsApplied() << ", rejected " << core_->commandsRejected()
            << ", lost " << core_->commandCounts().lost << ", barrier timeouts " << core_->barrierTimeouts()
            << (recorder_ ? ", recorder timeouts " + std::to_string(recorder_timeouts_) : std::string()) << ", tick cost mean "
            << tick_cost_us_.mean() << " us, max " << tick_cost_us_.max() << " us\n";
  return interrupted ? 130 : 0;
}

}  // namespace swarm::sim
