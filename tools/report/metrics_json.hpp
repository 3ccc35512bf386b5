// metrics.json: the one place that names the keys. All times are simulation
// time in seconds (utime / 1e6), distances in metres, null where a value could
// not be computed from what was read. Top-level keys:
//
//   schema                        "swarm-report/1"
//   source                        {kind: "file"|"listen", path|url}
//   scenario, world_path          from run_info_t ("" when unknown)
//   run_info_seen                 bool
//   agents, physical_drones, followers   counts (run_info_t, else agents seen)
//   ticks                         ticks with any state or pose
//   sim_time_start_s, sim_time_end_s, duration_s   [s] first/last tick with data, their difference
//   tolerance_m, hold_s           [m], [s] used for convergence and recovery
//   collisions                    collision episodes (sim_event_t KIND_COLLISION_*, merged per pair/tick run)
//   collisions_obstacle, collisions_drone   the split
//   collision_episodes            [{kind, drone_id, other_id, start_s, end_s, events, max_penetration_m, p_W}]
//   min_interdrone_distance_m     [m] closest pair of drone centres in one tick; min_interdrone_pair [a,b], min_interdrone_time_s
//   min_obstacle_clearance_m      [m] min drone_state_t.clearance_m; min_obstacle_clearance_drone, ..._time_s
//   formation_error_max_m, formation_error_max_time_s, formation_error_final_m   [m] sqrt(sum_followers |p_i - p*_i|^2)
//   formation_error_max_after_convergence_m      [m] max from convergence_time_s on
//   formation_error_mean_after_convergence_m     [m] mean over the ticks from convergence_time_s on
//   wing_span_formed_m            [m] median span of the drones across their mean direction of flight, once formed
//                                 and outside avoidance episodes (the shape's own span; null when never formed)
//   wing_span_min_avoiding_m      [m] narrowest span during an avoidance episode once formed; wing_span_min_time_s
//   reconfiguring_ticks           ticks in which some agent had FLAG_RECONFIGURING (paper eq. 17 acted)
//   formation_error_samples       ticks where the formation error could be computed (all followers' states + affine)
//   convergence_time_s            [s] first t with error < tolerance on all of [t, t + hold_s]; null if never
//   deadline_misses               sum over agents of agent_status_t.deadline_misses (latest per process)
//   deadlines_skipped             sum over agents of periods skipped after an overrun (each also a deadline miss)
//   messages_dropped              numbers never received (SequenceTracker): agents' msgs_lost + simulator's
//                                 commands_lost + holes in the recording itself (drone_state_t ticks,
//                                 agent_pose_t seq); detail in messages_dropped_detail
//   messages_late                 the same streams' messages that arrived after a later one (not dropped); detail
//   messages_duplicate            the same streams' messages whose number arrived before; detail
//   publish_failed                publishes LCM refused, agents' + simulator's (Bus publish_failed); detail
//   messages_rejected             agents' msgs_rejected + simulator's msgs_rejected + commands_rejected; detail
//   barrier_timeouts              agents' + simulator's; detail
//   failsafe_events               KIND_FAILSAFE_HOVER + KIND_FAILSAFE_LAND; failsafe_detail {hover, land, resumed, agent_lost}
//   avoidance                     [{start_s, end_s, duration_s, agents, peak_formation_error_m, recovered_at_s,
//                                   recovery_time_s, peak_error_until_recovered_m}]
//   avoidance_episodes            count
//   peak_error_during_avoidance_m [m] max over episodes (null without episodes)
//   recovery_time_s               [s] worst over episodes (null without episodes or when one never recovered)
//   all_recovered                 bool (true without episodes)
//   per_drone                     {"<id>": {...}} see droneJson()
//   sim_status                    last sim_status_t fields (null if none)
//   decode                        {decoded, foreign_channel, undecodable (incl. guard + exceptions), id_mismatch,
//                                  rejected_by_guard, decode_exceptions, unwrapped_envelopes, bad_envelopes,
//                                  per_kind, late_messages,
//                                  implausible_messages, duplicate_messages, incomplete_ticks,
//                                  ticks_without_affine, run_info_messages, run_info_changes}
//   log                           {path, events, bytes, corrupt_regions, skipped_bytes, truncated, damaged, damage}
//                                 (file source only)
//   warnings                      [strings]
//   outputs                       {dir, csv_every_ticks, images, notes} (added by swarm-report)
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "run_decoder.hpp"
#include "run_timeline.hpp"
#include "run_metrics.hpp"

namespace swarm::report {

struct SourceInfo {
  std::string kind;      // "file" or "listen"
  std::string location;  // path or LCM URL
};

/// Reader statistics of a log file (LogReader) in plain values.
struct LogDamage {
  int64_t events = 0, bytes = 0, corrupt_regions = 0, skipped_bytes = 0;
  bool truncated_tail = false;
  std::string report;  // LogReader::damageReport()
};

using logio::GuardStats;

nlohmann::json metricsJson(const RunMetrics& m, const SourceInfo& source, const logio::DecodeStats& decode,
                           const GuardStats& guard, const LogDamage* log);

/// What the log is made of: {total_bytes, range_scan_bytes, by_kind: {KIND:
/// {events, bytes, share}}} (share of total_bytes; kinds as channelKind, other
/// channels under their own name).
nlohmann::json logSizeJson(const logio::RunTimeline& timeline);

/// Per-agent object: id, role, physical, samples, min_clearance_m, min_distance_to_drone_m,
/// nearest_drone_id, max_tracking_error_m, final_tracking_error_m, path_length_m, max_speed_m_s,
/// max_accel_cmd_m_s2, deadline_misses, msgs_lost, msgs_rejected, barrier_timeouts, msgs_received,
/// msgs_sent, ticks, processes, collisions, collided_ticks, avoiding_time_s, failsafe_events,
/// observed_state_gaps, observed_pose_gaps.
nlohmann::json droneJson(const DroneMetrics& d, double dt_s);

/// Recovery time [s] of an episode (recovered - end), or nullopt.
std::optional<double> recoveryTimeS(const AvoidanceEpisode& ep);

}  // namespace swarm::report
