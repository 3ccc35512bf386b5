#include "sim_node.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "bridge/channels.hpp"
#include "dynamics/airframe.hpp"
#include "messages.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"
#include "world/world_spec.hpp"

namespace swarm::sim {
namespace {
constexpr int64_t kHeartbeatNs = 50'000'000;  // agents call the simulator lost after 100 ms of silence
}

SimNode::SimNode(const scenario::ScenarioSpec& spec, const SimOptions& opt) : spec_(spec), opt_(opt) {
  // Scheduling and affinity are per thread on Linux and threads inherit them
  // when created: apply them before the bus starts LCM's reader thread, so
  // that the thread which receives every command runs with the same policy.
  realtime_ = bridge::applyRealtime(opt_.realtime);
  airframe_ = dynamics::loadAirframeFile(spec_.airframe_path);
  const world::WorldSpec wspec = world::loadWorldFile(spec_.world_path);
  world_ = std::make_shared<world::World>(world::World::build(wspec));
  world_path_ = chooseWorldPath();

  std::vector<std::pair<int, Eigen::Vector3d>> starts;
  for (int id : spec_.physicalIds()) starts.emplace_back(id, spec_.start_positions[static_cast<size_t>(id - 1)]);
  simulation::FleetConfig fc;
  fc.dt_control_s = spec_.timing.dt_control_s;
  fc.command_timeout_s = spec_.timing.command_timeout_s;
  fc.failsafe_land_after_s = spec_.timing.failsafe_land_after_s;
  fc.detect_range_m = spec_.sensor.max_range_m;
  fc.disturbance.max_force_N = spec_.disturbance.max_force_N;
  fc.disturbance.period_s = spec_.disturbance.period_s;
  fc.disturbance.horizontal_only = spec_.formation.dimension == 2;
  fc.planar = spec_.formation.dimension == 2;
  fc.seed = spec_.seed;
  fleet_ = std::make_unique<simulation::Fleet>(fc, airframe_, starts, world_, spec_.sensor);
  latency_ = std::make_unique<CommandLatency>(fleet_->size());

  for (int id : spec_.allIds()) {
    AgentTrack t;
    t.id = id;
    t.physical = spec_.isPhysical(id);
    agents_[id] = t;
  }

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
  world_->saveBt(path);
  return path;
}

void SimNode::onCommand(const swarmmsg::command_t& m, const bridge::RxInfo& rx) {
  const auto id = bridge::channelId(rx.channel);
  if (!id || *id != m.drone_id) {
    ++commands_rejected_;
    if (opt_.verbose) std::cerr << "swarm-sim: command on " << rx.channel << " claims id " << m.drone_id << "\n";
    return;
  }
  auto it = agents_.find(*id);
  const simulation::CommandCheck c = fleet_->submit(*id, fromCommandMsg(m), now_tick_, now_s_);
  // Sequence numbers of accepted commands and of those refused for being
  // older than one already applied (late or repeated): a command overtaken by
  // a later one is late, not lost. (A forged jump is another sender: the
  // tracker does not count it lost.)
  const bool older = it != agents_.end() && m.tick <= it->second.cmd_tick;
  if (it != agents_.end() && (c.accepted || older)) it->second.cmd_seqs.observe(m.seq, m.tick);
  if (!c.accepted) {
    ++commands_rejected_;
    if (opt_.verbose) std::cerr << "swarm-sim: rejected command for drone " << *id << ": " << c.reason << "\n";
    return;
  }
  ++commands_applied_;
  latency_->answered(fleet_->indexOf(*id), m.tick, rx.recv_utime);
  if (it == agents_.end()) return;
  AgentTrack& a = it->second;
  answered(a, m.tick);
}

bool SimNode::onVirtualPose(const swarmmsg::agent_pose_t& m, const bridge::RxInfo& rx) {
  // The same acceptance as an agent's for its neighbours' poses (agent_node.cpp).
  auto it = agents_.find(m.agent_id);
  if (bridge::channelId(rx.channel) != m.agent_id || it == agents_.end() || it->second.physical) return false;
  auto finite = [](const double (&v)[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  if (!finite(m.p_W) || !finite(m.v_W) || !finite(m.v_cmd_W) || !finite(m.a_W)) return false;
  AgentTrack& a = it->second;
  if (a.pose_seq >= 0 && (m.tick < a.pose_tick || (m.tick == a.pose_tick && m.seq <= a.pose_seq)))
    return false;  // stale, duplicated or replayed
  a.pose_tick = m.tick;
  a.pose_seq = m.seq;
  answered(a, m.tick);
  return true;
}

void SimNode::answered(AgentTrack& a, int64_t tick) {
  a.cmd_tick = std::max(a.cmd_tick, tick);
  a.misses = 0;
  if (!a.live) {
    a.live = true;
    simulation::FleetEvent e{simulation::FleetEvent::Kind::CommandResumed, a.id};
    e.detail = "agent rejoined the lockstep barrier";
    swarmmsg::sim_event_t ev = toEventMsg(e, now_tick_, now_s_);
    ev.kind = swarmmsg::sim_event_t::KIND_AGENT_REJOINED;
    bus_->publish(bridge::kEventChannel, ev);
  }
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
  for (const auto& [id, a] : agents_) {
    if (a.cmd_tick < k) continue;  // not answered here either (timed out or lost)
    const auto it = recorder_->answered.find(id);
    if (it == recorder_->answered.end() || it->second < k) return false;
  }
  return true;
}

void SimNode::onStatus(const swarmmsg::agent_status_t& m, const bridge::RxInfo&) {
  auto it = agents_.find(m.agent_id);
  if (it == agents_.end()) return;
  if (m.state == swarmmsg::agent_status_t::STATE_READY || m.state == swarmmsg::agent_status_t::STATE_RUNNING)
    it->second.ready = true;
}

SequenceCounts SimNode::commandCounts() const {
  SequenceCounts total;
  for (const auto& [id, a] : agents_) total += a.cmd_seqs.counts();
  return total;
}

void SimNode::publishSimStatus(int64_t k, double t_s) {
  swarmmsg::sim_status_t s{};
  s.utime = toUtime(t_s);
  s.wall_utime = bridge::wallNowUs();
  s.tick = k;
  s.physical_drones = fleet_->size();
  s.drones_in_failsafe = fleet_->dronesInFailsafe();
  const double wall_s = (bridge::monoNowNs() - start_wall_ns_) * 1e-9;
  s.realtime_factor = wall_s > 0 ? static_cast<float>(t_s / wall_s) : 0.f;
  s.tick_cost_mean_us = static_cast<float>(tick_cost_us_.mean());
  s.tick_cost_max_us = static_cast<float>(tick_cost_us_.max());
  s.commands_applied = commands_applied_;
  s.commands_rejected = commands_rejected_;
  s.barrier_timeouts = barrier_timeouts_;
  const SequenceCounts cmds = commandCounts();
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
  const swarmmsg::run_info_t info = toRunInfo(spec_, world_path_, airframe_.body_radius_m);
  const int64_t deadline = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.start_timeout_s * 1e9);
  int64_t next_info = 0;
  while (bridge::monoNowNs() < deadline && !bridge::stopRequested()) {
    if (bridge::monoNowNs() >= next_info) {
      bus_->publish(bridge::kRunInfoChannel, info);
      next_info = bridge::monoNowNs() + 1'000'000'000;
    }
    publishSimStatus(0, 0);
    bus_->handleUntil(bridge::monoNowNs() + kHeartbeatNs, [] { return bridge::stopRequested(); });
    bool all = !recorder_ || recorder_->heard;
    for (const auto& kv : agents_) all &= kv.second.ready;
    if (all) return true;
  }
  if (recorder_ && !recorder_->heard) {
    std::cerr << "swarm-sim: the recorder did not answer within " << spec_.timing.start_timeout_s
              << " s; starting without waiting for it (the log may fall behind)\n";
    recorder_->live = false;
  }
  for (auto& kv : agents_)
    if (!kv.second.ready) {
      std::cerr << "swarm-sim: agent " << kv.first << " not ready after " << spec_.timing.start_timeout_s
                << " s; starting without it\n";
      kv.second.live = false;
    }
  return !bridge::stopRequested();
}

void SimNode::publishTick(int64_t k, double t_s, bool running) {
  // The end-of-run tick carries no data, so no agent computes a step for it:
  // every agent's last step is the same in every run.
  for (int i = 0; running && i < fleet_->size(); ++i) {
    const simulation::DroneView v = fleet_->view(i);
    sense_msg_.utime = toUtime(t_s);
    sense_msg_.tick = k;
    sense_msg_.drone_id = v.id;
    sense_msg_.state = toStateMsg(v, k, t_s);
    fleet_->sense(i, beams_);
    fleet_->nearby(i, nearby_);
    toRangeMsg(v.id, k, t_s, v.state.p_W, fleet_->sensorSpec(), beams_, nearby_, fleet_->sensorSpec().max_range_m,
               sense_msg_.scan);
    bus_->publish(bridge::senseChannel(v.id), sense_msg_);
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
  auto agents_in = [&]() {
    for (const auto& kv : agents_) {
      const AgentTrack& a = kv.second;
      if (a.live && a.cmd_tick < k) return false;
    }
    return true;
  };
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
  for (auto& kv : agents_) {
    AgentTrack& a = kv.second;
    if (!a.live || a.cmd_tick >= k) continue;
    ++barrier_timeouts_;
    if (++a.misses >= spec_.timing.lockstep_dead_after) {
      a.live = false;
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
  std::cerr << "swarm-sim: " << spec_.name << ", " << fleet_->size() << " physical drones, "
            << (spec_.lockstep ? "lockstep" : "realtime") << ", " << spec_.duration_s << " s, " << realtime_ << "\n";
  if (!waitForAgents()) return 130;

  const double dt_c = spec_.timing.dt_control_s, dt_p = spec_.timing.dt_physics_s;
  const int substeps = std::max(1, static_cast<int>(std::lround(dt_c / dt_p)));
  const int64_t ticks = static_cast<int64_t>(std::llround(spec_.duration_s / dt_c));
  const int64_t status_every = std::max<int64_t>(1, std::llround(1.0 / dt_c));
  const int64_t info_every = std::max<int64_t>(1, std::llround(5.0 / dt_c));
  const swarmmsg::run_info_t info = toRunInfo(spec_, world_path_, airframe_.body_radius_m);
  start_wall_ns_ = bridge::monoNowNs();
  const int64_t dt_p_ns = static_cast<int64_t>(std::llround(dt_p * 1e9));
  const int64_t dt_c_ns = substeps * dt_p_ns;

  for (int64_t k = 0; k < ticks && !bridge::stopRequested(); ++k) {
    now_tick_ = k;
    now_s_ = k * dt_c;
    if (k % info_every == 0) bus_->publish(bridge::kRunInfoChannel, info);
    const int64_t cost_start = bridge::monoNowNs();
    if (!spec_.lockstep) {
      const int64_t late_ns = cost_start - (start_wall_ns_ + k * dt_c_ns);
      tick_late_us_.add(late_ns > 0 ? late_ns * 1e-3 : 0.0);
      if (late_ns >= dt_c_ns) ++ticks_overrun_;
    }
    publishTick(k, now_s_, true);
    double cost_us = (bridge::monoNowNs() - cost_start) * 1e-3;
    if (k % status_every == 0) publishSimStatus(k, now_s_);

    if (spec_.lockstep) lockstepBarrier(k, now_s_);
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
      fleet_->step(now_s_ + s * dt_p, dt_p, events_);
      cost_us += (bridge::monoNowNs() - c0) * 1e-3;
    }
    const int64_t c1 = bridge::monoNowNs();
    fleet_->endTick(now_s_ + dt_c, events_);
    cost_us += (bridge::monoNowNs() - c1) * 1e-3;
    tick_cost_us_.add(cost_us);
    publishEvents(k, now_s_ + dt_c);
  }
  const bool interrupted = bridge::stopRequested();
  // The last tick tells every agent that the run is over.
  now_tick_ = ticks;
  now_s_ = ticks * dt_c;
  publishRunEnd(ticks, now_s_, interrupted);
  const double wall_s = (bridge::monoNowNs() - start_wall_ns_) * 1e-9;
  std::cerr << "swarm-sim: done: " << now_s_ << " s simulated in " << wall_s << " s wall (x" << (now_s_ / wall_s)
            << "), commands applied " << commands_applied_ << ", rejected " << commands_rejected_ << ", lost "
            << commandCounts().lost << ", barrier timeouts " << barrier_timeouts_
            << (recorder_ ? ", recorder timeouts " + std::to_string(recorder_timeouts_) : std::string()) << ", tick cost mean "
            << tick_cost_us_.mean() << " us, max " << tick_cost_us_.max() << " us\n";
  return interrupted ? 130 : 0;
}

}  // namespace swarm::sim
