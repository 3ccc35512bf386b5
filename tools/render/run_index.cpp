#include "render/run_index.hpp"

#include <algorithm>
#include <cmath>

#include "bridge/channels.hpp"

namespace swarm::render {
namespace {

void sortUnique(std::vector<TrackSample>& samples) {
  std::stable_sort(samples.begin(), samples.end(),
                   [](const TrackSample& a, const TrackSample& b) { return a.tick < b.tick; });
  samples.erase(std::unique(samples.begin(), samples.end(),
                            [](const TrackSample& a, const TrackSample& b) { return a.tick == b.tick; }),
                samples.end());
}

}  // namespace

bool finite3(const double* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

Role roleFromCode(int code) {
  switch (code) {
    case swarmmsg::agent_pose_t::ROLE_PILOT: return Role::kPilot;
    case swarmmsg::agent_pose_t::ROLE_VIRTUAL: return Role::kVirtual;
    case swarmmsg::agent_pose_t::ROLE_LEADER: return Role::kLeader;
    case swarmmsg::agent_pose_t::ROLE_FOLLOWER: return Role::kFollower;
    default: return Role::kUnknown;
  }
}

bool RunIndex::hasPositions() const {
  for (const auto& [id, track] : agents)
    if (!track.samples.empty()) return true;
  return false;
}

Aabb RunIndex::trajectoryBounds() const {
  Aabb box;
  for (const auto& [id, track] : agents)
    for (const TrackSample& s : track.samples) box.extend(s.p_W);
  return box;
}

RunIndex indexRun(const std::string& log_path, const std::function<void(double)>& on_progress) {
  RunIndex index;
  std::map<int, std::vector<TrackSample>> from_states, from_poses;
  std::map<int, Role> pose_roles;
  std::optional<double> tick_dt_s;
  bool have_tick = false;
  auto noteTick = [&](int64_t tick, int64_t utime) {
    const double t_s = static_cast<double>(utime) * 1e-6;
    if (!have_tick || tick < index.first_tick) {
      index.first_tick = tick;
      index.first_t_s = t_s;
    }
    if (!have_tick || tick > index.last_tick) {
      index.last_tick = tick;
      index.last_t_s = t_s;
    }
    have_tick = true;
  };
  auto toSample = [](int64_t tick, int64_t utime, const double* p) {
    return TrackSample{tick, static_cast<double>(utime) * 1e-6, Eigen::Vector3f(float(p[0]), float(p[1]), float(p[2]))};
  };

  logio::RunTimeline timeline;
  logio::RunHandlers& decoder = timeline.on;
  decoder.on_run_info = [&](const swarmmsg::run_info_t& m, int64_t) {
    if (!index.run_info) index.run_info = m;
  };
  // A diverged simulation can log NaN: such samples would poison the view's
  // bounds, so they are counted and left out.
  decoder.on_state = [&](const swarmmsg::drone_state_t& m, int64_t) {
    if (!finite3(m.p_W)) return void(++index.non_finite);
    from_states[m.drone_id].push_back(toSample(m.tick, m.utime, m.p_W));
    noteTick(m.tick, m.utime);
  };
  decoder.on_pose = [&](const swarmmsg::agent_pose_t& m, int64_t) {
    if (!finite3(m.p_W)) return void(++index.non_finite);
    from_poses[m.agent_id].push_back(toSample(m.tick, m.utime, m.p_W));
    pose_roles[m.agent_id] = roleFromCode(m.role);
    noteTick(m.tick, m.utime);
  };
  decoder.on_tick = [&](const swarmmsg::sim_tick_t& m, int64_t) {
    if (m.dt_control_us > 0) tick_dt_s = m.dt_control_us * 1e-6;
    noteTick(m.tick, m.utime);
  };
  decoder.on_event = [&](const swarmmsg::sim_event_t& m, int64_t) {
    if (m.kind == swarmmsg::sim_event_t::KIND_COLLISION_OBSTACLE ||
        m.kind == swarmmsg::sim_event_t::KIND_COLLISION_DRONE)
      ++index.collision_events;
  };
  // Scans travel with the states (SWARM_SENSE_<id>), so nothing is skipped.
  index.scan = timeline.read(log_path, on_progress);
  index.decode = timeline.decodeStats();
  const logio::GuardStats& g = timeline.guard();
  index.undecodable = index.decode.undecodable + g.rejected_by_guard + g.decode_exceptions + g.bad_envelopes;

  if (index.run_info) {
    const swarmmsg::run_info_t& info = *index.run_info;
    for (int i = 0; i < info.num_agents && i < static_cast<int>(info.agent_id.size()); ++i) {
      AgentInfo& a = index.agents[info.agent_id[i]].info;
      a.id = info.agent_id[i];
      a.role = i < static_cast<int>(info.role.size()) ? roleFromCode(info.role[i]) : Role::kUnknown;
      a.physical = a.role != Role::kVirtual;
      if (i < static_cast<int>(info.body_radius_m.size())) a.body_radius_m = info.body_radius_m[i];
      if (i < static_cast<int>(info.nominal.size()) && info.nominal[i].size() >= 3)
        a.nominal_r = Eigen::Vector3d(info.nominal[i][0], info.nominal[i][1], info.nominal[i][2]);
    }
    for (int e = 0; e < info.num_edges && e < static_cast<int>(info.edge.size()); ++e)
      if (info.edge[e].size() >= 2) index.edges.emplace_back(info.edge[e][0], info.edge[e][1]);
    if (info.dt_control_s > 0.0) index.dt_control_s = info.dt_control_s;
  }
  if (tick_dt_s) index.dt_control_s = *tick_dt_s;

  for (auto& [id, samples] : from_poses) {
    AgentInfo& a = index.agents[id].info;
    a.id = id;
    if (a.role == Role::kUnknown) a.role = pose_roles[id];
    if (!index.run_info) a.physical = a.role != Role::kVirtual;
    sortUnique(samples);
    index.agents[id].samples = std::move(samples);
  }
  for (auto& [id, samples] : from_states) {
    AgentInfo& a = index.agents[id].info;
    a.id = id;
    a.physical = true;  // ground truth exists only for bodies
    sortUnique(samples);
    index.agents[id].samples = std::move(samples);  // ground truth wins over the shared pose
  }
  return index;
}

}  // namespace swarm::render
