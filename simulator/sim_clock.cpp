#include "sim_clock.hpp"

#include <cmath>

#include "bridge/runtime.hpp"

namespace swarm::sim {
namespace {

class LockstepSimClock : public SimClock {
 public:
  explicit LockstepSimClock(std::function<void(int64_t)> barrier) : barrier_(std::move(barrier)) {}
  void tickStarts(int64_t, int64_t) override {}
  void tickPublished(int64_t k) override { barrier_(k); }
  void awaitPhysicsStep(int64_t) override {}

 private:
  const std::function<void(int64_t)> barrier_;
};

class SteadySimClock : public SimClock {
 public:
  SteadySimClock(const scenario::ScenarioSpec& spec, int substeps, bridge::Bus& bus)
      : physics_ns_(static_cast<int64_t>(std::llround(spec.timing.dt_physics_s * 1e9))),
        control_ns_(substeps * physics_ns_),
        bus_(bus) {}

  void tickStarts(int64_t k, int64_t now_ns) override {
    const int64_t late_ns = now_ns - (start_ns_ + k * control_ns_);
    tick_late_us_.add(late_ns > 0 ? late_ns * 1e-3 : 0.0);
    if (late_ns >= control_ns_) ++ticks_overrun_;
  }
  void tickPublished(int64_t) override {}
  void awaitPhysicsStep(int64_t step) override {
    bridge::sleepUntilMono(start_ns_ + (step + 1) * physics_ns_);
    bus_.drain();
  }

 private:
  const int64_t physics_ns_, control_ns_;
  bridge::Bus& bus_;
};

}  // namespace

std::unique_ptr<SimClock> makeSimClock(const scenario::ScenarioSpec& spec, int substeps, bridge::Bus& bus,
                                       std::function<void(int64_t)> barrier) {
  if (spec.lockstep) return std::make_unique<LockstepSimClock>(std::move(barrier));
  return std::make_unique<SteadySimClock>(spec, substeps, bus);
}

}  // namespace swarm::sim
