// fuzz_agent: messages on every channel an agent hears, through the real
// swarm-agent node (agents/agent_node.cpp) over memq://: its Bus (decode,
// structural checks), the bridge's conversions and the agent loop's checks
// of sense, tick, simulator status, affine and neighbour-pose messages; then
// one control step with whatever it accepted (AgentLoop::step, the brain,
// AgentNode::publish).
//
// Input: [agent: pilot 1, virtual leader 2 or follower 4], then records
// [channel][how (message_maker.hpp)][...] up to 48 of them.
// Invariants: nothing crashes; every message is counted once; what the agent
// publishes after the step is finite (a pose with a NaN, or a NaN or
// out-of-range command, means bad input got through to the control law).
#include <cmath>

#include "fuzz_support.hpp"
#include "message_maker.hpp"
#include "agent_node.hpp"

namespace {

constexpr const char* kTarget = "fuzz_agent";

const swarm::scenario::ScenarioSpec& spec() {
  static const swarm::scenario::ScenarioSpec s = [] {
    swarm::scenario::LoadOptions lo;
    lo.lcm_url = "memq://";
    return swarm::scenario::loadScenario(swarm::fuzz::repo("config/scenarios/paper_free_space.yaml"), lo);
  }();
  return s;
}

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace b = swarm::bridge;
  swarm::fuzz::FuzzInput in(data, size);
  const int ids[] = {1, 2, 4};
  const int id = ids[in.u8() % 3];
  swarm::agent::AgentNode node(spec(), id, swarm::agent::AgentOptions{});
  b::Bus& bus = node.bus();
  swarm::autonomy::AgentLoop& loop = node.loop();

  std::vector<std::string> heard = {b::kTickChannel, b::kSimStatusChannel, b::kAffineChannel};
  if (loop.physical()) heard.push_back(b::senseChannel(id));
  for (int j : loop.brain().neighbourIds()) heard.push_back(b::poseChannel(j));

  int64_t published = 0;
  for (int r = 0; r < 48 && !in.empty(); ++r) {
    const std::string& ch = heard[in.pick(heard.size())];
    const int64_t base = std::max<int64_t>(0, loop.newestSimTick());
    const std::vector<uint8_t> msg = swarm::fuzz::makeMessage(in, ch, base);
    SWARM_FUZZ_CHECK(bus.lcm().publish(ch, msg.data(), static_cast<unsigned>(msg.size())) == 0, "publish");
    ++published;
    bus.drain();
  }
  const b::BusCounters& c = bus.counters();
  SWARM_FUZZ_CHECK(c.received + c.rejectedTotal() == published, "a message was not counted exactly once");

  // One control step with what was accepted, as run() does.
  const int64_t k = loop.newestSimTick();
  if (k < 0 || k > (int64_t{1} << 40)) return 0;  // nothing to act on (or a tick no simulator reaches)
  const double dt = spec().timing.dt_control_s;
  const swarm::autonomy::StepMessages sent = loop.step(k, k * dt, true);
  const swarm::autonomy::Outputs& out = sent.out;
  SWARM_FUZZ_CHECK(finite3(out.p_W) && finite3(out.v_W) && finite3(out.v_cmd_W) && finite3(out.a_W),
                   "the agent would publish a non-finite pose");
  if (out.has_command) {
    SWARM_FUZZ_CHECK(std::isfinite(out.setpoint.thrust_N) && out.setpoint.q_sp_WB.coeffs().allFinite() &&
                         std::isfinite(out.setpoint.yaw_rate_sp_rad_s),
                     "the agent would publish a non-finite command");
    SWARM_FUZZ_CHECK(finite3(out.a_des_W) && finite3(out.v_des_W), "non-finite desired acceleration or velocity");
  }
  if (out.has_affine)
    SWARM_FUZZ_CHECK(out.affine.A.allFinite() && out.affine.b.allFinite(), "non-finite affine parameters");
  node.publish(sent);
  bus.drain();
  return 0;
}
