#include "render/scene_builder.hpp"

#include <Eigen/Geometry>

#include "formation_target.hpp"
#include "render/palette.hpp"
#include "render/scene_parts.hpp"

namespace swarm::render {
namespace {

constexpr double kTrailSpacing_s = 0.1;  // a trail point per 100 ms: smooth at drone speeds, cheap at 100 agents

Eigen::Vector3f vec3(const double* v) { return Eigen::Vector3f(float(v[0]), float(v[1]), float(v[2])); }

Rgba withAlpha(Rgba c, float a) {
  c.a = a;
  return c;
}

}  // namespace

SceneBuilder::SceneBuilder(const RunIndex& run, const Aabb& ground_area_W, SceneOptions options)
    : run_(run), options_(options) {
  addGroundGrid(ground_area_W, grid_);
}

const AgentInfo& SceneBuilder::infoOf(int id) const {
  static const AgentInfo kUnknownAgent{};
  const auto it = run_.agents.find(id);
  return it == run_.agents.end() ? kUnknownAgent : it->second.info;
}

bool SceneBuilder::isFresh(int id, double t_s) const {
  const auto it = now_.find(id);
  return it != now_.end() && t_s - it->second.t_s <= options_.stale_after_s;
}

void SceneBuilder::advance(const TickSnapshot& tick) {
  t_s_ = tick.t_s;
  for (const auto& [id, pose] : tick.poses) {
    if (tick.states.count(id) || !finite3(pose.p_W)) continue;  // ground truth below wins
    AgentNow& a = now_[id];
    a.t_s = tick.t_s;
    a.p_W = vec3(pose.p_W);
    a.v_W = finite3(pose.v_W) ? vec3(pose.v_W) : Eigen::Vector3f::Zero();
  }
  for (const auto& [id, s] : tick.states) {
    if (!finite3(s.p_W)) continue;
    AgentNow& a = now_[id];
    a.t_s = tick.t_s;
    a.p_W = vec3(s.p_W);
    a.v_W = finite3(s.v_W) ? vec3(s.v_W) : Eigen::Vector3f::Zero();
    const Eigen::Quaternionf q(float(s.q_WB[0]), float(s.q_WB[1]), float(s.q_WB[2]), float(s.q_WB[3]));
    // A zero or NaN quaternion cannot be normalised: draw the drone level instead.
    a.q_WB = q.coeffs().allFinite() && q.norm() > 1e-6f ? q.normalized() : Eigen::Quaternionf::Identity();
  }
  for (const auto& [id, a] : now_) {
    if (a.t_s != tick.t_s) continue;
    auto& trail = trails_[id];
    if (trail.empty() || tick.t_s - trail.back().first >= kTrailSpacing_s) trail.emplace_back(tick.t_s, a.p_W);
  }
  for (auto& [id, trail] : trails_)
    while (!trail.empty() && tick.t_s - trail.front().first > options_.trail_s) trail.pop_front();
  if (tick.affine) affine_ = tick.affine;
  for (const auto& e : tick.events)
    if (e.kind == swarmmsg::sim_event_t::KIND_COLLISION_OBSTACLE ||
        e.kind == swarmmsg::sim_event_t::KIND_COLLISION_DRONE)
      events_.push_back(e);
  while (!events_.empty() && tick.t_s - events_.front().utime * 1e-6 > options_.event_hold_s) events_.pop_front();
}

void SceneBuilder::addTargets(FrameScene& scene) const {
  if (!affine_) return;
  // The agents' own target (formation_target.hpp); a planar formation flies at the run's altitude.
  const logio::AffineMap map = logio::affineOf(*affine_, 3);
  const double altitude_m = run_.run_info ? run_.run_info->altitude_m : 0.0;
  std::map<int, Eigen::Vector3f> targets_W;
  for (const auto& [id, track] : run_.agents) {
    if (!track.info.nominal_r) continue;
    targets_W[id] = logio::targetPosition(map, *track.info.nominal_r, altitude_m).cast<float>();
  }
  addGraphEdges(run_.edges, targets_W, palette::kTargetEdge, scene);
  for (const auto& [id, p] : targets_W) scene.points.push_back({p, palette::kTarget, 6.0f});
}

void SceneBuilder::addBeams(const TickSnapshot& tick, FrameScene& scene) const {
  for (const auto& [id, scan] : tick.ranges) {
    const Eigen::Vector3f o = vec3(scan.origin_W);
    const size_t n = std::min<size_t>({static_cast<size_t>(std::max<int>(scan.num_beams, 0)), scan.status.size(),
                                       scan.dir_W.size(), scan.hit_W.size()});
    for (size_t i = 0; i < n; ++i) {
      if (scan.status[i] == swarmmsg::range_scan_t::STATUS_HIT && scan.hit_W[i].size() >= 3) {
        const Eigen::Vector3f hit(scan.hit_W[i][0], scan.hit_W[i][1], scan.hit_W[i][2]);
        scene.addOverlaySegment(o, hit, palette::kBeamHit);
        scene.points.push_back({hit, palette::kHitPoint, 3.0f});
      } else if (scan.status[i] == swarmmsg::range_scan_t::STATUS_NO_RETURN && scan.dir_W[i].size() >= 3) {
        const Eigen::Vector3f d(scan.dir_W[i][0], scan.dir_W[i][1], scan.dir_W[i][2]);
        scene.addOverlaySegment(o, o + scan.max_range_m * d, palette::kBeamNoReturn);
      }  // dropouts carry no information: nothing drawn
    }
  }
}

FrameScene SceneBuilder::frame(const TickSnapshot& tick, const Camera& camera, std::optional<int> hidden_id) const {
  FrameScene scene;
  scene.world_lines = grid_;
  for (const auto& [id, trail] : trails_) {
    if (trail.size() < 2 || !isFresh(id, tick.t_s)) continue;
    const Rgba base = roleColour(infoOf(id).role);
    // Older points fade out, so the direction of travel reads at a glance.
    for (size_t i = 1; i < trail.size(); ++i) {
      const float a0 = 0.15f + 0.75f * float(1.0 - (tick.t_s - trail[i - 1].first) / options_.trail_s);
      const float a1 = 0.15f + 0.75f * float(1.0 - (tick.t_s - trail[i].first) / options_.trail_s);
      scene.world_lines.push_back({trail[i - 1].second, withAlpha(base, a0)});
      scene.world_lines.push_back({trail[i].second, withAlpha(base, a1)});
    }
  }
  for (const auto& [id, a] : now_) {
    if (!isFresh(id, tick.t_s) || (hidden_id && *hidden_id == id)) continue;
    AgentInfo info = infoOf(id);
    info.id = id;
    if (a.q_WB) info.physical = true;
    scene.glyphs.push_back(agentGlyph(info, a.p_W, a.q_WB.value_or(Eigen::Quaternionf::Identity()), camera,
                                      options_.min_glyph_px));
  }
  addTargets(scene);
  if (options_.beams) addBeams(tick, scene);
  for (const auto& e : events_) scene.points.push_back({vec3(e.p_W), palette::kCollision, 12.0f});
  return scene;
}

}  // namespace swarm::render
