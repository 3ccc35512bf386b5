// fuzz_sim: commands and agent statuses through the real swarm-sim node
// (simulator/sim_node.cpp) over memq://: its Bus, its command handler (the
// id must match the channel), the simulator's command conversion
// (messages.cpp) and Fleet::submit, with the physics stepped between
// messages as the simulator steps it.
//
// Input: records [ticks to advance 0-3][channel][how (message_maker.hpp)][...],
// up to 48 of them. Invariants: nothing crashes (the sanitizers included);
// every message is counted once; the simulator judges no more commands than
// it received; no drone's state ever becomes non-finite, however the
// commands' numbers, ids, ticks and sequence numbers are chosen (a NaN or
// infinite setpoint that got through would show in the state at the next step).
#include <cmath>

#include "fuzz_support.hpp"
#include "message_maker.hpp"
#include "node_access.hpp"

namespace {

constexpr const char* kTarget = "fuzz_sim";

swarm::sim::SimNode& node() {
  // One node (its world and airframe are loaded once); each input gets a fresh
  // fleet, counters and agent table.
  static swarm::sim::SimNode* n = [] {
    swarm::scenario::LoadOptions lo;
    lo.lcm_url = "memq://";
    const auto spec = swarm::scenario::loadScenario(swarm::fuzz::repo("config/scenarios/paper_free_space.yaml"), lo);
    return new swarm::sim::SimNode(spec, swarm::sim::SimOptions{});
  }();
  return *n;
}

void reset(swarm::sim::SimNode& n) {
  std::vector<std::pair<int, Eigen::Vector3d>> starts;
  for (int id : n.spec_.physicalIds()) {
    Eigen::Vector3d p = n.spec_.start_positions[static_cast<size_t>(id - 1)];
    p.z() = 2.0;  // in the air: commands matter at once
    starts.emplace_back(id, p);
  }
  swarm::simulation::FleetConfig fc;
  fc.dt_control_s = n.spec_.timing.dt_control_s;
  fc.command_timeout_s = n.spec_.timing.command_timeout_s;
  fc.failsafe_land_after_s = n.spec_.timing.failsafe_land_after_s;
  fc.seed = n.spec_.seed;
  n.fleet_ = std::make_unique<swarm::simulation::Fleet>(fc, n.airframe_, starts, n.world_, n.spec_.sensor);
  for (auto& [id, a] : n.agents_) {
    a.ready = false;
    a.live = true;
    a.misses = 0;
    a.cmd_tick = -1;
    a.cmd_seqs = swarm::SequenceTracker{};
  }
  n.commands_applied_ = n.commands_rejected_ = 0;
  n.now_tick_ = 0;
  n.now_s_ = 0;
  n.bus_->mutableCounters() = swarm::bridge::BusCounters{};
  n.events_.clear();
}

void checkPhysics(swarm::sim::SimNode& n) {
  const swarm::simulation::Fleet& f = *n.fleet_;
  for (int i = 0; i < f.size(); ++i) {
    const swarm::simulation::DroneView v = f.view(i);
    SWARM_FUZZ_CHECK(v.state.allFinite(), "drone " + std::to_string(v.id) + ": non-finite state");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace b = swarm::bridge;
  swarm::sim::SimNode& n = node();
  reset(n);
  swarm::fuzz::FuzzInput in(data, size);
  std::vector<std::string> heard;
  for (int id : n.spec_.physicalIds()) heard.push_back(b::commandChannel(id));
  for (int id : n.spec_.allIds()) heard.push_back(b::statusChannel(id));
  const double dt_c = n.spec_.timing.dt_control_s, dt_p = n.spec_.timing.dt_physics_s;
  const int substeps = static_cast<int>(std::lround(dt_c / dt_p));

  int64_t published = 0, commands = 0;
  for (int r = 0; r < 48 && !in.empty(); ++r) {
    // Time goes on as in the simulator's loop: physics of the ticks passed.
    for (int t = in.u8() % 4; t > 0; --t) {
      for (int s = 0; s < substeps; ++s) n.fleet_->step(n.now_s_ + s * dt_p, dt_p, n.events_);
      n.fleet_->endTick(n.now_s_ + dt_c, n.events_);
      n.events_.clear();
      ++n.now_tick_;
      n.now_s_ = n.now_tick_ * dt_c;
      checkPhysics(n);
    }
    const std::string& ch = heard[in.pick(heard.size())];
    const std::vector<uint8_t> msg = swarm::fuzz::makeMessage(in, ch, n.now_tick_);
    SWARM_FUZZ_CHECK(n.bus_->lcm().publish(ch, msg.data(), static_cast<unsigned>(msg.size())) == 0, "publish");
    ++published;
    commands += b::channelKind(ch) == "CMD";
    n.bus_->drain();
  }
  const b::BusCounters& c = n.bus_->counters();
  SWARM_FUZZ_CHECK(c.received + c.rejectedTotal() == published, "a message was not counted exactly once");
  SWARM_FUZZ_CHECK(n.commands_applied_ + n.commands_rejected_ <= commands, "more commands judged than received");
  for (int s = 0; s < substeps * 5; ++s) n.fleet_->step(n.now_s_ + s * dt_p, dt_p, n.events_);
  checkPhysics(n);
  return 0;
}
