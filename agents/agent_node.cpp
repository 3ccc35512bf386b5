#include "agent_node.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "bridge/channels.hpp"
#include "bridge/conversions.hpp"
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
  bus_ = std::make_unique<bridge::Bus>(spec_.lcm_url, bridge::ReceivePath::kDirect);
  if (!spec_.security.auth_key_file.empty()) {
    std::set<std::string> kinds(spec_.security.signed_kinds.begin(), spec_.security.signed_kinds.end());
    bus_->enableAuth(std::make_shared<bridge::Authenticator>(
                         bridge::Authenticator::readKeyFile(spec_.security.auth_key_file), 1, spec_.security.max_age_s),
                     kinds);
  }

  // A message from the simulator: the arrival of a newer tick is the time
  // base of a real-time step; any message keeps the simulator alive.
  const auto heard_sim = [this](int64_t newest_before) {
    const int64_t now = bridge::monoNowNs();
    if (loop_->newestSimTick() > newest_before) newest_arrival_ns_ = now;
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
  sim_channels_ = {brain.physical() ? bridge::senseChannel(id_) : bridge::kTickChannel};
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

bool AgentNode::waitLockstepInputs(int64_t k) {
  const int64_t give_up = bridge::monoNowNs() + static_cast<int64_t>(spec_.timing.lockstep_timeout_s * 1e9);
  while (!bridge::stopRequested() && !loop_->runEnded()) {
    if (loop_->lockstepReady(k)) return true;
    if (loop_->newestSimTick() >= k && bridge::monoNowNs() > give_up) {
      ++barrier_timeouts_;
      return true;  // go on with what we have; stale neighbours fall back to their targets
    }
    if (simLost()) return false;
    const int64_t slice_ns = static_cast<int64_t>(std::llround(spec_.timing.dt_control_s * 1e9));
    const auto ready = [&] { return bridge::stopRequested() || loop_->runEnded() || loop_->lockstepReady(k); };
    // The simulator's tick comes last (it waits for every agent's tick k-1):
    // until it is in, sleep on its channel only, so the neighbours' poses and
    // the formation's parameters of k-1 do not wake this loop one by one.
    if (loop_->newestSimTick() < k) bus_->handleUntilAny(bridge::monoNowNs() + slice_ns, sim_channels_, ready);
    else bus_->handleUntil(bridge::monoNowNs() + slice_ns, ready);
    maybeStatus(swarmmsg::agent_status_t::STATE_RUNNING);
  }
  return false;
}

void AgentNode::publishStatus(int8_t state, const std::string& detail) {
  swarmmsg::agent_status_t s{};
  s.utime = bridge::toUtime(loop_->lastComputedTick() < 0 ? 0.0 : loop_->lastComputedTick() * spec_.timing.dt_control_s);
  s.wall_utime = bridge::wallNowUs();
  s.agent_id = id_;
  s.role = static_cast<int8_t>(loop_->brain().actingRole());
  s.state = state;
  s.pid = static_cast<int32_t>(getpid());
  s.ticks = stats_.ticks;
  s.deadline_misses = stats_.deadline_misses;
  s.deadlines_skipped = stats_.deadlines_skipped;
  s.tick_rate_hz = static_cast<float>(stats_.tickRateHz());
  s.period_mean_us = static_cast<float>(stats_.period_us.mean());
  s.period_p99_us = static_cast<float>(stats_.period_us.percentile(0.99));
  s.period_max_us = static_cast<float>(stats_.period_us.max());
  s.lateness_p50_us = static_cast<float>(stats_.lateness_us.percentile(0.5));
  s.lateness_p99_us = static_cast<float>(stats_.lateness_us.percentile(0.99));
  s.lateness_max_us = static_cast<float>(stats_.lateness_us.max());
  s.compute_mean_us = static_cast<float>(stats_.compute_us.mean());
  s.compute_max_us = static_cast<float>(stats_.compute_us.max());
  const bridge::BusCounters& c = bus_->counters();
  s.msgs_received = c.received;
  s.msgs_sent = c.sent + 1;  // this status message included
  s.msgs_publish_failed = c.publish_failed;
  s.msgs_rejected = c.rejectedTotal();
  const SequenceCounts poses = loop_->neighbourPoseCounts();
  s.msgs_lost = poses.lost;
  s.msgs_late = poses.late;
  s.msgs_duplicate = poses.duplicate;
  s.barrier_timeouts = barrier_timeouts_;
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
  const int64_t period_ns = static_cast<int64_t>(std::llround(spec_.timing.dt_control_s * 1e9));
  int64_t deadline = bridge::monoNowNs();
  int64_t sim_lost_since = -1;
  int rc = 0;
  while (!bridge::stopRequested() && !loop_->runEnded()) {
    int64_t k = -1;
    int64_t wake = 0;
    if (spec_.lockstep) {
      const int64_t next = std::max(loop_->lastComputedTick() + 1, loop_->newestSimTick());
      if (!waitLockstepInputs(next)) {
        if (loop_->runEnded() || bridge::stopRequested()) break;
      } else {
        k = next;
        deadline = bridge::monoNowNs();
      }
      wake = bridge::monoNowNs();
    } else {
      bridge::sleepUntilMono(deadline);
      wake = bridge::monoNowNs();
      bus_->drain();
      // Real time: compute every period with the newest data, as an agent on
      // real hardware would; a period without new simulator data is counted.
      k = loop_->newestSimTick();
      if (k >= 0 && k <= loop_->lastComputedTick()) ++stale_inputs_;
    }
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
      if (spec_.lockstep) bus_->handleUntil(bridge::monoNowNs() + period_ns);
      else deadline += period_ns;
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
      if (spec_.lockstep) bus_->handleUntil(bridge::monoNowNs() + period_ns, [&] { return loop_->haveAffine(); });
      else deadline += period_ns;
      continue;
    }
    if (k >= 0) {
      // Time of this step: the newest data's, plus (real time) how long ago it
      // arrived, so time advances every period even without new data.
      double t = k * spec_.timing.dt_control_s;
      if (!spec_.lockstep)
        t += std::clamp((bridge::monoNowNs() - newest_arrival_ns_) * 1e-9, 0.0, 2 * spec_.timing.dt_control_s);
      publish(loop_->step(k, t, !simLost()));
      reportChanges(k);
    }
    const int64_t done = bridge::monoNowNs();
    // After an overrun the loop skips the periods already over rather than
    // bursting; LoopStats counts each of them as a miss.
    if (spec_.lockstep) stats_.recordUnpaced(wake, done);
    else deadline = stats_.recordPeriodic(deadline, wake, done, period_ns);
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
    std::cerr << "swarm-agent " << id_ << ": " << stats_.ticks << " ticks, " << stats_.deadline_misses
              << " deadline misses (" << stats_.deadlines_skipped << " periods skipped), "
              << bus_->counters().rejectedTotal() << " messages rejected, " << loop_->neighbourPoseCounts().lost << " lost, "
              << barrier_timeouts_ << " barrier timeouts\n";
  if (rc == 0 && bridge::stopRequested() && !loop_->runEnded()) rc = 130;
  return rc;
}

}  // namespace swarm::agent
