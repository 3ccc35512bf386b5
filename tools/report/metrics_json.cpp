#include "metrics_json.hpp"

#include <algorithm>

namespace swarm::report {

// Field names are the JSON keys.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SimCounters, tick, physical_drones, drones_in_failsafe, realtime_factor,
                                   tick_cost_mean_us, tick_cost_max_us, commands_applied, commands_rejected,
                                   barrier_timeouts, commands_lost, commands_late, commands_duplicate, msgs_rejected,
                                   msgs_sent, msgs_publish_failed)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(IngestStats, late_messages, implausible_messages, duplicate_messages,
                                   incomplete_ticks, ticks_without_affine, run_info_messages, run_info_changes)

namespace {

using nlohmann::json;

double sec(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

template <class T>
json opt(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}
json optSec(const std::optional<int64_t>& v) { return v ? json(sec(*v)) : json(nullptr); }

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

const char* contactName(ContactKind k) { return k == ContactKind::kDrone ? "drone" : "obstacle"; }

constexpr int8_t kKindFailsafeHover = 3, kKindFailsafeLand = 4, kKindCommandResumed = 5, kKindAgentLost = 6;

}  // namespace

std::optional<double> recoveryTimeS(const AvoidanceEpisode& ep) {
  if (!ep.recovered_utime) return std::nullopt;
  return sec(*ep.recovered_utime - ep.end_utime);
}

json droneJson(const DroneMetrics& d, double dt_s) {
  return json{{"id", d.id},
              {"role", roleName(d.role)},
              {"physical", d.physical},
              {"samples", d.samples},
              {"min_clearance_m", opt(d.min_clearance_m)},
              {"min_distance_to_drone_m", opt(d.min_distance_to_drone_m)},
              {"nearest_drone_id", d.nearest_drone_id ? json(d.nearest_drone_id) : json(nullptr)},
              {"max_tracking_error_m", opt(d.max_tracking_error_m)},
              {"final_tracking_error_m", opt(d.final_tracking_error_m)},
              {"path_length_m", d.path_length_m},
              {"max_speed_m_s", opt(d.max_speed_m_s)},
              {"max_accel_cmd_m_s2", opt(d.max_accel_cmd_m_s2)},
              {"deadline_misses", d.counters.deadline_misses},
              {"msgs_lost", d.counters.msgs_lost},
              {"msgs_late", d.counters.msgs_late},
              {"msgs_duplicate", d.counters.msgs_duplicate},
              {"msgs_publish_failed", d.counters.msgs_publish_failed},
              {"deadlines_skipped", d.counters.deadlines_skipped},
              {"msgs_rejected", d.counters.msgs_rejected},
              {"barrier_timeouts", d.counters.barrier_timeouts},
              {"msgs_received", d.counters.msgs_received},
              {"msgs_sent", d.counters.msgs_sent},
              {"ticks", d.counters.ticks},
              {"processes", d.processes},
              {"collisions", d.collisions},
              {"collided_ticks", d.collided_ticks},
              {"avoiding_time_s", static_cast<double>(d.avoiding_ticks) * dt_s},
              {"reconfiguring_ticks", d.reconfiguring_ticks},
              {"failsafe_events", d.failsafe_events},
              {"observed_state_gaps", d.observed_state_gaps},
              {"observed_pose_gaps", d.observed_pose_gaps},
              {"observed_late", d.observed_late},
              {"observed_duplicate", d.observed_duplicate}};
}

namespace {

// Contacts: obstacle and drone collisions, each episode.
void addCollisions(const RunMetrics& m, json& j) {
  int obstacle = 0, drone = 0;
  json episodes = json::array();
  for (const CollisionEpisode& c : m.collisions) {
    (c.kind == ContactKind::kDrone ? drone : obstacle) += 1;
    episodes.push_back({{"kind", contactName(c.kind)},
                        {"drone_id", c.drone_id},
                        {"other_id", c.kind == ContactKind::kDrone ? json(c.other_id) : json(nullptr)},
                        {"start_s", sec(c.start_utime)},
                        {"end_s", sec(c.end_utime)},
                        {"events", c.events},
                        {"max_penetration_m", c.max_value},
                        {"p_W", vec(c.p_W)}});
  }
  j["collisions"] = obstacle + drone;
  j["collisions_obstacle"] = obstacle;
  j["collisions_drone"] = drone;
  j["collision_episodes"] = episodes;
}

// Lost, late, duplicate, failed, refused and barrier timeouts, with where each came from.
void addMessageCounts(const RunMetrics& m, json& j) {
  int64_t state_gaps = 0, pose_gaps = 0, rec_late = 0, rec_dup = 0;
  for (const auto& [id, d] : m.per_drone) {
    state_gaps += d.observed_state_gaps;
    pose_gaps += d.observed_pose_gaps;
    rec_late += d.observed_late;
    rec_dup += d.observed_duplicate;
  }
  const AgentCounters& a = m.agent_totals;
  j["deadline_misses"] = a.deadline_misses;
  j["deadlines_skipped"] = a.deadlines_skipped;
  // Lost, late and duplicate are three counts (SequenceTracker's rule): a
  // message overtaken by a later one is late, not dropped.
  j["messages_dropped"] = a.msgs_lost + m.sim.commands_lost + state_gaps + pose_gaps;
  j["messages_dropped_detail"] = {{"agents_msgs_lost", a.msgs_lost},
                                  {"sim_commands_lost", m.sim.commands_lost},
                                  {"recording_state_gaps", state_gaps},
                                  {"recording_pose_gaps", pose_gaps}};
  j["messages_late"] = a.msgs_late + m.sim.commands_late + rec_late;
  j["messages_late_detail"] = {
      {"agents_msgs_late", a.msgs_late}, {"sim_commands_late", m.sim.commands_late}, {"recording", rec_late}};
  j["messages_duplicate"] = a.msgs_duplicate + m.sim.commands_duplicate + rec_dup;
  j["messages_duplicate_detail"] = {{"agents_msgs_duplicate", a.msgs_duplicate},
                                    {"sim_commands_duplicate", m.sim.commands_duplicate},
                                    {"recording", rec_dup}};
  j["publish_failed"] = a.msgs_publish_failed + m.sim.msgs_publish_failed;
  j["publish_failed_detail"] = {{"agents", a.msgs_publish_failed}, {"simulator", m.sim.msgs_publish_failed}};
  j["messages_rejected"] = a.msgs_rejected + m.sim.msgs_rejected + m.sim.commands_rejected;
  j["messages_rejected_detail"] = {{"agents_msgs_rejected", a.msgs_rejected},
                                   {"sim_msgs_rejected", m.sim.msgs_rejected},
                                   {"sim_commands_rejected", m.sim.commands_rejected}};
  j["barrier_timeouts"] = a.barrier_timeouts + m.sim.barrier_timeouts;
  j["barrier_timeouts_detail"] = {{"agents", a.barrier_timeouts}, {"simulator", m.sim.barrier_timeouts}};
}

void addFailsafes(const RunMetrics& m, json& j) {
  int hover = 0, land = 0, resumed = 0, lost = 0;
  for (const SimEvent& e : m.events) {
    hover += e.kind == kKindFailsafeHover;
    land += e.kind == kKindFailsafeLand;
    resumed += e.kind == kKindCommandResumed;
    lost += e.kind == kKindAgentLost;
  }
  j["failsafe_events"] = hover + land;
  j["failsafe_detail"] = {{"hover", hover}, {"land", land}, {"resumed", resumed}, {"agent_lost", lost}};
}

// Avoidance episodes: peak error while avoiding and the recovery after each.
void addAvoidance(const RunMetrics& m, json& j) {
  json avoidance = json::array();
  std::optional<double> peak, worst_recovery;
  bool all_recovered = true;
  for (const AvoidanceEpisode& ep : m.avoidance) {
    const std::optional<double> rec = recoveryTimeS(ep);
    avoidance.push_back({{"start_s", sec(ep.start_utime)},
                         {"end_s", sec(ep.end_utime)},
                         {"duration_s", sec(ep.end_utime - ep.start_utime)},
                         {"agents", ep.agents},
                         {"peak_formation_error_m", opt(ep.peak_error_m)},
                         {"recovered_at_s", optSec(ep.recovered_utime)},
                         {"recovery_time_s", opt(rec)},
                         {"peak_error_until_recovered_m", opt(ep.peak_error_until_recovered_m)}});
    if (ep.peak_error_m) peak = std::max(peak.value_or(*ep.peak_error_m), *ep.peak_error_m);
    if (!rec) all_recovered = false;
    else worst_recovery = std::max(worst_recovery.value_or(*rec), *rec);
  }
  j["avoidance"] = avoidance;
  j["avoidance_episodes"] = m.avoidance.size();
  j["peak_error_during_avoidance_m"] = opt(peak);
  j["recovery_time_s"] = all_recovered ? opt(worst_recovery) : json(nullptr);
  j["all_recovered"] = all_recovered;
}

// What the reader decoded and refused, and the log file's damage.
void addDecodeAndLog(const SourceInfo& source, const logio::DecodeStats& decode, const GuardStats& guard,
                     const RunMetrics& m, const LogDamage* log, json& j) {
  j["decode"] = {{"decoded", decode.decoded},
                 {"foreign_channel", decode.foreign_channel},
                 {"logger_warmup", decode.logger_warmup},
                 {"undecodable", decode.undecodable + guard.rejected_by_guard + guard.decode_exceptions + guard.bad_envelopes},
                 {"id_mismatch", decode.id_mismatch},
                 {"rejected_by_guard", guard.rejected_by_guard},
                 {"decode_exceptions", guard.decode_exceptions},
                 {"unwrapped_envelopes", guard.unwrapped_envelopes},
                 {"bad_envelopes", guard.bad_envelopes},
                 {"per_kind", decode.per_kind}};
  j["decode"].update(json(m.ingest));
  if (log)
    j["log"] = {{"path", source.location},
                {"events", log->events},
                {"bytes", log->bytes},
                {"corrupt_regions", log->corrupt_regions},
                {"skipped_bytes", log->skipped_bytes},
                {"truncated", log->truncated_tail},
                {"damaged", log->corrupt_regions > 0 || log->truncated_tail},
                {"damage", log->report}};
}

}  // namespace

json metricsJson(const RunMetrics& m, const SourceInfo& source, const logio::DecodeStats& decode,
                 const GuardStats& guard, const LogDamage* log) {
  json j;
  j["schema"] = "swarm-report/1";
  j["source"] = {{"kind", source.kind}, {source.kind == "file" ? "path" : "url", source.location}};
  j["scenario"] = m.run ? m.run->scenario_name : "";
  j["world_path"] = m.run ? m.run->world_path : "";
  j["run_info_seen"] = m.run.has_value();
  j["agents"] = m.agents;
  j["physical_drones"] = m.physical_drones;
  j["followers"] = m.followers;
  j["ticks"] = m.ticks;
  j["sim_time_start_s"] = optSec(m.first_utime);
  j["sim_time_end_s"] = optSec(m.last_utime);
  j["duration_s"] = m.first_utime ? sec(*m.last_utime - *m.first_utime) : 0.0;
  j["tolerance_m"] = m.tolerance_m > 0 ? json(m.tolerance_m) : json(nullptr);
  j["hold_s"] = m.hold_s;

  addCollisions(m, j);

  j["min_interdrone_distance_m"] = opt(m.min_interdrone_m);
  j["min_interdrone_pair"] = m.min_interdrone_m ? json::array({m.min_interdrone_a, m.min_interdrone_b}) : json(nullptr);
  j["min_interdrone_time_s"] = m.min_interdrone_m ? json(sec(m.min_interdrone_utime)) : json(nullptr);
  j["min_obstacle_clearance_m"] = opt(m.min_clearance_m);
  j["min_obstacle_clearance_drone"] = m.min_clearance_m ? json(m.min_clearance_id) : json(nullptr);
  j["min_obstacle_clearance_time_s"] = m.min_clearance_m ? json(sec(m.min_clearance_utime)) : json(nullptr);

  j["formation_error_max_m"] = opt(m.formation_error_max_m);
  j["formation_error_max_time_s"] = m.formation_error_max_m ? json(sec(m.formation_error_max_utime)) : json(nullptr);
  j["formation_error_final_m"] = opt(m.formation_error_final_m);
  j["formation_error_max_after_convergence_m"] = opt(m.formation_error_max_after_convergence_m);
  j["formation_error_mean_after_convergence_m"] = opt(m.formation_error_mean_after_convergence_m);
  j["wing_span_formed_m"] = opt(m.wing_span_formed_m);
  j["wing_span_min_avoiding_m"] = opt(m.wing_span_min_avoiding_m);
  j["wing_span_min_time_s"] = m.wing_span_min_avoiding_m ? json(sec(m.wing_span_min_utime)) : json(nullptr);
  j["reconfiguring_ticks"] = m.reconfiguring_ticks;
  j["formation_error_samples"] = m.formation_error_samples;
  j["convergence_time_s"] = optSec(m.convergence_utime);

  addMessageCounts(m, j);

  addFailsafes(m, j);

  addAvoidance(m, j);

  const double dt_s = m.run && m.run->dt_control_s > 0 ? m.run->dt_control_s : 0.01;
  json per = json::object();
  for (const auto& [id, d] : m.per_drone) per[std::to_string(id)] = droneJson(d, dt_s);
  j["per_drone"] = per;

  j["sim_status"] = m.sim.seen ? json(m.sim) : json(nullptr);
  addDecodeAndLog(source, decode, guard, m, log, j);
  j["warnings"] = m.warnings;
  return j;
}

json logSizeJson(const logio::RunTimeline& timeline) {
  int64_t total = 0;
  for (const auto& [ch, s] : timeline.channelSizes()) total += s.bytes;
  const auto share = [&](int64_t bytes) { return total > 0 ? static_cast<double>(bytes) / static_cast<double>(total) : 0.0; };
  json kinds = json::object();
  for (const auto& [kind, s] : timeline.sizesByKind())
    kinds[kind] = {{"events", s.events}, {"bytes", s.bytes}, {"share", share(s.bytes)}};
  return {{"total_bytes", total},
          {"range_scan_bytes", timeline.rangeScanBytes()},
          {"range_scan_share", share(timeline.rangeScanBytes())},
          {"by_kind", kinds}};
}

}  // namespace swarm::report
