#include "plot_tracks.hpp"

#include "csv_file.hpp"

namespace swarm::report {

void PlotTracks::onFrame(const TickFrame& f) {
  if (f.states.empty() && f.poses.empty()) return;
  if (frames_++ % stride_ != 0) return;
  bool full = false;
  for (const auto& entry : f.states) tracks_[entry.first];
  for (const auto& entry : f.poses) tracks_[entry.first];
  const int limit = tracks_.size() > few_agents_ ? max_points_ : max_points_few_;
  for (auto& [id, track] : tracks_) {
    const Eigen::Vector3d* p = f.position(id);
    if (!p) continue;
    const auto pose = f.poses.find(id);
    track.push_back(Point{f.utime, *p, pose != f.poses.end() ? pose->second.a_W : Eigen::Vector3d::Constant(kNaN)});
    full = full || static_cast<int>(track.size()) >= limit;
  }
  if (!full) return;
  for (auto& [id, track] : tracks_) {  // halve every track: keep the even samples
    size_t kept = 0;
    for (size_t i = 0; i < track.size(); i += 2) track[kept++] = track[i];
    track.resize(kept);
  }
  stride_ *= 2;
}

void PlotTracks::write(const std::string& path) const {
  CsvFile csv(path, "id,t_s,x_m,y_m,z_m,ax_m_s2,ay_m_s2,az_m_s2");
  for (const auto& [id, track] : tracks_) {
    if (track.empty()) continue;  // an empty block would end the file's block numbering early
    for (const Point& pt : track) {
      std::fprintf(csv.get(), "%d,%s", id, secondsText(pt.utime).c_str());
      for (int k = 0; k < 3; ++k) csv.field(pt.p_W[k], 4);
      for (int k = 0; k < 3; ++k) csv.field(pt.a_W[k], 4);
      std::fputc('\n', csv.get());
    }
    std::fputc('\n', csv.get());
  }
  csv.close();
}

std::vector<int> PlotTracks::ids() const {
  std::vector<int> out;
  for (const auto& [id, track] : tracks_)
    if (!track.empty()) out.push_back(id);
  return out;
}

}  // namespace swarm::report
