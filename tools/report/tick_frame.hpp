// One control tick of the run as swarm-report sees it: every drone's ground
// truth, every agent's shared pose and range summary of that tick, and what
// was computed from them (targets, tracking errors, closest pairs). Frames are
// handed to FrameObservers (CSV writers, plot data) in tick order.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "formation_target.hpp"
#include "run_description.hpp"

namespace swarm::report {

using logio::AffineMap;
using logio::stackedNorm;
using logio::targetPosition;
using logio::trackingError;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct DroneSample {  // drone_state_t: ground truth of a physical drone
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // [m/s]
  double clearance_m = kNaN;                      // [m] body surface to nearest obstacle
  int8_t mode = 0;                                // drone_state_t.MODE_*
  bool collided = false;
};

struct PoseSample {  // agent_pose_t: what an agent shares (virtual leaders too)
  int8_t role = kRoleUnknown;
  int8_t flags = 0;                               // agent_pose_t.FLAG_*
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  // [m/s^2] commanded acceleration
};

struct RangeSample {  // range_scan_t summary
  double min_range_m = kNaN;  // [m] shortest hit, NaN when no beam hit
  int hits = 0;               // beams with STATUS_HIT
};

constexpr int8_t kFlagAvoiding = 2;        // agent_pose_t.FLAG_AVOIDING
constexpr int8_t kFlagReconfiguring = 8;   // agent_pose_t.FLAG_RECONFIGURING

struct TickFrame {
  int64_t tick = 0;
  int64_t utime = 0;  // [us] simulation time t_k
  std::map<int, DroneSample> states;
  std::map<int, PoseSample> poses;
  std::map<int, RangeSample> ranges;

  // Filled by evaluateFrame():
  std::optional<AffineMap> affine;              // the pilot's parameters for this tick (or the latest before)
  std::map<int, Eigen::Vector3d> targets_W;     // [m] p*_i of every agent with a nominal position
  std::map<int, double> tracking_error_m;       // [m] |p_i - p*_i| (physical: ground truth; virtual: pose)
  double formation_error_m = kNaN;              // [m] stacked over the followers; NaN if one is missing
  struct Nearest {
    double distance_m = kNaN;  // [m] centre to centre
    int other_id = 0;
  };
  std::map<int, Nearest> nearest_drone;          // per drone: the closest other drone this tick
  double min_interdrone_m = kNaN;               // [m] closest pair of drone centres this tick
  int min_pair_a = 0, min_pair_b = 0;           // that pair (a < b)
  double min_clearance_m = kNaN;                // [m] over the physical drones this tick
  int min_clearance_id = 0;
  bool avoiding = false;                        // some agent had FLAG_AVOIDING
  bool reconfiguring = false;                   // some agent had FLAG_RECONFIGURING
  double wing_span_m = kNaN;                    // [m] drones across their mean direction of flight (formation/wing_span.hpp)

  /// Position of an agent this tick: ground truth for a drone, else its pose.
  const Eigen::Vector3d* position(int id) const;
  const Eigen::Vector3d* velocity(int id) const;
};

/// Computes the derived fields of `frame` from its samples. `run` may be null
/// (no run_info yet): then only the distances are filled.
void evaluateFrame(TickFrame& frame, const RunDescription* run, const std::optional<AffineMap>& affine);

class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  /// Called once before the first frame, with the run description if known.
  virtual void begin(const RunDescription* run) {}
  virtual void onFrame(const TickFrame& frame) = 0;
};

}  // namespace swarm::report
