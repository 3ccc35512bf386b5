#include "fault_timeline.hpp"

#include <climits>
#include <sstream>
#include <stdexcept>

#include "run_timeline.hpp"

namespace swarm::faulttest {

FaultTimeline FaultTimeline::read(const std::string& log_path) {
  FaultTimeline tl;
  logio::RunTimeline timeline;
  logio::RunHandlers& dec = timeline.on;
  const auto sim = [&tl](int64_t t) { tl.last_sim_log_utime = std::max(tl.last_sim_log_utime, t); };
  dec.on_run_info = [&](const swarmmsg::run_info_t& m, int64_t t) {
    if (m.dt_control_s > 0) tl.dt_s = m.dt_control_s;
    if (tl.roles.empty()) {
      for (int i = 0; i < m.num_agents; ++i) tl.roles[m.agent_id[static_cast<size_t>(i)]] = m.role[static_cast<size_t>(i)];
      for (int e = 0; e < m.num_edges; ++e)
        tl.edges.emplace_back(m.edge[static_cast<size_t>(e)][0], m.edge[static_cast<size_t>(e)][1]);
    }
    sim(t);
  };
  dec.on_sense = [&](const swarmmsg::drone_sense_t&, int64_t t) { sim(t); };
  dec.on_state = [&](const swarmmsg::drone_state_t& m, int64_t) {
    std::vector<ModeChange>& v = tl.modes[m.drone_id];
    if (v.empty() || v.back().mode != m.mode) v.push_back(ModeChange{m.tick, m.mode});
  };
  dec.on_tick = [&](const swarmmsg::sim_tick_t& m, int64_t t) {
    tl.last_sim_tick = std::max(tl.last_sim_tick, m.tick);
    sim(t);
  };
  dec.on_sim_status = [&](const swarmmsg::sim_status_t&, int64_t t) { sim(t); };
  dec.on_event = [&](const swarmmsg::sim_event_t& m, int64_t t) {
    tl.events.push_back(EventStamp{t, m});
    sim(t);
  };
  dec.on_pose = [&](const swarmmsg::agent_pose_t& m, int64_t t) { tl.poses[m.agent_id].push_back(Stamp{t, m.tick, m.seq}); };
  dec.on_command = [&](const swarmmsg::command_t& m, int64_t t) {
    tl.commands[m.drone_id].push_back(Stamp{t, m.tick, m.seq});
  };
  dec.on_affine = [&](const swarmmsg::affine_t& m, int64_t t) { tl.affines.push_back(AffineStamp{t, m.tick, m.source_id}); };
  dec.on_status = [&](const swarmmsg::agent_status_t& m, int64_t t) { tl.statuses.push_back(StatusStamp{t, m}); };
  const logio::LogPass pass = timeline.read(log_path);
  if (!pass.open_error.empty()) throw std::runtime_error(pass.open_error);
  return tl;
}

std::optional<StatusStamp> FaultTimeline::firstStatus(int agent, int64_t after_log_utime,
                                                    const std::function<bool(const swarmmsg::agent_status_t&)>& pred) const {
  for (const StatusStamp& s : statuses)
    if (s.msg.agent_id == agent && s.log_utime > after_log_utime && pred(s.msg)) return s;
  return std::nullopt;
}

std::vector<EventStamp> FaultTimeline::eventsOf(int8_t kind, int drone) const {
  std::vector<EventStamp> out;
  for (const EventStamp& e : events)
    if (e.msg.kind == kind && (drone == 0 || e.msg.drone_id == drone)) out.push_back(e);
  return out;
}

namespace {
// A new process counts its pose sequence from 0 again; a late or duplicated
// pose is off by a few at most.
bool restarted(const Stamp& prev, const Stamp& next) {
  return next.seq + 10 < prev.seq || (next.seq == 0 && prev.seq > 0);
}
}  // namespace

int64_t FaultTimeline::restartTick(int agent) const {
  auto it = poses.find(agent);
  if (it == poses.end()) return -1;
  const std::vector<Stamp>& p = it->second;
  for (size_t i = 1; i < p.size(); ++i)
    if (restarted(p[i - 1], p[i])) return p[i].tick;
  return -1;
}

std::optional<Stamp> FaultTimeline::lastPoseBeforeRestart(int agent) const {
  auto it = poses.find(agent);
  if (it == poses.end() || it->second.empty()) return std::nullopt;
  const std::vector<Stamp>& p = it->second;
  for (size_t i = 1; i < p.size(); ++i)
    if (restarted(p[i - 1], p[i])) return p[i - 1];
  return p.back();
}

}  // namespace swarm::faulttest

namespace swarm::faulttest {

int64_t FaultTimeline::firstModeAt(int drone, int8_t mode, int64_t from_tick) const {
  auto it = modes.find(drone);
  if (it == modes.end()) return -1;
  const std::vector<ModeChange>& v = it->second;
  for (size_t i = 0; i < v.size(); ++i) {
    const int64_t until = i + 1 < v.size() ? v[i + 1].tick : INT64_MAX;
    if (v[i].mode == mode && until > from_tick) return std::max(v[i].tick, from_tick);
  }
  return -1;
}

std::vector<int> FaultTimeline::followersNextTo(int agent) const {
  std::vector<int> out;
  for (const auto& [a, b] : edges) {
    const int other = a == agent ? b : (b == agent ? a : 0);
    auto r = roles.find(other);
    if (other != 0 && r != roles.end() && r->second == swarmmsg::agent_pose_t::ROLE_FOLLOWER) out.push_back(other);
  }
  return out;
}

std::optional<StatusStamp> FaultTimeline::staleReport(int agent, int neighbour, int64_t after_log_utime) const {
  // The agent writes "stale neighbours: 4,6 (were none) at tick 812".
  const std::string key = "stale neighbours: ";
  return firstStatus(agent, after_log_utime, [&](const swarmmsg::agent_status_t& s) {
    if (s.detail.compare(0, key.size(), key) != 0) return false;
    std::istringstream list(s.detail.substr(key.size(), s.detail.find(' ', key.size()) - key.size()));
    for (std::string id; std::getline(list, id, ',');)
      if (id == std::to_string(neighbour)) return true;
    return false;
  });
}

}  // namespace swarm::faulttest
