#include "render/synth/synthetic_run.hpp"

#include <cmath>
#include <vector>

#include "bridge/channels.hpp"
#include "log_reader.hpp"
#include "render/synth/run_messages.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::render::synth {
using namespace swarm::synth;
namespace {

template <class Msg>
void put(logio::LogWriter& w, int64_t utime, const std::string& channel, const Msg& msg) {
  const std::vector<uint8_t> buf = encoded(msg);
  w.write(utime, channel, buf.data(), buf.size());
}

}  // namespace

SyntheticRun gridFormation(int n_agents, double spacing_m, double altitude_m) {
  SyntheticRun run;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n_agents))));
  for (int i = 0; i < n_agents; ++i) {
    SyntheticAgent a;
    a.id = i + 1;
    a.role = i == 0 ? swarmmsg::agent_pose_t::ROLE_PILOT
             : i == 1 ? swarmmsg::agent_pose_t::ROLE_VIRTUAL
             : i == 2 ? swarmmsg::agent_pose_t::ROLE_LEADER
                      : swarmmsg::agent_pose_t::ROLE_FOLLOWER;
    a.nominal_r = Eigen::Vector3d((i % side) * spacing_m, (i / side) * spacing_m, 0.0);
    run.agents.push_back(a);
    if (i % side + 1 < side && i + 1 < n_agents) run.edges.emplace_back(i + 1, i + 2);
    if (i + side < n_agents) run.edges.emplace_back(i + 1, i + 1 + side);
  }
  run.b0_W = Eigen::Vector3d(-0.5 * (side - 1) * spacing_m, -0.5 * (side - 1) * spacing_m, altitude_m);
  return run;
}

Eigen::Vector3d positionAt(const SyntheticRun& run, const SyntheticAgent& a, int64_t tick) {
  return a.nominal_r + run.b0_W + run.velocity_W * (static_cast<double>(tick) * run.dt_s);
}

void writeSyntheticRun(const std::string& log_path, const SyntheticRun& run) {
  logio::LogWriter w(log_path);
  const int64_t dt_us = std::llround(run.dt_s * 1e6);
  // The logger stamps receive wall time; any increasing clock will do here.
  const int64_t wall0_us = 1700000000000000;

  swarmmsg::run_info_t info{};
  info.utime = 0;
  info.scenario_name = "synthetic";
  info.scenario_path = "synthetic.yaml";
  info.world_path = run.world_path;
  info.dimension = 3;
  info.num_agents = static_cast<int32_t>(run.agents.size());
  for (const SyntheticAgent& a : run.agents) {
    info.agent_id.push_back(a.id);
    info.role.push_back(a.role);
    info.nominal.push_back({a.nominal_r.x(), a.nominal_r.y(), a.nominal_r.z()});
    info.body_radius_m.push_back(a.role == swarmmsg::agent_pose_t::ROLE_VIRTUAL ? 0.0f : a.body_radius_m);
  }
  info.num_edges = static_cast<int32_t>(run.edges.size());
  for (const auto& [i, j] : run.edges) info.edge.push_back({i, j});
  info.dt_control_s = run.dt_s;
  info.duration_s = static_cast<double>(run.ticks) * run.dt_s;
  info.tolerance_m = 0.1;
  info.altitude_m = run.b0_W.z();
  info.lockstep = 1;
  info.seed = 1;
  put(w, wall0_us, bridge::kRunInfoChannel, info);

  for (int64_t k = 0; k < run.ticks; ++k) {
    const int64_t utime = k * dt_us, wall = wall0_us + utime + 100;
    for (const SyntheticAgent& a : run.agents) {
      if (a.role == swarmmsg::agent_pose_t::ROLE_VIRTUAL) continue;
      const Eigen::Vector3d p = positionAt(run, a, k);
      const swarmmsg::drone_state_t s = flyingState(k, utime, a.id, p, run.velocity_W, 10.0f);
      swarmmsg::range_scan_t r = emptyScan(s, 2.0f);
      for (int b = 0; b < run.beams; ++b) {
        const double yaw = 2.0 * M_PI * b / run.beams;
        const Eigen::Vector3d d(std::cos(yaw), std::sin(yaw), 0.0);
        const bool hit = b % 2 == 0;
        const double range = hit ? run.beam_hit_m : r.max_range_m;
        addBeam(r, d.cast<float>(), float(range),
                hit ? swarmmsg::range_scan_t::STATUS_HIT : swarmmsg::range_scan_t::STATUS_NO_RETURN,
                (p + range * d).cast<float>());
      }
      put(w, wall, bridge::senseChannel(a.id), senseOf(s, r));
    }
    put(w, wall, bridge::kTickChannel, lockstepTick(k, utime, wall, static_cast<int32_t>(dt_us), k + 1 < run.ticks));
    for (const SyntheticAgent& a : run.agents)
      put(w, wall + 300, bridge::poseChannel(a.id), airbornePose(k, utime, a.id, a.role, positionAt(run, a, k), run.velocity_W));
    const Eigen::Vector3d b = run.b0_W + run.velocity_W * (static_cast<double>(k) * run.dt_s) + run.target_offset_W;
    put(w, wall + 300, bridge::kAffineChannel,
        identityAffine(k, utime, run.agents.empty() ? 1 : run.agents.front().id, 3, b, run.velocity_W));
  }
}

}  // namespace swarm::render::synth
