#include "synthetic_run.hpp"

#include <array>
#include <cmath>

#include "bridge/channels.hpp"
#include "log_reader.hpp"
#include "render/synth/run_messages.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/agent_status_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_event_t.hpp"
#include "swarmmsg/sim_status_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::report::testing {
namespace {

constexpr int64_t kWall0 = 1700000000000000;  // [us] a plausible wall clock
constexpr int64_t kDtUs = 10000;
constexpr double kAltitude = 1.0;
const Eigen::Vector3d kVelocity(1.0, 0.0, 0.0);  // [m/s] of every agent and of the target

struct Agent {
  int id;
  int8_t role;
  double rx, ry;
};
const std::array<Agent, 7> kAgents{{{1, swarmmsg::agent_pose_t::ROLE_PILOT, 0, 0},
                                    {2, swarmmsg::agent_pose_t::ROLE_VIRTUAL, -1, 1},
                                    {3, swarmmsg::agent_pose_t::ROLE_VIRTUAL, -1, -1},
                                    {4, swarmmsg::agent_pose_t::ROLE_FOLLOWER, -2, 2},
                                    {5, swarmmsg::agent_pose_t::ROLE_FOLLOWER, -2, -2},
                                    {6, swarmmsg::agent_pose_t::ROLE_FOLLOWER, -3, 1},
                                    {7, swarmmsg::agent_pose_t::ROLE_FOLLOWER, -3, -1}}};

bool physical(const Agent& a) { return a.role != swarmmsg::agent_pose_t::ROLE_VIRTUAL; }

class Out {
 public:
  explicit Out(std::vector<SyntheticMessage>& v) : v_(v) {}
  template <class Msg>
  void put(int64_t tick, const std::string& channel, const Msg& m) {
    // Messages of one tick spread over its 10 ms, in publication order.
    v_.push_back(SyntheticMessage{kWall0 + tick * kDtUs + (n_++ % 100) * 20, channel, synth::encoded(m)});
  }
  void nextTick() { n_ = 0; }

 private:
  std::vector<SyntheticMessage>& v_;
  int n_ = 0;
};

swarmmsg::run_info_t runInfo(int64_t utime, double duration_s) {
  swarmmsg::run_info_t m{};
  m.utime = utime;
  m.scenario_name = "synthetic_known_geometry";
  m.scenario_path = "tests/report/synthetic";
  m.world_path = "";
  m.dimension = 2;
  m.num_agents = static_cast<int32_t>(kAgents.size());
  for (const Agent& a : kAgents) {
    m.agent_id.push_back(a.id);
    m.role.push_back(a.role);
    m.nominal.push_back({a.rx, a.ry, 0.0});
    m.body_radius_m.push_back(physical(a) ? 0.15f : 0.0f);
  }
  const std::vector<std::vector<int32_t>> edges{{1, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 6}, {5, 7}, {6, 7}, {2, 3}};
  m.num_edges = static_cast<int32_t>(edges.size());
  m.edge = edges;
  m.dt_control_s = 0.01;
  m.duration_s = duration_s;
  m.tolerance_m = Expected::kTolerance;
  m.altitude_m = kAltitude;
  m.lockstep = 1;
  m.seed = 7;
  return m;
}

// Offset of an agent from its target at tick k [m] (the script in the header).
std::array<double, 2> offset(int id, int64_t k) {
  if (id == 4 && k < 300) return {-0.5, 0.0};
  if (id == 5 && k >= 600 && k < 900) return {0.0, 0.3};
  if (id == 7 && k == 1200) return {0.0, 1.25};
  return {0.0, 0.0};
}

// Where agent `a` is at tick k: its target (b = (t, 0)) plus the scripted offset.
Eigen::Vector3d positionOf(const Agent& a, int64_t k) {
  const auto d = offset(a.id, k);
  return Eigen::Vector3d(a.rx + static_cast<double>(k) * 0.01 + d[0], a.ry + d[1], kAltitude);
}

bool avoiding(int id, int64_t k) { return id == 5 && k >= 600 && k <= 800 && k != 700; }

float clearance(int id, int64_t k) {
  if (id == 4 && k == 500) return 0.2f;
  if (id == 5 && k >= 700 && k <= 702) return 0.0f;
  return 5.0f;
}

swarmmsg::sim_event_t event(int64_t k, int8_t kind, int drone, int other, const std::string& detail) {
  swarmmsg::sim_event_t e{};
  e.utime = k * kDtUs;
  e.tick = k;
  e.kind = kind;
  e.drone_id = drone;
  e.other_id = other;
  e.value = 0.01;
  e.detail = detail;
  return e;
}

}  // namespace

std::vector<SyntheticMessage> syntheticRun(const SyntheticOptions& opt) {
  std::vector<SyntheticMessage> v;
  Out out(v);
  const int64_t ticks = static_cast<int64_t>(std::llround(opt.duration_s * 100));
  if (opt.first_run_info) out.put(0, bridge::kRunInfoChannel, runInfo(0, opt.duration_s));
  for (int64_t k = 0; k < ticks; ++k) {
    out.nextTick();
    const int64_t utime = k * kDtUs;
    const double t = static_cast<double>(k) * 0.01;
    if (k > 0 && k % 500 == 0) out.put(k, bridge::kRunInfoChannel, runInfo(utime, opt.duration_s));

    auto states = [&] {
      for (const Agent& a : kAgents) {
        if (!physical(a) || (a.id == 6 && k == opt.skip_state_tick)) continue;
        swarmmsg::drone_state_t s = synth::flyingState(k, utime, a.id, positionOf(a, k), kVelocity, clearance(a.id, k));
        s.collided = (a.id == 5 && k >= 700 && k <= 702) || ((a.id == 6 || a.id == 7) && k == 1200);
        swarmmsg::range_scan_t r = synth::emptyScan(s, 2.0f);
        for (int b = 0; b < 4; ++b) {
          const bool hit = avoiding(a.id, k) && b == 1;
          synth::addBeam(r, Eigen::Vector3f(b == 0 ? 1.0f : 0.0f, b == 1 ? -1.0f : 0.0f, 0.0f), hit ? 1.5f : 2.0f,
                         hit ? swarmmsg::range_scan_t::STATUS_HIT : swarmmsg::range_scan_t::STATUS_NO_RETURN,
                         Eigen::Vector3f::Zero());
        }
        out.put(k, bridge::senseChannel(a.id), synth::senseOf(s, r));
      }
      out.put(k, bridge::kTickChannel, synth::lockstepTick(k, utime, kWall0 + utime, 10000, k + 1 < ticks));
    };
    auto poses = [&] {
      for (const Agent& a : kAgents) {
        swarmmsg::agent_pose_t p = synth::airbornePose(k, utime, a.id, a.role, positionOf(a, k), kVelocity);
        if (avoiding(a.id, k)) p.flags |= swarmmsg::agent_pose_t::FLAG_AVOIDING;
        p.a_W[0] = 0.1 * a.id;
        p.a_W[1] = avoiding(a.id, k) ? 1.0 : 0.0;
        out.put(k, bridge::poseChannel(a.id), p);
      }
    };
    if (opt.states_after_poses) {
      poses();
      states();
    } else {
      states();
      poses();
    }

    out.put(k, bridge::kAffineChannel, synth::identityAffine(k, utime, 1, 2, Eigen::Vector3d(t, 0, 0), kVelocity));

    if (k % 10 == 0)
      for (const Agent& a : kAgents) {
        // Counters ramp to their final values; agent 6 is restarted at 10 s.
        const double frac = static_cast<double>(k) / static_cast<double>(ticks - 10);
        swarmmsg::agent_status_t s{};
        s.utime = utime;
        s.wall_utime = kWall0 + utime;
        s.agent_id = a.id;
        s.role = a.role;
        s.state = swarmmsg::agent_status_t::STATE_RUNNING;
        s.pid = 1000 + a.id;
        s.ticks = k;
        s.deadline_misses = static_cast<int64_t>(std::floor(frac * (a.id - 1)));
        s.msgs_lost = k + 10 >= ticks ? 1 : 0;
        if (a.id == 6) {
          const bool second = k >= 1000;
          s.pid = second ? 2006 : 1006;
          s.deadline_misses = second ? (k + 10 >= ticks ? 2 : 0) : (k >= 990 ? 3 : 0);
          s.msgs_lost = second ? (k + 10 >= ticks ? 1 : 0) : 0;
        }
        s.detail = "running";
        out.put(k, bridge::statusChannel(a.id), s);
      }
    if (k % 100 == 0) {
      swarmmsg::sim_status_t ss{};
      ss.utime = utime;
      ss.wall_utime = kWall0 + utime;
      ss.tick = k;
      ss.physical_drones = 5;
      ss.realtime_factor = 1.0f;
      ss.commands_applied = k * 5;
      ss.commands_lost = k >= 1000 ? Expected::kSimCommandsLost : 0;
      out.put(k, bridge::kSimStatusChannel, ss);
    }
    using E = swarmmsg::sim_event_t;
    if (k >= 700 && k <= 702) out.put(k, bridge::kEventChannel, event(k, E::KIND_COLLISION_OBSTACLE, 5, 0, "obstacle"));
    if (k == 1200) {
      out.put(k, bridge::kEventChannel, event(k, E::KIND_COLLISION_DRONE, 6, 7, "drone 6 touched 7"));
      out.put(k, bridge::kEventChannel, event(k, E::KIND_COLLISION_DRONE, 7, 6, "drone 7 touched 6"));
    }
    if (k == 1300) out.put(k, bridge::kEventChannel, event(k, E::KIND_FAILSAFE_HOVER, 7, 0, "no command"));
  }
  return v;
}

void writeSyntheticLog(const std::string& path, const std::vector<SyntheticMessage>& messages) {
  logio::LogWriter w(path);
  for (const SyntheticMessage& m : messages) w.write(m.log_utime, m.channel, m.bytes.data(), m.bytes.size());
}

}  // namespace swarm::report::testing
