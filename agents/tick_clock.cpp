#include "tick_clock.hpp"

#include <algorithm>
#include <cmath>

#include "bridge/runtime.hpp"

namespace swarm::agent {
namespace {

int64_t periodNs(const scenario::ScenarioSpec& spec) {
  return static_cast<int64_t>(std::llround(spec.timing.dt_control_s * 1e9));
}

class LockstepClock : public TickClock {
 public:
  LockstepClock(const scenario::ScenarioSpec& spec, autonomy::AgentLoop& loop, bridge::Bus& bus,
                std::vector<std::string> sim_channels, std::function<void()> while_waiting)
      : dt_s_(spec.timing.dt_control_s),
        period_ns_(periodNs(spec)),
        timeout_ns_(static_cast<int64_t>(spec.timing.lockstep_timeout_s * 1e9)),
        loop_(loop),
        bus_(bus),
        sim_channels_(std::move(sim_channels)),
        while_waiting_(std::move(while_waiting)) {}

  Tick next() override {
    const int64_t k = std::max(loop_.lastComputedTick() + 1, loop_.newestSimTick());
    Tick t;
    if (waitInputs(k)) t.k = k;
    t.wake_ns = bridge::monoNowNs();
    return t;
  }

  double stepTime(int64_t k) const override { return k * dt_s_; }

  void stepDone(int64_t wake_ns, int64_t done_ns) override { stats_.recordUnpaced(wake_ns, done_ns); }

  void idle(const std::function<bool()>& until) override {
    if (until) bus_.handleUntil(bridge::monoNowNs() + period_ns_, until);
    else bus_.handleUntil(bridge::monoNowNs() + period_ns_);
  }

 private:
  bool waitInputs(int64_t k) {
    const int64_t give_up = bridge::monoNowNs() + timeout_ns_;
    while (!bridge::stopRequested() && !loop_.runEnded()) {
      if (loop_.lockstepReady(k)) return true;
      if (loop_.newestSimTick() >= k && bridge::monoNowNs() > give_up) {
        ++barrier_timeouts_;
        return true;  // go on with what we have; stale neighbours fall back to their targets
      }
      if (loop_.simLost(bridge::monoNowNs())) return false;
      const auto ready = [&] { return bridge::stopRequested() || loop_.runEnded() || loop_.lockstepReady(k); };
      // The simulator's tick comes last (it waits for every agent's tick k-1):
      // until it is in, sleep on its channel only, so the neighbours' poses and
      // the formation's parameters of k-1 do not wake this loop one by one.
      if (loop_.newestSimTick() < k) bus_.handleUntilAny(bridge::monoNowNs() + period_ns_, sim_channels_, ready);
      else bus_.handleUntil(bridge::monoNowNs() + period_ns_, ready);
      if (while_waiting_) while_waiting_();
    }
    return false;
  }

  const double dt_s_;
  const int64_t period_ns_, timeout_ns_;
  autonomy::AgentLoop& loop_;
  bridge::Bus& bus_;
  const std::vector<std::string> sim_channels_;
  const std::function<void()> while_waiting_;
};

class SteadyClock : public TickClock {
 public:
  SteadyClock(const scenario::ScenarioSpec& spec, autonomy::AgentLoop& loop, bridge::Bus& bus)
      : dt_s_(spec.timing.dt_control_s),
        period_ns_(periodNs(spec)),
        phase_ns_(spec.agentPhaseNs(loop.id())),
        loop_(loop),
        bus_(bus) {}

  Tick next() override {
    // The first period starts now (the simulator's first tick is in) plus
    // this agent's phase.
    if (deadline_ns_ < 0) deadline_ns_ = bridge::monoNowNs() + phase_ns_;
    bridge::sleepUntilMono(deadline_ns_);
    Tick t;
    t.wake_ns = bridge::monoNowNs();
    bus_.drain();
    // Every period computes with the newest data, as an agent on real
    // hardware would; a period without new simulator data is counted.
    t.k = loop_.newestSimTick();
    if (t.k >= 0 && t.k <= loop_.lastComputedTick()) ++stale_inputs_;
    return t;
  }

  double stepTime(int64_t k) const override {
    return k * dt_s_ + std::clamp((bridge::monoNowNs() - newest_arrival_ns_) * 1e-9, 0.0, 2 * dt_s_);
  }

  // After an overrun the loop skips the periods already over rather than
  // bursting; LoopStats counts each of them as a miss.
  void stepDone(int64_t wake_ns, int64_t done_ns) override {
    deadline_ns_ = stats_.recordPeriodic(deadline_ns_, wake_ns, done_ns, period_ns_);
  }

  void idle(const std::function<bool()>&) override { deadline_ns_ += period_ns_; }

 private:
  const double dt_s_;
  const int64_t period_ns_, phase_ns_;
  autonomy::AgentLoop& loop_;
  bridge::Bus& bus_;
  int64_t deadline_ns_ = -1;
};

}  // namespace

std::unique_ptr<TickClock> makeTickClock(const scenario::ScenarioSpec& spec, autonomy::AgentLoop& loop,
                                         bridge::Bus& bus, std::vector<std::string> sim_channels,
                                         std::function<void()> while_waiting) {
  if (spec.lockstep)
    return std::make_unique<LockstepClock>(spec, loop, bus, std::move(sim_channels), std::move(while_waiting));
  return std::make_unique<SteadyClock>(spec, loop, bus);
}

}  // namespace swarm::agent
