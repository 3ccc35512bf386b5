// The same flight two ways, bit for bit: a scenario flown in lockstep through
// the real processes (swarm-launch: swarm-sim, one swarm-agent per agent, the
// recorder, over LCM in a private network namespace) and through the
// in-process swarm (core/autonomy/in_process_swarm.hpp: the same SimCore and
// AgentLoop without a bus). Every agent's pose of every tick (position,
// velocity, commanded velocity and acceleration) and every drone's state of
// every tick (position, velocity, attitude, body rates) must be equal to the
// last bit: the processes add transport and nothing else.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "autonomy/in_process_swarm.hpp"
#include "bridge/channels.hpp"
#include "run_helpers.hpp"
#include "scenario/scenario.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"

using namespace swarm::systest;

namespace {

// One row of doubles per (agent, tick).
using Rows = std::map<int, std::map<int64_t, std::vector<double>>>;
struct Flight {
  Rows poses;   // p_W, v_W, v_cmd_W, a_W of each agent's pose
  Rows states;  // p_W, v_W, q_WB, omega_B of each physical drone's state as sent
};

std::vector<double> row(std::initializer_list<const Eigen::Vector3d*> vs) {
  std::vector<double> out;
  for (const Eigen::Vector3d* v : vs) out.insert(out.end(), v->data(), v->data() + 3);
  return out;
}

template <typename Msg>
Msg decode(const std::vector<uint8_t>& bytes) {
  Msg m;
  EXPECT_EQ(m.decode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return m;
}

Flight fromLog(const std::string& log, const swarm::scenario::ScenarioSpec& spec) {
  const auto payloads = channelPayloads(log);
  Flight f;
  const auto v3 = [](const double (&a)[3]) { return Eigen::Vector3d(a[0], a[1], a[2]); };
  for (int id : spec.allIds()) {
    const auto poses = payloads.find(swarm::bridge::poseChannel(id));
    if (poses != payloads.end())
      for (const auto& bytes : poses->second) {
        const auto m = decode<swarmmsg::agent_pose_t>(bytes);
        const Eigen::Vector3d p = v3(m.p_W), v = v3(m.v_W), vc = v3(m.v_cmd_W), a = v3(m.a_W);
        f.poses[id][m.tick] = row({&p, &v, &vc, &a});
      }
    const auto senses = payloads.find(swarm::bridge::senseChannel(id));
    if (senses != payloads.end())
      for (const auto& bytes : senses->second) {
        const auto m = decode<swarmmsg::drone_sense_t>(bytes);
        const Eigen::Vector3d p = v3(m.state.p_W), v = v3(m.state.v_W), w = v3(m.state.omega_B);
        std::vector<double> r = row({&p, &v, &w});
        r.insert(r.end(), m.state.q_WB, m.state.q_WB + 4);
        f.states[id][m.tick] = r;
      }
  }
  return f;
}

Flight inProcess(const swarm::scenario::ScenarioSpec& spec) {
  swarm::autonomy::InProcessSwarm swarm(spec);
  Flight f;
  const int64_t ticks = std::llround(spec.duration_s / spec.timing.dt_control_s);
  for (int64_t k = 0; k < ticks; ++k) {
    // The state sent at tick k is the one before tick k's physics.
    const swarm::simulation::Fleet& fleet = swarm.fleet();
    for (int i = 0; i < fleet.size(); ++i) {
      const swarm::simulation::DroneView d = fleet.view(i);
      const Eigen::Quaterniond& q = d.state.q_WB;
      std::vector<double> r = row({&d.state.p_W, &d.state.v_W, &d.state.omega_B});
      r.insert(r.end(), {q.w(), q.x(), q.y(), q.z()});
      f.states[d.id][k] = r;
    }
    swarm.step();
    for (int id : spec.allIds()) {
      const swarm::autonomy::Outputs& o = swarm.outputs(id);
      f.poses[id][k] = row({&o.p_W, &o.v_W, &o.v_cmd_W, &o.a_W});
    }
  }
  return f;
}

// Counts the (agent, tick) rows compared; fails at the first tick where any
// row differs, naming every field that does.
int64_t expectSame(const Rows& processes, const Rows& in_process, const std::string& what, int64_t ticks) {
  int64_t compared = 0;
  for (const auto& [id, by_tick] : in_process) {
    const auto it = processes.find(id);
    if (it == processes.end()) {
      ADD_FAILURE() << what << " of agent " << id << ": none in the log";
      continue;
    }
    EXPECT_EQ(static_cast<int64_t>(it->second.size()), ticks) << what << " of agent " << id << " in the log";
    for (const auto& [k, expected] : by_tick) {
      const auto got = it->second.find(k);
      if (got == it->second.end()) {
        ADD_FAILURE() << what << " of agent " << id << ", tick " << k << ": not in the log";
        return compared;
      }
      if (got->second != expected) {
        std::ostringstream msg;
        for (size_t c = 0; c < expected.size(); ++c)
          if (got->second[c] != expected[c]) {
            char buf[96];
            std::snprintf(buf, sizeof buf, " [%zu] processes %.17g, in-process %.17g;", c, got->second[c], expected[c]);
            msg << buf;
          }
        ADD_FAILURE() << what << " of agent " << id << " first differs at tick " << k << ":" << msg.str();
        return compared;
      }
      ++compared;
    }
  }
  return compared;
}

void flyBothWays(const std::string& test, const std::vector<std::string>& extra, double duration_s) {
  const std::string scenario = extra.front();
  const std::string dir = freshDir(test);
  std::vector<std::string> args = extra;
  args.insert(args.end(), {"--mode", "lockstep", "--duration", std::to_string(duration_s), "--no-report"});
  const RunResult r = runLaunch(args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // The scenario as the processes loaded it (the launcher's formation file).
  swarm::scenario::LoadOptions lo;
  for (size_t i = 1; i + 1 < extra.size(); ++i)
    if (extra[i] == "--agents") lo.agents = std::stoi(extra[i + 1]);
  lo.mode = "lockstep";
  lo.duration_s = duration_s;
  lo.formation_path = dir + "/formation.yaml";
  const swarm::scenario::ScenarioSpec spec = swarm::scenario::loadScenario(scenario, lo);
  const int64_t ticks = std::llround(spec.duration_s / spec.timing.dt_control_s);

  const Flight a = fromLog(dir + "/swarm.lcmlog", spec), b = inProcess(spec);
  const int64_t poses = expectSame(a.poses, b.poses, "pose", ticks);
  const int64_t states = expectSame(a.states, b.states, "drone state", ticks);
  EXPECT_EQ(poses, ticks * spec.numAgents());
  EXPECT_EQ(states, ticks * static_cast<int64_t>(spec.physicalIds().size()));
  std::printf("%s: %lld poses and %lld drone states of %lld ticks identical\n", test.c_str(),
              static_cast<long long>(poses), static_cast<long long>(states), static_cast<long long>(ticks));
}

}  // namespace

TEST(TwoWays, PaperSevenAgentsFlyTheSameInProcessAndOverLcm) {
  flyBothWays("two_ways_paper7", {source("config/scenarios/paper_free_space.yaml")}, 10);
}

TEST(TwoWays, ThirtyAgentGridFliesTheSameInProcessAndOverLcm) {
  flyBothWays("two_ways_grid30", {source("config/scenarios/scale_grid.yaml"), "--agents", "30"}, 10);
}
