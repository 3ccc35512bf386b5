// First pass over a run's log: who the agents are and where each one went.
// It is small (a position per agent per tick) and fixes what the whole
// render needs up front: the top view's extent, the frame count for the
// progress bar, the summary picture, and whether there is anything to draw.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/bounds.hpp"
#include "run_timeline.hpp"

namespace swarm::render {

enum class Role { kPilot, kVirtual, kLeader, kFollower, kUnknown };

/// The Role of an agent_pose_t / run_info_t role code (kUnknown for others).
Role roleFromCode(int code);

/// True when all three values are finite (a position that can be drawn).
bool finite3(const double* v);

struct AgentInfo {
  int id = 0;  // 1-based
  Role role = Role::kUnknown;
  bool physical = false;      // has a body: drone states were logged, or its role is not virtual
  float body_radius_m = 0.0f;  // [m] from run_info, 0 when unknown
  std::optional<Eigen::Vector3d> nominal_r;  // nominal shape point r_i [m] (run_info)
};

struct TrackSample {
  int64_t tick = 0;
  double t_s = 0.0;  // [s] simulation time
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();
};

struct AgentTrack {
  AgentInfo info;
  /// Sorted by tick, one per tick: ground truth (drone_state_t) for physical
  /// drones, the shared pose (agent_pose_t) for agents without states.
  std::vector<TrackSample> samples;
};

struct RunIndex {
  logio::LogPass scan;
  logio::DecodeStats decode;
  int64_t undecodable = 0;  // payloads that did not decode: the decoder's and the guard's (run_timeline.hpp)
  std::optional<swarmmsg::run_info_t> run_info;  // the first one in the log
  std::map<int, AgentTrack> agents;              // by id
  std::vector<std::pair<int, int>> edges;        // formation graph (ids), from run_info
  int64_t first_tick = 0, last_tick = -1;        // over all tick-stamped messages
  double first_t_s = 0.0, last_t_s = 0.0;        // [s] simulation time of those ticks
  double dt_control_s = 0.01;                    // [s] from SWARM_TICK / run_info, else 10 ms
  int64_t collision_events = 0;
  int64_t non_finite = 0;  // states / poses with a NaN or infinite position (ignored)

  bool hasPositions() const;
  /// Box around every sample of every agent (empty when there are none).
  Aabb trajectoryBounds() const;
};

/// Reads the whole log once (range scans are counted in scan.skipped, not
/// decoded). on_progress (may be empty) gets the fraction
/// read. Never throws for bad input: an unopenable file leaves
/// scan.open_error set, a foreign or empty log leaves agents empty.
RunIndex indexRun(const std::string& log_path, const std::function<void(double)>& on_progress);

}  // namespace swarm::render
