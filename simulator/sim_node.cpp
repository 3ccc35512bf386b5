#include "sim_node.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "bridge/channels.hpp"
#include "bridge/conversions.hpp"
#include "bridge/scenario_bus.hpp"
#include "dynamics/airframe.hpp"
#include "sim_status.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "world/world_spec.hpp"

namespace swarm::sim {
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

  bus_ = bridge::openScenarioBus(spec_, bridge::ReceivePath::kDirect);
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
    recorder_.emplace(spec_.timing.lockstep_dead_after);
    bus_->subscribe<swarmmsg::recorder_ack_t>(bridge::kRecorderChannel,
                                              [this](const swarmmsg::recorder_ack_t& m, const bridge::RxInfo&) {
                                                recorder_->onAck(m);
                                                return true;
                                              });
  }
  for (int id : spec_.allIds())
    bus_->subscribe<swarmmsg::agent_status_t>(bridge::statusChannel(id),
                                              [this](const swarmmsg::agent_status_t& m, const bridge::RxInfo& rx) {
                                                if (m.state == swarmmsg::agent_status_t::STATE_READY ||
                                                    m.state == swarmmsg::agent_status_t::STATE_RUNNING)
                                                  core_->markReady(m.agent_id);
                                                return bridge::channelId(rx.channel) == m.agent_id;
                                              });
  bus_->announce(published);
  clock_ = makeSimClock(spec_, core_->substeps(), *bus_, [this](int64_t k) { lockstepBarrier(k, core_->t_s()); });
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
  const simulation::SimCore::Submitted r = core_->submit(*id, bridge::fromCommandMsg(m));
  if (!r.check.accepted) {
    if (opt_.verbose) std::cerr << "swarm-sim: rejected command for drone " << *id << ": " << r.check.reason << "\n";
    return;
  }
  latency_->answered(core_->fleet().indexOf(*id), m.tick, rx.recv_utime);
  if (r.rejoined) publishRejoined(*id);
}

bool SimNode::onVirtualPose(const swarmmsg::agent_pose_t& m, const bridge::RxInfo&) {
  // The Bus has refused a pose whose id differs from its channel or whose numbers are not finite.
  bool rejoined = false;
  if (!core_->virtualPose(m.agent_id, m.tick, m.seq, &rejoined)) return false;
  if (rejoined) publishRejoined(m.agent_id);
  return true;
}

void SimNode::publishRejoined(int id) {
  bus_->publish(bridge::kEventChannel, bridge::toAgentRejoinedEvent(id, core_->tick(), core_->t_s()));
}

void SimNode::publishSimStatus(int64_t k, double t_s) {
  const SimFigures f{tick_cost_us_, *clock_, *latency_, bus_->counters(),
                     (bridge::monoNowNs() - clock_->startNs()) * 1e-9, bridge::wallNowUs(), realtime_};
  bus_->publish(bridge::kSimStatusChannel, simStatus(*core_, k, t_s, f));
  last_publish_wall_ns_ = bridge::monoNowNs();
}

bool SimNode::waitForAgents() {
  const swarmmsg::run_info_t info = bridge::toRunInfo(spec_, world_path_, core_->airframe().body_radius_m);
  const int64_t deadline = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.start_timeout_s * 1e9);
  int64_t next_info = 0;
  while (bridge::monoNowNs() < deadline && !bridge::stopRequested()) {
    if (bridge::monoNowNs() >= next_info) {
      bus_->publish(bridge::kRunInfoChannel, info);
      next_info = bridge::monoNowNs() + 1'000'000'000;
    }
    publishSimStatus(0, 0);
    bus_->handleUntil(bridge::monoNowNs() + kHeartbeatNs, [] { return bridge::stopRequested(); });
    if ((!recorder_ || recorder_->heard()) && core_->allReady()) return true;
  }
  if (recorder_ && !recorder_->heard()) {
    std::cerr << "swarm-sim: the recorder did not answer within " << spec_.timing.start_timeout_s
              << " s; starting without waiting for it (the log may fall behind)\n";
    recorder_->giveUp();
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
    bridge::toSenseMsg(sense_, sense_msg_);
    bus_->publish(bridge::senseChannel(sense_.drone_id), sense_msg_);
    latency_->published(i, k, bridge::wallNowUs());
  }
  bus_->publish(bridge::kTickChannel,
                bridge::toTickMsg(k, t_s, bridge::wallNowUs(), spec_.timing.dt_control_s, spec_.lockstep, running));
  last_publish_wall_ns_ = bridge::monoNowNs();
}

void SimNode::lockstepBarrier(int64_t k, double t_s) {
  auto agents_in = [&]() { return core_->agentsIn(k); };
  auto all_in = [&]() { return agents_in() && (!recorder_ || recorder_->holds(k, *core_)); };
  const int64_t deadline = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.lockstep_timeout_s * 1e9);
  while (!all_in() && !bridge::stopRequested()) {
    const int64_t now = bridge::monoNowNs();
    if (now >= deadline) break;
    bus_->handleUntil(std::min(deadline, now + kHeartbeatNs), [&] { return all_in() || bridge::stopRequested(); });
    if (bridge::monoNowNs() - last_publish_wall_ns_ >= kHeartbeatNs) publishSimStatus(k, t_s);  // a heartbeat
  }
  if (all_in()) return;
  if (agents_in() && recorder_ && recorder_->live()) {
    if (recorder_->timedOut())
      std::cerr << "swarm-sim: the recorder did not hold tick " << k << " for " << spec_.timing.lockstep_dead_after
                << " barrier timeouts: no longer waiting for it (the log may fall behind)\n";
    return;
  }
  for (const simulation::SimCore::LostAgent& a : core_->barrierTimedOut(k)) {
    const swarmmsg::sim_event_t ev = bridge::toAgentLostEvent(a, k, t_s, spec_.timing.lockstep_timeout_s);
    bus_->publish(bridge::kEventChannel, ev);
    std::cerr << "swarm-sim: agent " << a.id << " lost (" << ev.detail << ")\n";
  }
}

void SimNode::publishRunEnd(int64_t k, double t_s, bool interrupted) {
  publishTick(k, t_s, false);
  bus_->publish(bridge::kEventChannel, bridge::toRunEndEvent(k, t_s, interrupted));
  // Last, so that its msgs_sent counts every message of the run: a log that
  // holds fewer lost some (swarm-timing's audit compares them).
  publishSimStatus(k, t_s);
}

void SimNode::publishEvents(int64_t k, double t_s) {
  for (const auto& e : events_) {
    bus_->publish(bridge::kEventChannel, bridge::toEventMsg(e, k, t_s));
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

  const double dt_c = spec_.timing.dt_control_s;
  const int substeps = core_->substeps();
  const int64_t ticks = core_->ticks();
  const int64_t status_every = std::max<int64_t>(1, std::llround(1.0 / dt_c));
  const int64_t info_every = std::max<int64_t>(1, std::llround(5.0 / dt_c));
  const swarmmsg::run_info_t info = bridge::toRunInfo(spec_, world_path_, core_->airframe().body_radius_m);
  clock_->start(bridge::monoNowNs());

  for (int64_t k = 0; k < ticks && !bridge::stopRequested(); ++k) {
    core_->beginTick(k);
    const double now_s = core_->t_s();
    if (k % info_every == 0) bus_->publish(bridge::kRunInfoChannel, info);
    const int64_t cost_start = bridge::monoNowNs();
    clock_->tickStarts(k, cost_start);
    publishTick(k, now_s, true);
    double cost_us = (bridge::monoNowNs() - cost_start) * 1e-3;
    if (k % status_every == 0) publishSimStatus(k, now_s);
    clock_->tickPublished(k);
    for (int s = 0; s < substeps; ++s) {
      clock_->awaitPhysicsStep(k * substeps + s);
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
  const double wall_s = (bridge::monoNowNs() - clock_->startNs()) * 1e-9;
  std::cerr << "swarm-sim: done: " << end_s << " s simulated in " << wall_s << " s wall (x" << (end_s / wall_s)
            << "), commands applied " << core_->commandsApplied() << ", rejected " << core_->commandsRejected()
            << ", lost " << core_->commandCounts().lost << ", barrier timeouts " << core_->barrierTimeouts()
            << (recorder_ ? ", recorder timeouts " + std::to_string(recorder_->timeouts()) : std::string()) << ", tick cost mean "
            << tick_cost_us_.mean() << " us, max " << tick_cost_us_.max() << " us\n";
  return interrupted ? 130 : 0;
}

}  // namespace swarm::sim
