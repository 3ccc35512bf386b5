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
#include "sim_node.hpp"
#include "world/world_spec.hpp"

namespace {

constexpr const char* kTarget = "fuzz_sim";

struct Shared {
  swarm::scenario::ScenarioSpec spec;
  std::shared_ptr<const swarm::world::World> world;  // built once
};

const Shared& shared() {
  static const Shared s = [] {
    swarm::scenario::LoadOptions lo;
    lo.lcm_url = "memq://";
    Shared out;
    out.spec = swarm::scenario::loadScenario(swarm::fuzz::repo("config/scenarios/paper_free_space.yaml"), lo);
    out.world = std::make_shared<swarm::world::World>(
        swarm::world::World::build(swarm::world::loadWorldFile(out.spec.world_path)));
    return out;
  }();
  return s;
}

// A fresh node per input: its own fleet (every drone in the air, so commands
// matter at once), counters and agent table.
std::unique_ptr<swarm::sim::SimNode> freshNode() {
  const Shared& sh = shared();
  auto starts = swarm::simulation::fleetStarts(sh.spec);
  for (auto& [id, p] : starts) p.z() = 2.0;
  auto core = std::make_unique<swarm::simulation::SimCore>(sh.spec, sh.world, starts);
  return std::make_unique<swarm::sim::SimNode>(sh.spec, swarm::sim::SimOptions{}, std::move(core));
}

void checkPhysics(const swarm::simulation::SimCore& core) {
  const swarm::simulation::Fleet& f = core.fleet();
  for (int i = 0; i < f.size(); ++i) {
    const swarm::simulation::DroneView v = f.view(i);
    SWARM_FUZZ_CHECK(v.state.allFinite(), "drone " + std::to_string(v.id) + ": non-finite state");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace b = swarm::bridge;
  const std::unique_ptr<swarm::sim::SimNode> node = freshNode();
  swarm::simulation::SimCore& core = node->core();
  b::Bus& bus = node->bus();
  const swarm::scenario::ScenarioSpec& spec = core.spec();
  swarm::fuzz::FuzzInput in(data, size);
  std::vector<std::string> heard;
  for (int id : spec.physicalIds()) heard.push_back(b::commandChannel(id));
  for (int id : spec.allIds()) heard.push_back(b::statusChannel(id));
  std::vector<swarm::simulation::FleetEvent> events;

  int64_t published = 0, commands = 0;
  for (int r = 0; r < 48 && !in.empty(); ++r) {
    // Time goes on as in the simulator's loop: physics of the ticks passed.
    for (int t = in.u8() % 4; t > 0; --t) {
      core.advance(events);
      events.clear();
      core.beginTick(core.tick() + 1);
      checkPhysics(core);
    }
    const std::string& ch = heard[in.pick(heard.size())];
    const std::vector<uint8_t> msg = swarm::fuzz::makeMessage(in, ch, core.tick());
    SWARM_FUZZ_CHECK(bus.lcm().publish(ch, msg.data(), static_cast<unsigned>(msg.size())) == 0, "publish");
    ++published;
    commands += b::channelKind(ch) == "CMD";
    bus.drain();
  }
  const b::BusCounters& c = bus.counters();
  SWARM_FUZZ_CHECK(c.received + c.rejectedTotal() == published, "a message was not counted exactly once");
  SWARM_FUZZ_CHECK(core.commandsApplied() + core.commandsRejected() <= commands, "more commands judged than received");
  for (int t = 0; t < 5; ++t) core.advance(events);
  checkPhysics(core);
  return 0;
}
