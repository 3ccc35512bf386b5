#include "timing_output.hpp"

#include <cstdio>
#include <string>

namespace swarm::timing {
namespace {

using nlohmann::json;

json pctJson(const Percentiles& p) {
  return {{"count", p.count}, {"mean", p.mean}, {"p50", p.p50}, {"p99", p.p99}, {"max", p.max}};
}

json spreadJson(const Spread& s) { return {{"median", s.median}, {"mean", s.mean}, {"max", s.max}}; }

json loopJson(const LoopFigures& f) {
  return {{"in_effect", f.in_effect},
          {"lateness_us", pctJson(f.lateness_us)},
          {"period_us", pctJson(f.period_us)},
          {"period_p99_error_us", f.period_p99_error_us},
          {"misses", f.misses}};
}

json useJson(const std::optional<WindowUse>& u) {
  if (!u) return nullptr;
  return {{"cpu_cores", u->cpu_cores},
          {"wakeups_per_s", u->wakeups_per_s},
          {"vm_rss_kb", u->vm_rss_kb},
          {"rss_anon_kb", u->rss_anon_kb},
          {"pss_kb", u->pss_kb >= 0 ? json(u->pss_kb) : json(nullptr)}};
}

json agentJson(const AgentFigures& a) {
  return {{"id", a.id},
          {"pid", a.pid},
          {"done", a.done},
          {"realtime_reported", a.realtime},
          {"scheduling_proc", a.scheduling},
          {"mlocked", a.mlocked},
          {"cpus", a.cpus},
          {"ticks", a.ticks},
          {"deadline_misses", a.deadline_misses},
          {"deadlines_skipped", a.deadlines_skipped},
          {"tick_rate_hz", a.tick_rate_hz},
          {"period_us", {{"mean", a.period_mean_us}, {"p99", a.period_p99_us}, {"max", a.period_max_us}}},
          {"lateness_us", {{"p50", a.lateness_p50_us}, {"p99", a.lateness_p99_us}, {"max", a.lateness_max_us}}},
          {"compute_us", {{"mean", a.compute_mean_us}, {"max", a.compute_max_us}}},
          {"msgs_received", a.msgs_received},
          {"msgs_sent", a.msgs_sent},
          {"msgs_lost", a.msgs_lost},
          {"msgs_late", a.msgs_late},
          {"msgs_duplicate", a.msgs_duplicate},
          {"msgs_publish_failed", a.msgs_publish_failed},
          {"msgs_rejected", a.msgs_rejected},
          {"receive_rate_hz", a.receive_rate_hz},
          {"use", useJson(a.use)}};
}

json auditJson(const LogAudit& a) {
  json pubs = json::array();
  for (const PublisherAudit& p : a.publishers)
    if (!p.exact || p.missing() != 0 || p.seq_gaps != 0 || p.publish_failed != 0)
      pubs.push_back({{"publisher", p.name},
                      {"reported", p.reported},
                      {"logged", p.logged},
                      {"missing", p.missing()},
                      {"publish_failed", p.publish_failed},
                      {"seq_gaps", p.seq_gaps},
                      {"seq_late", p.seq_late},
                      {"seq_duplicate", p.seq_duplicate},
                      {"exact", p.exact}});
  return {{"complete", a.complete()},
          {"publishers", a.publishers.size()},
          {"reported", a.reported},
          {"logged", a.logged},
          {"missing", a.missing},
          {"publish_failed", a.publish_failed},
          {"seq_gaps", a.seq_gaps},
          {"seq_late", a.seq_late},
          {"seq_duplicate", a.seq_duplicate},
          {"inexact_publishers", a.inexact_publishers},
          {"kernel_udp",
           {{"valid", a.kernel.valid},
            {"in_datagrams", a.kernel.in_datagrams},
            {"rcvbuf_errors", a.kernel.rcvbuf_errors},
            {"in_errors", a.kernel.in_errors},
            {"no_ports", a.kernel.no_ports},
            {"out_datagrams", a.kernel.out_datagrams}}},
          {"publishers_not_complete", pubs}};
}

std::string ratioText(double a, double b) {
  if (b <= 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2fx", a / b);
  return buf;
}

std::string countsText(const std::map<std::string, int>& m) {
  std::string out;
  for (const auto& [k, n] : m) out += (out.empty() ? "" : "; ") + k + " x" + std::to_string(n);
  return out.empty() ? "-" : out;
}

}  // namespace

json ratioJson(double a, double b) { return b > 0 ? json(a / b) : json(nullptr); }

json timingJson(const TimingResult& r) {
  json j;
  j["schema"] = "swarm-timing/1";
  j["scenario"] = r.scenario_name;
  j["scenario_path"] = r.opt.scenario;
  j["agents"] = r.agent_ids.size();
  j["physical_drones"] = r.physical;
  j["mode"] = r.opt.mode;
  j["duration_s"] = r.opt.duration_s;
  j["lcm_url"] = r.lcm_url;
  j["run_dir"] = r.opt.run_dir;
  j["launch_exit_code"] = r.launch.exit_code;
  j["launch_wall_s"] = r.launch.wall_s;
  j["error"] = r.error.empty() ? json(nullptr) : json(r.error);
  j["measured"] = r.error.empty();
  j["window"] = {{"from_wall_us", r.from_wall_us},
                 {"to_wall_us", r.to_wall_us},
                 {"seconds", (r.to_wall_us - r.from_wall_us) * 1e-6},
                 {"warmup_s", r.opt.warmup_s}};
  j["requested"] = {{"fifo", r.opt.fifo}, {"sim_fifo", r.opt.sim_fifo}, {"mlock", r.opt.mlock}, {"pin", r.opt.pin}};
  j["in_effect"] = {
      {"simulator",
       {{"reported", r.sim.last.realtime}, {"proc", r.sim.scheduling}, {"mlocked", r.sim.mlocked}, {"cpus", r.sim.cpus}}},
      {"agents",
       {{"reported", r.fleet.realtime_reported},
        {"proc", r.fleet.scheduling_seen},
        {"mlocked", r.fleet.mlocked},
        {"cpus", r.fleet.cpus_seen}}}};
  const FleetFigures& f = r.fleet;
  j["fleet"] = {{"agents", f.agents},
                {"ticks", f.ticks},
                {"deadline_misses", f.deadline_misses},
                {"deadlines_skipped", f.deadlines_skipped},
                {"deadlines", f.deadlines},
                {"miss_rate", f.miss_rate},
                {"miss_rate_counts", "deadline_misses / deadlines: late ticks and skipped periods (strict)"},
                {"tick_rate_hz", spreadJson(f.tick_rate_hz)},
                {"tick_rate_min_hz", f.tick_rate_min_hz},
                {"msgs_lost", f.msgs_lost},
                {"msgs_late", f.msgs_late},
                {"msgs_duplicate", f.msgs_duplicate},
                {"msgs_publish_failed", f.msgs_publish_failed},
                {"loop_rate_hz", f.loop_rate_hz},
                {"loop_rate_min_hz", f.loop_rate_min_hz},
                {"period_p99_error_us", spreadJson(f.period_p99_error_us)},
                {"period_max_us", f.period_max_us},
                {"lateness_p50_us", spreadJson(f.lateness_p50_us)},
                {"lateness_p99_us", spreadJson(f.lateness_p99_us)},
                {"lateness_max_us", f.lateness_max_us},
                {"compute_mean_us", spreadJson(f.compute_mean_us)},
                {"compute_max_us", f.compute_max_us},
                {"receive_rate_hz", spreadJson(f.receive_rate_hz)},
                {"cpu_cores", spreadJson(f.cpu_cores)},
                {"wakeups_per_s", spreadJson(f.wakeups_per_s)},
                {"vm_rss_mb", spreadJson(f.vm_rss_mb)},
                {"rss_anon_mb", spreadJson(f.rss_anon_mb)},
                {"pss_mb", spreadJson(f.pss_mb)},
                {"agents_without_final_status", f.not_done}};
  json per = json::array();
  for (const AgentFigures& a : r.agents) per.push_back(agentJson(a));
  j["per_agent"] = per;
  const swarmmsg::sim_status_t& s = r.sim.last;
  j["end_to_end_us"] = {{"source", "simulator: SWARM_SENSE_<i> of tick k published -> first SWARM_CMD_<i> of tick k received"},
                        {"p50", s.cmd_latency_p50_us},
                        {"p99", s.cmd_latency_p99_us},
                        {"max", s.cmd_latency_max_us},
                        {"samples", s.cmd_latency_samples}};
  j["simulator"] = {{"seen", r.sim.seen},
                    {"realtime_factor", s.realtime_factor},
                    {"tick_cost_us", {{"mean", s.tick_cost_mean_us}, {"p99", s.tick_cost_p99_us}, {"max", s.tick_cost_max_us}}},
                    {"tick_lateness_us", {{"p50", s.tick_late_p50_us}, {"p99", s.tick_late_p99_us}, {"max", s.tick_late_max_us}}},
                    {"ticks_overrun", s.ticks_overrun},
                    {"commands_applied", s.commands_applied},
                    {"commands_rejected", s.commands_rejected},
                    {"commands_lost", s.commands_lost},
                    {"commands_late", s.commands_late},
                    {"commands_duplicate", s.commands_duplicate},
                    {"msgs_publish_failed", s.msgs_publish_failed},
                    {"use", useJson(r.sim.use)}};
  j["logger"] = useJson(r.logger);
  json b;
  if (r.loop_other) b["sleep_loop_sched_other"] = loopJson(*r.loop_other);
  if (r.loop_fifo) b["sleep_loop_fifo_mlock"] = loopJson(*r.loop_fifo);
  if (r.round_trip)
    b["lcm_round_trip"] = {{"in_effect", r.round_trip->in_effect},
                           {"rtt_us", pctJson(r.round_trip->rtt_us)},
                           {"sent", r.round_trip->sent},
                           {"answered", r.round_trip->answered}};
  j["baselines"] = b.is_null() ? json::object() : b;
  // Ratios: the project's figure over the baseline of the same scheduling class.
  const std::optional<LoopFigures>& base = r.opt.fifo ? r.loop_fifo : r.loop_other;
  json ratios = json::object();
  if (base) {
    ratios["baseline"] = base->in_effect;
    ratios["lateness_p50"] = ratioJson(f.lateness_p50_us.median, base->lateness_us.p50);
    ratios["lateness_p99"] = ratioJson(f.lateness_p99_us.median, base->lateness_us.p99);
    ratios["lateness_max"] = ratioJson(f.lateness_max_us, base->lateness_us.max);
    ratios["period_p99_error"] = ratioJson(f.period_p99_error_us.median, base->period_p99_error_us);
  }
  if (r.round_trip) {
    ratios["end_to_end_p50_over_round_trip_p50"] = ratioJson(s.cmd_latency_p50_us, r.round_trip->rtt_us.p50);
    ratios["end_to_end_p99_over_round_trip_p99"] = ratioJson(s.cmd_latency_p99_us, r.round_trip->rtt_us.p99);
    ratios["end_to_end_max_over_round_trip_max"] = ratioJson(s.cmd_latency_max_us, r.round_trip->rtt_us.max);
  }
  j["ratios"] = ratios;
  json msgs;
  msgs["audit"] = auditJson(r.audit);
  msgs["log_audit"] = r.channel_audit;
  if (r.metrics.is_object()) {
    msgs["report_messages_dropped"] = r.metrics.value("messages_dropped", json(nullptr));
    msgs["report_messages_dropped_detail"] = r.metrics.value("messages_dropped_detail", json(nullptr));
    msgs["report_deadline_misses"] = r.metrics.value("deadline_misses", json(nullptr));
  }
  j["messages"] = msgs;
  return j;
}

void printTimingTable(const TimingResult& r, bool per_agent, std::ostream& out) {
  char line[512];
  const FleetFigures& f = r.fleet;
  const swarmmsg::sim_status_t& s = r.sim.last;
  std::snprintf(line, sizeof line, "swarm-timing: %s, %zu agents (%d physical), %s, %.0f s; figures over %.1f s of flight\n",
                r.scenario_name.c_str(), r.agent_ids.size(), r.physical, r.opt.mode.c_str(), r.opt.duration_s,
                (r.to_wall_us - r.from_wall_us) * 1e-6);
  out << line;
  if (!r.error.empty()) {
    // No table: a table of zeros or of ratios of zeros would read as a result.
    out << "  not measured: " << r.error << "\n";
    if (r.channel_audit.is_object())
      out << "  log audit: " << r.channel_audit.value("status", std::string("?")) << ", "
          << r.channel_audit.value("logged", int64_t{0}) << " logged of " << r.channel_audit.value("published", int64_t{0})
          << " published, " << r.channel_audit.value("missing", int64_t{0}) << " missing\n";
    return;
  }
  out << "  in effect  simulator: " << (s.realtime.empty() ? "-" : s.realtime) << "  | /proc: " << r.sim.scheduling
      << (r.sim.mlocked ? ", mlocked" : "") << ", cpus " << r.sim.cpus << "\n";
  out << "             agents:    " << countsText(f.realtime_reported) << "  | /proc: " << countsText(f.scheduling_seen)
      << ", mlocked " << f.mlocked << "/" << f.agents << ", cpus " << countsText(f.cpus_seen) << "\n";
  const std::optional<LoopFigures>& base = r.opt.fifo ? r.loop_fifo : r.loop_other;
  if (base) out << "             baseline loop: " << base->in_effect << "\n";
  out << "\n";
  std::snprintf(line, sizeof line, "  %-34s %12s %12s | %12s %9s\n", "agent loop", "median agent", "worst agent",
                "bare loop", "ratio");
  out << line;
  auto row = [&](const char* name, double med, double worst, double bare, bool has_bare) {
    std::snprintf(line, sizeof line, "  %-34s %12.1f %12.1f | %12s %9s\n", name, med, worst,
                  has_bare ? std::to_string(static_cast<long long>(std::llround(bare))).c_str() : "-",
                  has_bare ? ratioText(med, bare).c_str() : "-");
    out << line;
  };
  const bool hb = base.has_value();
  std::snprintf(line, sizeof line, "  %-34s %12.3f %12.3f | %12s %9s\n", "loop rate [Hz] (mean, slowest)", f.loop_rate_hz,
                f.loop_rate_min_hz, hb ? "" : "-", "");
  out << line;
  std::snprintf(line, sizeof line, "  %-34s %12.3f %12.3f | %12s %9s\n", "achieved tick rate [Hz] (median, min)",
                f.tick_rate_hz.median, f.tick_rate_min_hz, "", "");
  out << line;
  row("period p99 error [us]", f.period_p99_error_us.median, f.period_p99_error_us.max,
      hb ? base->period_p99_error_us : 0, hb);
  row("period max [us]", f.period_max_us, f.period_max_us, hb ? base->period_us.max : 0, hb);
  row("wake-up lateness p50 [us]", f.lateness_p50_us.median, f.lateness_p50_us.max, hb ? base->lateness_us.p50 : 0, hb);
  row("wake-up lateness p99 [us]", f.lateness_p99_us.median, f.lateness_p99_us.max, hb ? base->lateness_us.p99 : 0, hb);
  row("wake-up lateness max [us]", f.lateness_max_us, f.lateness_max_us, hb ? base->lateness_us.max : 0, hb);
  row("compute mean [us]", f.compute_mean_us.median, f.compute_mean_us.max, 0, false);
  row("compute max [us]", f.compute_max_us, f.compute_max_us, 0, false);
  row("receive rate [msg/s per agent]", f.receive_rate_hz.median, f.receive_rate_hz.max, 0, false);
  row("wake-ups [/s per agent, all threads]", f.wakeups_per_s.median, f.wakeups_per_s.max, 0, false);
  row("CPU [% of one core]", 100 * f.cpu_cores.median, 100 * f.cpu_cores.max, 0, false);
  row("VmRSS [MB]", f.vm_rss_mb.median, f.vm_rss_mb.max, 0, false);
  row("RssAnon (private) [MB]", f.rss_anon_mb.median, f.rss_anon_mb.max, 0, false);
  row("Pss (shared pages split) [MB]", f.pss_mb.median, f.pss_mb.max, 0, false);
  std::snprintf(line, sizeof line,
                "  deadline misses (strict): %lld of %lld deadlines (%.3f%%): %lld ticks executed, %lld periods skipped",
                static_cast<long long>(f.deadline_misses), static_cast<long long>(f.deadlines), 100 * f.miss_rate,
                static_cast<long long>(f.ticks), static_cast<long long>(f.deadlines_skipped));
  out << line;
  if (base)
    out << "; bare loop " << base->misses << " of " << base->lateness_us.count << " wake-ups a whole period late";
  out << "\n\n";

  std::snprintf(line, sizeof line, "  %-34s %9s %9s %9s %9s\n", "end to end [us]", "p50", "p99", "max", "samples");
  out << line;
  std::snprintf(line, sizeof line, "  %-34s %9.0f %9.0f %9.0f %9lld\n", "state published -> command received",
                s.cmd_latency_p50_us, s.cmd_latency_p99_us, s.cmd_latency_max_us,
                static_cast<long long>(s.cmd_latency_samples));
  out << line;
  if (r.round_trip) {
    const Percentiles& p = r.round_trip->rtt_us;
    std::snprintf(line, sizeof line, "  %-34s %9.0f %9.0f %9.0f %9lld   (%s, %lld/%lld answered)\n", "bare LCM round trip",
                  p.p50, p.p99, p.max, static_cast<long long>(p.count), r.round_trip->in_effect.c_str(),
                  static_cast<long long>(r.round_trip->answered), static_cast<long long>(r.round_trip->sent));
    out << line;
    std::snprintf(line, sizeof line, "  %-34s %9s %9s %9s\n", "ratio", ratioText(s.cmd_latency_p50_us, p.p50).c_str(),
                  ratioText(s.cmd_latency_p99_us, p.p99).c_str(), ratioText(s.cmd_latency_max_us, p.max).c_str());
    out << line;
  }
  out << "\n";
  std::snprintf(line, sizeof line,
                "  simulator: real-time factor %.4f; tick cost mean %.0f / p99 %.0f / max %.0f us; tick start late p50 %.0f / "
                "p99 %.0f / max %.0f us; %lld ticks a period late\n",
                s.realtime_factor, s.tick_cost_mean_us, s.tick_cost_p99_us, s.tick_cost_max_us, s.tick_late_p50_us,
                s.tick_late_p99_us, s.tick_late_max_us, static_cast<long long>(s.ticks_overrun));
  out << line;
  if (r.sim.use) {
    std::snprintf(line, sizeof line, "             CPU %.0f%% of one core, VmRSS %.1f MB", 100 * r.sim.use->cpu_cores,
                  r.sim.use->vm_rss_kb / 1024.0);
    out << line;
    if (r.logger)
      std::snprintf(line, sizeof line, "; lcm-logger CPU %.0f%%, VmRSS %.1f MB\n", 100 * r.logger->cpu_cores,
                    r.logger->vm_rss_kb / 1024.0);
    else
      std::snprintf(line, sizeof line, "\n");
    out << line;
  }
  const LogAudit& a = r.audit;
  std::snprintf(line, sizeof line,
                "  messages: %lld published (as reported), %lld publish failures, %lld in the log, %lld missing; in the log "
                "%lld sequence holes, %lld late, %lld duplicate; kernel UDP receive-buffer drops %lld%s\n",
                static_cast<long long>(a.reported), static_cast<long long>(a.publish_failed),
                static_cast<long long>(a.logged), static_cast<long long>(a.missing), static_cast<long long>(a.seq_gaps),
                static_cast<long long>(a.seq_late), static_cast<long long>(a.seq_duplicate),
                static_cast<long long>(a.kernel.rcvbuf_errors),
                a.inexact_publishers ? (" (" + std::to_string(a.inexact_publishers) + " publishers without a final count)").c_str()
                                     : "");
  out << line;
  std::snprintf(line, sizeof line,
                "            received: agents counted %lld neighbour poses lost, %lld late, %lld duplicate; simulator "
                "%lld commands lost, %lld late, %lld duplicate\n",
                static_cast<long long>(f.msgs_lost), static_cast<long long>(f.msgs_late),
                static_cast<long long>(f.msgs_duplicate), static_cast<long long>(s.commands_lost),
                static_cast<long long>(s.commands_late), static_cast<long long>(s.commands_duplicate));
  out << line;
  if (r.channel_audit.is_object())
    out << "            swarm-launch log audit: " << r.channel_audit.value("status", std::string("?")) << ", "
        << r.channel_audit.value("logged", int64_t{0}) << " logged of " << r.channel_audit.value("published", int64_t{0})
        << " published on every channel\n";
  if (r.metrics.is_object())
    out << "            swarm-report messages_dropped " << r.metrics.value("messages_dropped", json(nullptr)).dump() << " "
        << r.metrics.value("messages_dropped_detail", json(nullptr)).dump() << "\n";
  if (per_agent) {
    out << "\n";
    std::snprintf(line, sizeof line, "  %5s %7s %6s %6s %7s %9s %9s %9s %8s %8s %8s %8s %8s %9s %6s %6s\n", "id", "ticks",
                  "miss", "skip", "rate Hz", "per mean", "per p99", "per max", "late p50", "late p99", "late max", "cmp mean", "cmp max", "rx [/s]",
                  "cpu%", "rss MB");
    out << line;
    for (const AgentFigures& ag : r.agents) {
      std::snprintf(line, sizeof line,
                    "  %5d %7lld %6lld %6lld %7.2f %9.0f %9.0f %9.0f %8.0f %8.0f %8.0f %8.0f %8.0f %9.0f %6.1f %6.1f\n", ag.id,
                    static_cast<long long>(ag.ticks), static_cast<long long>(ag.deadline_misses),
                    static_cast<long long>(ag.deadlines_skipped), ag.tick_rate_hz, ag.period_mean_us,
                    ag.period_p99_us, ag.period_max_us, ag.lateness_p50_us, ag.lateness_p99_us, ag.lateness_max_us,
                    ag.compute_mean_us, ag.compute_max_us, ag.receive_rate_hz, ag.use ? 100 * ag.use->cpu_cores : 0.0,
                    ag.use ? ag.use->vm_rss_kb / 1024.0 : 0.0);
      out << line;
    }
  }
}

}  // namespace swarm::timing
