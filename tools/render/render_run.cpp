#include "render/render_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

#include "render/camera_rigs.hpp"
#include "render/osmesa_context.hpp"
#include "render/png_writer.hpp"
#include "render/progress.hpp"
#include "render/renderer.hpp"
#include "render/run_index.hpp"
#include "render/summary_scene.hpp"
#include "render/tick_assembler.hpp"
#include "render/video_sink.hpp"
#include "render/world_loader.hpp"

namespace swarm::render {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fmt(const char* format, double a, double b = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), format, a, b);
  return buf;
}

std::string whyNothingToDraw(const RunIndex& run, const std::string& log_path) {
  const int64_t events = run.scan.read.events;
  if (run.scan.file_bytes == 0) return log_path + ": the log is empty (0 bytes): nothing to render";
  std::string why = log_path + ": no drone states or agent poses could be read, nothing to render (" +
                    std::to_string(events) + " events: " + std::to_string(run.decode.foreign_channel) +
                    " on channels that are not the swarm's, " +
                    std::to_string(run.undecodable) +
                    " that do not decode as swarm messages, " + std::to_string(run.decode.decoded) + " decoded";
  if (run.scan.skipped > 0) why += ", " + std::to_string(run.scan.skipped) + " range scans (positions come from states and poses)";
  if (!run.scan.damage.empty()) why += "; damage: " + run.scan.damage;
  why += ")";
  if (events > 0 && run.decode.decoded == 0 && run.scan.skipped == 0) why += "; is this a log of a swarm run?";
  return why;
}

// The .bt named by run_info is relative to where the simulator ran: try it
// as given, then next to the log.
std::string resolveWorldPath(const std::string& world_path, const std::string& log_path) {
  if (world_path.empty() || fs::path(world_path).is_absolute() || fs::exists(world_path)) return world_path;
  const fs::path beside = fs::path(log_path).parent_path() / world_path;
  return fs::exists(beside) ? beside.string() : world_path;
}

// Agents' positions, mean velocity and spread, for the chase camera.
struct Formation {
  Eigen::Vector3f centroid_W = Eigen::Vector3f::Zero(), velocity_W = Eigen::Vector3f::Zero();
  float radius_m = 0.0f;
  int count = 0;
};

Formation formationOf(const SceneBuilder& builder, double t_s) {
  Formation f;
  for (const auto& [id, a] : builder.agentsNow())
    if (builder.isFresh(id, t_s)) {
      f.centroid_W += a.p_W;
      f.velocity_W += a.v_W;
      ++f.count;
    }
  if (f.count == 0) return f;
  f.centroid_W /= float(f.count);
  f.velocity_W /= float(f.count);
  for (const auto& [id, a] : builder.agentsNow())
    if (builder.isFresh(id, t_s)) f.radius_m = std::max(f.radius_m, (a.p_W - f.centroid_W).norm());
  return f;
}

std::string viewLabel(const ViewSpec& v) {
  switch (v.kind) {
    case ViewKind::kTop: return "TOP";
    case ViewKind::kChase: return "CHASE";
    case ViewKind::kDrone: return "DRONE " + std::to_string(v.drone_id);
  }
  return "";
}

class RunRenderer {
 public:
  explicit RunRenderer(const RenderOptions& o) : o_(o) {}
  RenderReport run();

 private:
  void note(const std::string& line) {
    report_.notes.push_back(line);
    if (o_.messages) std::fprintf(o_.messages, "swarm-render: %s\n", line.c_str());
  }
  void warn(const std::string& line) {
    report_.warnings.push_back(line);
    if (o_.messages) std::fprintf(o_.messages, "swarm-render: warning: %s\n", line.c_str());
  }
  RenderReport fail(const std::string& why) {
    report_.error = why;
    report_.exit_code = 1;
    report_.wall_seconds = secondsSince(start_);
    return report_;
  }
  bool checkOptions();
  bool loadWorld();
  void fitViews();
  bool drawFrames();
  bool writeImage(const std::string& path, PngSpeed speed);
  int64_t framesExpected() const;

  const RenderOptions& o_;
  const Clock::time_point start_ = Clock::now();
  RenderReport report_;
  RunIndex run_;
  std::vector<Voxel> voxels_;
  Aabb world_bounds_W_, view_box_W_, ground_area_W_;
  float far_m_ = 100.0f;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  ImageRgb8 image_;
};

bool RunRenderer::checkOptions() {
  std::string why;
  if (o_.out_dir.empty()) why = "--out DIR is required";
  if (o_.every_ticks < 1) why = "--every must be at least 1 (got " + std::to_string(o_.every_ticks) + ")";
  if (o_.from_s && o_.to_s && *o_.to_s < *o_.from_s) why = fmt("--to %.3f s is before --from %.3f s", *o_.to_s, *o_.from_s);
  if (o_.width_px < 16 || o_.height_px < 16) why = "--size must be at least 16x16";
  if (!why.empty()) {
    report_.error = why;
    return false;
  }
  return true;
}

bool RunRenderer::loadWorld() {
  const auto t0 = Clock::now();
  const bool explicit_world = !o_.world_path.empty();
  std::string path = explicit_world ? o_.world_path : (run_.run_info ? run_.run_info->world_path : std::string());
  if (path.empty()) {
    note(run_.run_info ? "run_info names no world (free space): no obstacles drawn"
                       : "no run_info in the log and no --world: no obstacles drawn");
    return true;
  }
  if (!explicit_world) path = resolveWorldPath(path, o_.log_path);
  try {
    ObstacleWorld world = loadObstacleWorld(path);
    voxels_ = std::move(world.voxels);
    note("world " + path + ": " + std::to_string(voxels_.size()) + " occupied voxels at " +
         fmt("%.3g m", world.resolution_m));
  } catch (const std::exception& e) {
    if (explicit_world) {
      report_.error = std::string("--world: ") + e.what();
      return false;
    }
    warn(std::string(e.what()) + " (the world named by run_info; pass --world FILE.bt): drawing without obstacles");
  }
  report_.world_s = secondsSince(t0);
  return true;
}

void RunRenderer::fitViews() {
  for (const Voxel& v : voxels_) {
    const Eigen::Vector3f half = Eigen::Vector3f::Constant(0.5f * v.size_m);
    world_bounds_W_.extend(v.center_W - half);
    world_bounds_W_.extend(v.center_W + half);
  }
  // Top view: the trajectories, a margin around them, and the height of the
  // obstacles in that area (obstacles far away are clipped, not fitted).
  const Aabb traj = run_.trajectoryBounds();
  const float extent_m = std::max(traj.size().x(), traj.size().y());
  view_box_W_ = traj.padded(std::max(2.0f, 0.1f * extent_m));
  for (const Voxel& v : voxels_)
    if (view_box_W_.containsXy(v.center_W)) {
      view_box_W_.lo_W.z() = std::min(view_box_W_.lo_W.z(), v.center_W.z() - 0.5f * v.size_m);
      view_box_W_.hi_W.z() = std::max(view_box_W_.hi_W.z(), v.center_W.z() + 0.5f * v.size_m);
    }
  view_box_W_.lo_W.z() = std::min(view_box_W_.lo_W.z(), 0.0f);  // the ground grid
  ground_area_W_ = traj.padded(std::max(5.0f, 0.25f * extent_m));
  Aabb all = ground_area_W_;
  all.extend(world_bounds_W_);
  far_m_ = all.size().norm() + 50.0f;
}

bool RunRenderer::writeImage(const std::string& path, PngSpeed speed) {
  const auto t0 = Clock::now();
  const std::string err = writePng(path, image_, speed);
  report_.png_s += secondsSince(t0);
  if (!err.empty()) {
    report_.error = err;
    return false;
  }
  return true;
}

int64_t RunRenderer::framesExpected() const {
  // Counted, not enumerated: a corrupt tick number must not make this loop for ages.
  const double dt_s = run_.dt_control_s;
  auto tickAt = [&](double t_s, double round) {
    const double k = run_.first_tick + std::floor((t_s - run_.first_t_s) / dt_s + round);
    return static_cast<int64_t>(std::clamp(k, -9e15, 9e15));
  };
  int64_t lo = run_.first_tick, hi = run_.last_tick;
  if (o_.from_s) lo = std::max(lo, tickAt(*o_.from_s, 1.0 - 1e-6));
  if (o_.to_s) hi = std::min(hi, tickAt(*o_.to_s, 1e-6));
  if (hi < lo) return 0;
  auto floorDiv = [](int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  return floorDiv(hi, o_.every_ticks) - floorDiv(lo - 1, o_.every_ticks);
}

bool RunRenderer::drawFrames() {
  SceneBuilder builder(run_, ground_area_W_, o_.scene);
  const Camera top = topDownCamera(view_box_W_, o_.width_px, o_.height_px);
  ChaseRig chase;
  DroneEyeRig eye;
  std::unique_ptr<VideoSink> video;
  if (o_.video) {
    std::string why;
    const double fps = 1.0 / (run_.dt_control_s * o_.every_ticks);
    video = VideoSink::start((fs::path(o_.out_dir) / "run.mp4").string(),
                             (fs::path(o_.out_dir) / "ffmpeg.log").string(), o_.width_px, o_.height_px, fps, &why);
    if (!video) warn(why);
  }
  Progress progress(o_.messages, framesExpected(), "rendering");
  double first_drawn_s = 0.0, last_drawn_s = 0.0;
  bool failed = false;
  int64_t skipped_unseen = 0;

  TickAssembler assembler(kFrameLagTicks, [&](const TickSnapshot& tick) {
    if (failed) return;
    builder.advance(tick);
    if (tick.tick % o_.every_ticks != 0) return;
    if ((o_.from_s && tick.t_s < *o_.from_s - 1e-9) || (o_.to_s && tick.t_s > *o_.to_s + 1e-9)) return;
    const auto t0 = Clock::now();
    Camera camera = top;
    std::optional<int> hidden;
    if (o_.view.kind == ViewKind::kChase) {
      const Formation f = formationOf(builder, tick.t_s);
      if (f.count == 0) {
        ++skipped_unseen;
        return;
      }
      camera = chase.update(f.centroid_W, f.velocity_W, f.radius_m, tick.t_s, o_.width_px, o_.height_px, far_m_);
    } else if (o_.view.kind == ViewKind::kDrone) {
      const auto it = builder.agentsNow().find(o_.view.drone_id);
      if (it == builder.agentsNow().end()) {
        ++skipped_unseen;
        return;
      }
      camera = eye.update(it->second.p_W, it->second.v_W, it->second.q_WB, tick.t_s, o_.width_px, o_.height_px,
                          far_m_);
      hidden = o_.view.drone_id;
    }
    FrameScene scene = builder.frame(tick, camera, hidden);
    scene.overlay_text = fmt("T %.2f S", tick.t_s) + "  TICK " + std::to_string(tick.tick) + "  " + viewLabel(o_.view);
    try {
      renderer_->render(scene, camera, image_);
    } catch (const std::exception& e) {
      report_.error = std::string("drawing tick ") + std::to_string(tick.tick) + ": " + e.what();
      failed = true;
      return;
    }
    report_.draw_s += secondsSince(t0);
    char name[48];
    std::snprintf(name, sizeof(name), "frame_%06lld.png", static_cast<long long>(tick.tick));
    if (!writeImage((fs::path(o_.out_dir) / name).string(), PngSpeed::kFast)) {
      failed = true;
      return;
    }
    if (video && !video->write(image_)) {
      warn(video->finish());
      video.reset();
    }
    if (report_.frames_written == 0) first_drawn_s = tick.t_s;
    last_drawn_s = tick.t_s;
    ++report_.frames_written;
    progress.update(report_.frames_written, fmt("t=%.1f s", tick.t_s));
  });

  logio::RunTimeline timeline;
  logio::RunHandlers& decoder = timeline.on;
  decoder.on_state = [&](const swarmmsg::drone_state_t& m, int64_t) { assembler.add(m); };
  decoder.on_pose = [&](const swarmmsg::agent_pose_t& m, int64_t) { assembler.add(m); };
  // Beams are drawn only on the ticks that become frames: keep no others.
  decoder.on_range = [&](const swarmmsg::range_scan_t& m, int64_t) {
    if (m.tick % o_.every_ticks == 0) assembler.add(m);
  };
  decoder.on_affine = [&](const swarmmsg::affine_t& m, int64_t) { assembler.add(m); };
  decoder.on_event = [&](const swarmmsg::sim_event_t& m, int64_t) { assembler.add(m); };
  decoder.on_tick = [&](const swarmmsg::sim_tick_t& m, int64_t) { assembler.add(m); };
  const auto t_pass = Clock::now();
  const double draw_before_s = report_.draw_s, png_before_s = report_.png_s;
  const logio::LogPass scan = timeline.read(o_.log_path);
  assembler.finish();
  report_.read_s += secondsSince(t_pass) - (report_.draw_s - draw_before_s) - (report_.png_s - png_before_s);
  progress.finish(std::to_string(report_.frames_written) + " frames");
  if (!scan.open_error.empty() && report_.error.empty()) report_.error = scan.open_error;  // vanished since pass 1
  if (video) {
    const std::string why = video->finish();
    if (why.empty())
      report_.video_written = true;
    else
      warn(why);
  }
  if (assembler.lateMessages() > 0)
    warn(std::to_string(assembler.lateMessages()) + " messages arrived more than " + std::to_string(kFrameLagTicks) +
         " ticks after their tick and were not drawn");
  if (skipped_unseen > 0)
    warn(std::to_string(skipped_unseen) + " frames skipped before the viewed agent(s) first appeared");
  report_.log_seconds = report_.frames_written > 0 ? last_drawn_s - first_drawn_s : 0.0;
  return report_.error.empty();
}

RenderReport RunRenderer::run() {
  if (!checkOptions()) return fail(report_.error);

  {
    const auto t0 = Clock::now();
    Progress reading(o_.messages, 1000, "reading");
    run_ = indexRun(o_.log_path, [&](double f) { reading.update(static_cast<int64_t>(f * 1000), ""); });
    reading.finish("");
    report_.read_s = secondsSince(t0);
  }
  if (!run_.scan.open_error.empty()) return fail(run_.scan.open_error);
  if (!run_.hasPositions()) return fail(whyNothingToDraw(run_, o_.log_path));
  if (!run_.scan.damage.empty())
    warn(o_.log_path + " is damaged (" + run_.scan.damage + "): rendering the " +
         std::to_string(run_.scan.read.events) + " events that could be read");
  if (run_.undecodable + run_.decode.foreign_channel > 0)
    note(std::to_string(run_.undecodable) + " undecodable and " +
         std::to_string(run_.decode.foreign_channel) + " foreign-channel events ignored");
  if (run_.non_finite > 0)
    warn(std::to_string(run_.non_finite) + " states/poses with a NaN or infinite position were ignored");
  note(std::to_string(run_.agents.size()) + " agents, ticks " + std::to_string(run_.first_tick) + ".." +
       std::to_string(run_.last_tick) + fmt(" (%.2f..%.2f s)", run_.first_t_s, run_.last_t_s) +
       (run_.run_info ? "" : ", no run_info (roles from poses, no target shape)"));
  if (o_.view.kind == ViewKind::kDrone && !run_.agents.count(o_.view.drone_id))
    return fail("--view drone:" + std::to_string(o_.view.drone_id) + ": no agent " +
                std::to_string(o_.view.drone_id) + " in the log (ids " + std::to_string(run_.agents.begin()->first) +
                ".." + std::to_string(run_.agents.rbegin()->first) + ")");
  if (!loadWorld()) return fail(report_.error);

  std::error_code ec;
  fs::create_directories(o_.out_dir, ec);
  if (ec) return fail(o_.out_dir + ": cannot create the output directory: " + ec.message());

  std::string why;
  context_ = createOsmesaContext(o_.width_px, o_.height_px, 3, 3, &why);
  if (!context_) return fail(why);
  try {
    renderer_ = std::make_unique<Renderer>(*context_);
    const auto t0 = Clock::now();
    const VoxelSurface surface = buildVoxelSurface(voxels_);
    renderer_->setObstacles(surface);
    report_.world_s += secondsSince(t0);
    report_.voxels = surface.voxels;
    report_.surface_quads = surface.quads;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  report_.gl_description = renderer_->glDescription();
  fitViews();

  try {
    const Camera top = topDownCamera(view_box_W_, o_.width_px, o_.height_px);
    const std::string title = "SUMMARY " + fmt("%.2f-%.2f S  ", run_.first_t_s, run_.last_t_s) +
                              std::to_string(run_.agents.size()) + " AGENTS";
    const auto t0 = Clock::now();
    renderer_->render(summaryScene(run_, ground_area_W_, top, o_.scene.min_glyph_px, title), top, image_);
    report_.draw_s += secondsSince(t0);
  } catch (const std::exception& e) {
    return fail(std::string("drawing the summary: ") + e.what());
  }
  if (!writeImage((fs::path(o_.out_dir) / "summary.png").string(), PngSpeed::kSmall)) return fail(report_.error);
  report_.summary_written = true;

  if (!drawFrames()) return fail(report_.error);
  if (report_.frames_written == 0)
    warn("no tick in the selected window is a multiple of --every " + std::to_string(o_.every_ticks) +
         ": only summary.png was written");
  report_.wall_seconds = secondsSince(start_);
  return report_;
}

}  // namespace

RenderReport renderRun(const RenderOptions& options) {
  try {
    return RunRenderer(options).run();
  } catch (const std::exception& e) {
    // Nothing above should throw for bad input; this is the last line against a crash.
    RenderReport report;
    report.exit_code = 1;
    report.error = std::string("internal error: ") + e.what();
    return report;
  }
}

}  // namespace swarm::render
