#include "report_outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "gnuplot_runner.hpp"
#include "obstacle_footprint.hpp"
#include "plot_scripts.hpp"

namespace fs = std::filesystem;

namespace swarm::report {
namespace {

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) throw std::runtime_error(path + ": cannot write");
}

PlotContext contextOf(const RunMetrics& m) {
  PlotContext c;
  if (m.run) {
    c.title = m.run->scenario_name;
    c.followers = m.run->followerIds();
    c.dimension = m.run->dimension;
    for (const auto& [id, a] : m.run->agents) c.body_radius_m = std::max(c.body_radius_m, a.body_radius_m);
  }
  c.tolerance_m = m.tolerance_m;
  for (const auto& [id, d] : m.per_drone)
    if (d.samples > 0) c.agents.push_back(PlotAgent{id, roleName(d.role)});
  for (const AvoidanceEpisode& ep : m.avoidance) c.avoidance_s.emplace_back(ep.start_utime * 1e-6, ep.end_utime * 1e-6);
  // Window: what was flown, with a margin so nearby obstacles show.
  const Eigen::Vector2d lo = m.extent_min_W.head<2>(), hi = m.extent_max_W.head<2>();
  const double margin = std::max(2.0, 0.1 * (hi - lo).maxCoeff());
  c.xy_min = lo - Eigen::Vector2d::Constant(margin);
  c.xy_max = hi + Eigen::Vector2d::Constant(margin);
  return c;
}

}  // namespace

void writeJsonFile(const std::string& path, const nlohmann::json& j) { writeText(path, j.dump(2) + "\n"); }

PlotOutcome writePlots(const RunMetrics& m, const PlotOptions& o) {
  PlotOutcome out;
  if (!m.has_extent) {
    out.notes.push_back("plots skipped: no positions were read");
    return out;
  }
  PlotContext ctx = contextOf(m);

  // Obstacles: the world named by run_info (or --world), looked up as given and next to the log.
  std::string world = o.world_override;
  if (world.empty() && m.run && !m.run->world_path.empty()) {
    std::vector<std::string> candidates{m.run->world_path};
    if (fs::path(m.run->world_path).is_relative())
      for (const std::string& d : o.search_dirs) candidates.push_back((fs::path(d) / m.run->world_path).string());
    world = firstExisting(candidates);
    if (world.empty()) out.notes.push_back("obstacles not drawn: world " + m.run->world_path + " not found");
  }
  if (!world.empty()) {
    const bool flat = m.run && m.run->dimension == 2;
    const double z_lo = flat ? m.run->altitude_m : m.extent_min_W.z();
    const double z_hi = flat ? m.run->altitude_m : m.extent_max_W.z();
    FootprintResult fp = loadFootprint(world, z_lo - o.band_half_height_m, z_hi + o.band_half_height_m, ctx.xy_min,
                                       ctx.xy_max);
    out.notes.push_back(fp.message);
    if (fp.ok) {
      writeFootprintCsv(o.out_dir + "/obstacles.csv", fp.cells);
      ctx.has_obstacles = !fp.cells.empty();
    }
  }
  ctx.has_snapshots = o.has_snapshots;
  std::error_code ec;

  const std::string plots = o.out_dir + "/plots";
  fs::create_directories(plots, ec);
  if (ec) throw std::runtime_error(plots + ": cannot create: " + ec.message());
  if (!o.tracks) throw std::logic_error("writePlots: no tracks (PlotOptions::tracks)");
  ctx.use_tracks = ctx.agents.size() > kMaxAgentLines;
  ctx.track_ids = o.tracks->ids();
  o.tracks->write(plots + "/tracks.csv");
  std::vector<std::string> names;
  for (const PlotScript& s : plotScripts(ctx, o.pdf)) {
    writeText(plots + "/" + s.name + ".gp", s.text);
    names.push_back(s.name + ".gp");
    for (const char* ext : {".png", ".pdf"}) fs::remove(plots + "/" + s.name + ext, ec);  // no stale images
  }
  const std::string gnuplot = findOnPath("gnuplot");
  if (gnuplot.empty()) {
    out.notes.push_back("gnuplot not installed (Debian: apt-get install gnuplot-nox): scripts written to " + plots +
                        ", no images");
    return out;
  }
  const GnuplotResult r = runGnuplot(gnuplot, plots, names, o.jobs);
  for (const std::string& n : names) {
    const std::string stem = n.substr(0, n.size() - 3);
    if (std::find(r.failed.begin(), r.failed.end(), n) != r.failed.end()) {
      out.notes.push_back("gnuplot failed on plots/" + n + " (see plots/gnuplot.log)");
      continue;
    }
    for (const char* ext : {".png", ".pdf"})
      if (fs::exists(plots + "/" + stem + ext)) out.images.push_back("plots/" + stem + ext);
  }
  return out;
}

}  // namespace swarm::report
