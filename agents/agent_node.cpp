#include "agent_node.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "bridge/channels.hpp"
#include "bridge/conversions.hpp"
#include "bridge/scenario_bus.hpp"
#include "dynamics/airframe.hpp"
#include "formation/stress.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::agent {
namespace {

static_assert(swarmmsg::command_t::MODE_FLY == 1, "autonomy::Outputs::command_mode is 1 when flying (brain.cpp)");

constexpr int64_t kStatusPeriodNs = 100'000'000;  // 10 Hz
constexpr int64_t kEndOfRunGraceNs = 100'000'000;  // reading what is still in flight when the run ends

}  // namespace

AgentNode::~AgentNode() = default;

AgentNode::AgentNode(const scenario::ScenarioSpec& spec, int id, const AgentOptions& opt)
    : spec_(spec), id_(id), opt_(opt) {
  const formation::StressDesign stress = formation::designStress(spec_.formation);
  const dynamics::Airframe airframe = dynamics::loadAirframeFile(spec_.airframe_path);
  loop_ = std::make_unique<autonomy::AgentLoop>(spec_, stress, airframe, id_);
  const autonomy::AgentBrain& brain = loop_->brain();
  // Before LCM starts its reader thread, which inherits the scheduling class
  // and affinity (applied later, it stayed SCHED_OTHER under --fifo).
  realtime_ = bridge::applyRealtime(opt_.realtime);
  bus_ = bridge::openScenarioBus(spec_, bridge::ReceivePath::kDirect);

  // A message from the simulator: the arrival of a newer tick is the time
  // base of a real-time step; any message keeps the simulator alive.
  const auto heard_sim = [this](int64_t newest_before) {
    const int64_t now = bridge::monoNowNs();
    if (loop_->newestSimTick() > newest_before) clock_->newestTickArrived(now);
    loop_->simHeard(now);
  };
  if (brain.physical()) {
    bus_->subscribe<swarmmsg::drone_sense_t>(
        bridge::senseChannel(id_), [this, heard_sim](const swarmmsg::drone_sense_t& m, const bridge::RxInfo&) {
          simulation::DroneSense d;
          const int64_t before = loop_->newestSimTick();
          if (!bridge::fromSenseMsg(m, d) || !loop_->onSense(d)) return false;
          heard_sim(before);
          return true;
        });
  }
  bus_->subscribe<swarmmsg::sim_tick_t>(bridge::kTickChannel,
                                        [this, heard_sim](const swarmmsg::sim_tick_t& m, const bridge::RxInfo&) {
                                          const int64_t before = loop_->newestSimTick();
                                          if (!loop_->onSimTick(m.tick, m.running != 0)) return false;
                                          heard_sim(before);
                                          return true;
                                        });
  bus_->subscribe<swarmmsg::sim_status_t>(bridge::kSimStatusChannel,
                                          [this](const swarmmsg::sim_status_t&, const bridge::RxInfo&) {
                                            loop_->simHeard(bridge::monoNowNs());
                                            return true;
                                          });
  bus_->subscribe<swarmmsg::affine_t>(bridge::kAffineChannel,
                                      [this](const swarmmsg::affine_t& m, const bridge::RxInfo&) {
                                        return loop_->onAffine(bridge::fromAffineMsg(m));
                                      });
  for (int j : brain.neighbourIds())
    bus_->subscribe<swarmmsg::agent_pose_t>(bridge::poseChannel(j),
                                            [this, j](const swarmmsg::agent_pose_t& m, const bridge::RxInfo&) {
                                              return loop_->onNeighbourPose(j, bridge::fromPoseMsg(m));
                                            });
  clock_ = makeTickClock(spec_, *loop_, *bus_, {brain.physical() ? bridge::senseChannel(id_) : bridge::kTickChannel},
                         [this] { maybeStatus(swarmmsg::agent_status_t::STATE_RUNNING); });
  std::vector<std::string> published{bridge::poseChannel(id_), bridge::statusChannel(id_), bridge::kAffineChannel};
  if (brain.physical()) published.push_back(bridge::commandChannel(id_));
  bus_->announce(published);
}

void AgentNode::reportChanges(int64_t k) {
  const std::string detail = loop_->changes(k);
  if (detail.empty()) return;
  publishStatus(swarmmsg::agent_status_t::STATE_RUNNING, detail);
  std::cerr << "swarm-agent " << id_ << ": " << detail << "\n";
}

void AgentNode::publish(const autonomy::StepMessages& m) {
  bus_->publish(bridge::poseChannel(id_), bridge::toPoseMsg(m.pose));
  if (m.has_affine) bus_->publish(bridge::kAffineChannel, bridge::toAffineMsg(m.affine));
  if (m.has_command) bus_->publish(bridge::commandChannel(id_), bridge::toCommandMsg(m.command, id_, m.command_utime));
}

void AgentNode::publishStatus(int8_t state, const std::string& detail) {
  swarmmsg::agent_status_t s{};
  s.utime = bridge::toUtime(loop_->lastComputedTick() < 0 ? 0.0 : loop_->lastComputedTick() * spec_.timing.dt_control_s);
  s.wall_utime = bridge::wallNowUs();
  s.agent_id = id_;
  s.role = static_cast<int8_t>(loop_->brain().actingRole());
  s.state = state;
  s.pid = static_cast<int32_t>(getpid());
  const LoopStats& st = clock_->stats();
  s.ticks = st.ticks;
  s.deadline_misses = st.deadline_misses;
  s.deadlines_skipped = st.deadlines_skipped;
  s.tick_rate_hz = static_cast<float>(st.tickRateHz());
  s.period_mean_us = static_cast<float>(st.period_us.mean());
  s.period_p99_us = static_cast<float>(st.period_us.percentile(0.99));
  s.period_max_us = static_cast<float>(st.period_us.max());
  s.lateness_p50_us = static_cast<float>(st.lateness_us.percentile(0.5));
  s.lateness_p99_us = static_cast<float>(st.lateness_us.percentile(0.99));
  s.lateness_max_us = static_cast<float>(st.lateness_us.max());
  s.compute_mean_us = static_cast<float>(st.compute_us.mean());
  s.compute_max_us = static_cast<float>(st.compute_us.max());
  const bridge::BusCounters& c = bus_->counters();
  s.msgs_received = c.received;
  s.msgs_sent = c.sent + 1;  // this status message included
  s.msgs_publish_failed = c.publish_failed;
  s.msgs_rejected = c.rejectedTotal();
  const SequenceCounts poses = loop_->neighbourPoseCounts();
  s.msgs_lost = poses.lost;
  s.msgs_late = poses.late;
  s.msgs_duplicate = poses.duplicate;
  s.barrier_timeouts = clock_->barrierTimeouts();
  s.stale_neighbours = loop_->staleNeighbours();
  s.detail = detail;
  bus_->publish(bridge::statusChannel(id_), s);
  last_status_ns_ = bridge::monoNowNs();
  last_state_ = state;
}

void AgentNode::maybeStatus(int8_t state) {
  if (state != last_state_ || bridge::monoNowNs() - last_status_ns_ >= kStatusPeriodNs) publishStatus(state, "");
}

int AgentNode::run() {
  const std::string& rt = realtime_;
  if (opt_.verbose)
    std::cerr << "swarm-agent " << id_ << ": " << scenario::toString(loop_->brain().configuredRole()) << ", "
              << loop_->brain().neighbourIds().size() << " neighbours, " << rt << "\n";
  // Ready: subscribed and announced. Say so until the simulator starts.
  while (!bridge::stopRequested() && loop_->newestSimTick() < 0 && !loop_->runEnded()) {
    publishStatus(swarmmsg::agent_status_t::STATE_READY, rt);
    bus_->handleUntil(bridge::monoNowNs() + kStatusPeriodNs, [&] { return bridge::stopRequested() || loop_->newestSimTick() >= 0; });
  }
  int64_t sim_lost_since = -1;
  int rc = 0;
  while (!bridge::stopRequested() && !loop_->runEnded()) {
    const TickClock::Tick tick = clock_->next();
    const int64_t k = tick.k;
    if (spec_.lockstep && k < 0 && (loop_->runEnded() || bridge::stopRequested())) break;
    // The simulator is gone: stop commanding, report, and exit if it stays away.
    if (simLost()) {
      if (sim_lost_since < 0) {
        sim_lost_since = bridge::monoNowNs();
        const int64_t silent_ms = (sim_lost_since - loop_->lastSimHeardNs()) / 1'000'000;
        const std::string detail =
            "no simulator data for " + std::to_string(silent_ms) + " ms: not commanding";
        publishStatus(swarmmsg::agent_status_t::STATE_SIM_LOST, detail);
        std::cerr << "swarm-agent " << id_ << ": simulator lost (" << detail << ")\n";
      }
      if (bridge::monoNowNs() - sim_lost_since > static_cast<int64_t>(spec_.timing.sim_lost_exit_s * 1e9)) {
        rc = 3;
        break;
      }
      clock_->idle(nullptr);
      continue;
    }
    if (sim_lost_since >= 0) {
      const std::string detail = "simulator data again after " +
                                 std::to_string((bridge::monoNowNs() - sim_lost_since) / 1'000'000) +
                                 " ms without: commanding";
      publishStatus(swarmmsg::agent_status_t::STATE_RUNNING, detail);
      std::cerr << "swarm-agent " << id_ << ": " << detail << "\n";
      sim_lost_since = -1;
    }
    if (k >= 0 && loop_->listeningForFormation(k)) {
      // A pilot restarted mid-run listens before its first step, so that it
      // joins a formation a successor already flies (brain: first step with
      // foreign parameters -> leader) instead of splitting it.
      clock_->idle([&] { return loop_->haveAffine(); });
      continue;
    }
    if (k >= 0) {
      publish(loop_->step(k, clock_->stepTime(k), !simLost()));
      reportChanges(k);
    }
    clock_->stepDone(tick.wake_ns, bridge::monoNowNs());
    maybeStatus(swarmmsg::agent_status_t::STATE_RUNNING);
  }
  // The neighbours' last poses may still be on the way (a reordering link
  // holds some back): read them before the final counts, so that a pose that
  // arrives after a later one is counted late, as it is, and not lost.
  if (loop_->runEnded() && !bridge::stopRequested())
    bus_->handleUntil(bridge::monoNowNs() + kEndOfRunGraceNs, [] { return bridge::stopRequested(); });
  publishStatus(swarmmsg::agent_status_t::STATE_DONE,
                rc == 3 ? "simulator lost" : (loop_->runEnded() ? "run ended" : "stopped by signal"));
  if (opt_.verbose || rc != 0)
    std::cerr << "swarm-agent " << id_ << ": " << clock_->stats().ticks << " ticks, " << clock_->stats().deadline_misses
              << " deadline misses (" << clock_->stats().deadlines_skipped << " periods skipped), "
              << clock_->staleInputs() << " periods without new simulator data, " << bus_->counters().rejectedTotal()
              << " messages rejected, " << loop_->neighbourPoseCounts().lost << " lost, " << clock_->barrierTimeouts()
              << " barrier timeouts\n";
  if (rc == 0 && bridge::stopRequested() && !loop_->runEnded()) rc = 130;
  return rc;
}

}  // namespace swarm::agent
