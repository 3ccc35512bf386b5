// The metrics of one run, as computed by RunAccumulator::finish() and written
// to metrics.json (metrics_json.hpp documents each key). Times are simulation
// utime [us] here and seconds in the JSON; a missing value is an empty optional.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "collision_episodes.hpp"
#include "run_description.hpp"
#include "status_totals.hpp"

namespace swarm::report {

using logio::AgentCounters;
using logio::StatusTotals;

struct DroneMetrics {
  int id = 0;
  int8_t role = kRoleUnknown;
  bool physical = false;
  bool in_run_info = false;
  int64_t samples = 0;                            // ticks with a position for this agent
  std::optional<double> min_clearance_m;          // [m] drone_state_t.clearance_m
  std::optional<double> min_distance_to_drone_m;  // [m] centre to the nearest other drone's centre
  int nearest_drone_id = 0;
  std::optional<double> max_tracking_error_m;     // [m] |p_i - p*_i|
  std::optional<double> final_tracking_error_m;   // [m] at the last tick it was computed
  double path_length_m = 0.0;                     // [m] sum of |p(k) - p(k-1)| over received ticks
  std::optional<double> max_speed_m_s;            // [m/s] |v_W|
  std::optional<double> max_accel_cmd_m_s2;       // [m/s^2] |agent_pose_t.a_W|
  AgentCounters counters;                         // from agent_status_t (summed over restarts)
  int processes = 0;                              // agent processes seen (> 1: restarted)
  int collisions = 0;                             // collision episodes involving this drone
  int64_t collided_ticks = 0;                     // ticks with drone_state_t.collided set
  int64_t avoiding_ticks = 0;                     // ticks with FLAG_AVOIDING
  int64_t reconfiguring_ticks = 0;                // ticks with FLAG_RECONFIGURING (paper eq. 17 acted)
  int failsafe_events = 0;                        // KIND_FAILSAFE_HOVER/LAND for this drone
  int64_t observed_state_gaps = 0;                // drone_state_t ticks never read (SequenceTracker: lost)
  int64_t observed_pose_gaps = 0;                 // agent_pose_t.seq numbers never read (lost)
  int64_t observed_late = 0;                      // states and poses read after a later one (not lost)
  int64_t observed_duplicate = 0;                 // states and poses whose number was read before
};

struct AvoidanceEpisode {
  int64_t start_utime = 0, end_utime = 0;  // [us] first and last tick with FLAG_AVOIDING
  std::vector<int> agents;                 // agents that had the flag in it
  std::optional<double> peak_error_m;      // [m] max formation error in [start, end]
  std::optional<int64_t> recovered_utime;  // [us] error back below tolerance (and held) after end
  std::optional<double> peak_error_until_recovered_m;  // [m] max error in [start, recovered]
};

struct SimEvent {  // sim_event_t, as written to events.csv
  int64_t utime = 0, tick = 0;
  int8_t kind = 0;
  int drone_id = 0, other_id = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double value = 0.0;
  std::string detail;
};

struct SimCounters {  // last sim_status_t
  bool seen = false;
  int64_t tick = 0;
  int32_t physical_drones = 0;
  int32_t drones_in_failsafe = 0;
  double realtime_factor = 0.0;
  double tick_cost_mean_us = 0.0, tick_cost_max_us = 0.0;
  int64_t commands_applied = 0, commands_rejected = 0, barrier_timeouts = 0, msgs_rejected = 0, msgs_sent = 0;
  int64_t commands_lost = 0;       // agents' command sequence numbers never received
  int64_t commands_late = 0;       // commands overtaken by a later one (not lost)
  int64_t commands_duplicate = 0;  // commands whose sequence number arrived before
  int64_t msgs_publish_failed = 0; // publishes LCM refused
};

struct IngestStats {  // how the stream fed to the accumulator looked
  int64_t late_messages = 0;       // arrived after their tick was already evaluated (ignored)
  int64_t implausible_messages = 0;  // decoded, but impossible values (see RunAccumulator::plausible)
  int64_t duplicate_messages = 0;  // same agent and tick twice (the later one kept)
  int64_t incomplete_ticks = 0;    // ticks where a follower's state was missing (no formation error)
  int64_t ticks_without_affine = 0;
  int64_t run_info_messages = 0;
  int64_t run_info_changes = 0;    // run_info that described a different run (the first is kept)
};

struct RunMetrics {
  std::optional<RunDescription> run;  // from the first run_info_t
  double hold_s = 2.0;                // [s] convergence hold used
  double tolerance_m = 0.0;           // [m] tolerance used (0 when unknown)
  int agents = 0, physical_drones = 0, followers = 0;
  int64_t ticks = 0;                  // ticks with any data
  std::optional<int64_t> first_utime, last_utime;

  std::vector<CollisionEpisode> collisions;
  std::optional<double> min_interdrone_m;
  int min_interdrone_a = 0, min_interdrone_b = 0;
  int64_t min_interdrone_utime = 0;
  std::optional<double> min_clearance_m;
  int min_clearance_id = 0;
  int64_t min_clearance_utime = 0;

  std::optional<double> formation_error_max_m, formation_error_final_m;
  int64_t formation_error_max_utime = 0;
  std::optional<int64_t> convergence_utime;
  std::optional<double> formation_error_max_after_convergence_m;
  std::optional<double> formation_error_mean_after_convergence_m;
  // Wing span (physical drones across their mean direction of flight): once
  // formed and moving, the narrowest during an avoidance episode, and the
  // median outside them (the shape's own span).
  std::optional<double> wing_span_min_avoiding_m, wing_span_formed_m;
  int64_t wing_span_min_utime = 0;
  int64_t reconfiguring_ticks = 0;    // ticks in which some agent's eq. 17 term acted
  int64_t formation_error_samples = 0;

  std::vector<AvoidanceEpisode> avoidance;
  std::map<int, DroneMetrics> per_drone;
  AgentCounters agent_totals;
  SimCounters sim;
  std::vector<SimEvent> events;
  IngestStats ingest;
  Eigen::Vector3d extent_min_W = Eigen::Vector3d::Zero(), extent_max_W = Eigen::Vector3d::Zero();  // [m]
  bool has_extent = false;
  std::vector<std::string> warnings;
};

}  // namespace swarm::report
