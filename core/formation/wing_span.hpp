// How wide the formation is across its direction of flight: the extent of
// the drones' positions perpendicular to their mean horizontal velocity. The
// paper's wings contract between obstacles on both sides (section 3.1,
// eq. 17); this is what shows it.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace swarm::formation {

/// Below this mean horizontal speed [m/s] the direction of flight is not defined.
constexpr double kWingSpanMinSpeed_mps = 0.2;

/// Extent [m] of p_W (horizontal) perpendicular to the mean of v_W (horizontal), or nothing
/// when fewer than two positions are given or the mean speed is below kWingSpanMinSpeed_mps.
std::optional<double> wingSpan(const std::vector<Eigen::Vector3d>& p_W, const std::vector<Eigen::Vector3d>& v_W);

}  // namespace swarm::formation
