#include "frame_fixture.hpp"

#include "render/camera.hpp"
#include "render/scene_builder.hpp"
#include "render/tick_assembler.hpp"

namespace swarm::render::bench {

FrameFixture lastFrameOf(const std::string& log_path, int width_px, int height_px) {
  FrameFixture f;
  f.run = indexRun(log_path, {});
  f.view_box_W = f.run.trajectoryBounds().padded(2.0f);
  const Camera top = topDownCamera(f.view_box_W, width_px, height_px);
  SceneBuilder builder(f.run, f.view_box_W.padded(5.0f), SceneOptions{});
  TickSnapshot last;
  TickAssembler assembler(kFrameLagTicks, [&](const TickSnapshot& t) {
    builder.advance(t);
    last = t;
  });
  logio::RunTimeline timeline;
  logio::RunHandlers& decoder = timeline.on;
  decoder.on_state = [&](const swarmmsg::drone_state_t& m, int64_t) { assembler.add(m); };
  decoder.on_pose = [&](const swarmmsg::agent_pose_t& m, int64_t) { assembler.add(m); };
  decoder.on_range = [&](const swarmmsg::range_scan_t& m, int64_t) { assembler.add(m); };
  decoder.on_affine = [&](const swarmmsg::affine_t& m, int64_t) { assembler.add(m); };
  timeline.read(log_path);
  assembler.finish();
  f.scene = builder.frame(last, top, std::nullopt);
  f.t_s = last.t_s;
  int n = 0;
  for (const auto& [id, a] : builder.agentsNow()) {
    f.centroid_W += a.p_W;
    f.velocity_W += a.v_W;
    ++n;
  }
  if (n > 0) {
    f.centroid_W /= float(n);
    f.velocity_W /= float(n);
  }
  for (const auto& [id, a] : builder.agentsNow()) f.radius_m = std::max(f.radius_m, (a.p_W - f.centroid_W).norm());
  return f;
}

}  // namespace swarm::render::bench
