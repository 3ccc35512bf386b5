#include "sweep.hpp"

#include "launch_run.hpp"
#include "run_log.hpp"
#include "timing_run.hpp"

namespace swarm::bench {
namespace {

void fromTiming(const timing::TimingResult& r, SweepPoint& p) {
  p.physical = r.physical;
  p.error = r.error;
  if (!r.error.empty()) return;
  const timing::FleetFigures& f = r.fleet;
  const swarmmsg::sim_status_t& s = r.sim.last;
  p.realtime_factor = s.realtime_factor;
  p.ticks = f.ticks;
  p.deadline_misses = f.deadline_misses;
  p.deadlines = f.deadlines;
  p.deadlines_skipped = f.deadlines_skipped;
  p.miss_rate = f.miss_rate;
  p.tick_rate_min_hz = f.tick_rate_min_hz;
  p.loop_rate_min_hz = f.loop_rate_min_hz;
  p.lateness_p99_median_us = f.lateness_p99_us.median;
  p.lateness_max_us = f.lateness_max_us;
  if (r.loop_other) p.bare_lateness_p99_us = r.loop_other->lateness_us.p99;
  p.e2e_p50_us = s.cmd_latency_p50_us;
  p.e2e_p99_us = s.cmd_latency_p99_us;
  p.rx_median_hz = f.receive_rate_hz.median;
  p.rx_max_hz = f.receive_rate_hz.max;
  p.wakeups_median_hz = f.wakeups_per_s.median;
  p.wakeups_max_hz = f.wakeups_per_s.max;
  p.cpu_median = f.cpu_cores.median;
  p.cpu_max = f.cpu_cores.max;
  p.rss_median_mb = f.vm_rss_mb.median;
  p.rss_max_mb = f.vm_rss_mb.max;
  p.anon_median_mb = f.rss_anon_mb.median;
  p.pss_median_mb = f.pss_mb.median;
  p.sim_tick_mean_us = s.tick_cost_mean_us;
  p.sim_tick_p99_us = s.tick_cost_p99_us;
  if (r.sim.use) {
    p.sim_cpu = r.sim.use->cpu_cores;
    p.sim_rss_mb = r.sim.use->vm_rss_kb / 1024.0;
  }
  if (r.logger) p.logger_cpu = r.logger->cpu_cores;
  p.total_cpu = f.cpu_cores.mean * f.agents + p.sim_cpu + p.logger_cpu;
  p.msgs_missing = r.audit.missing;
  p.msgs_reported = r.audit.reported;
  p.kernel_drops = r.audit.kernel.rcvbuf_errors;
  p.publish_failed = r.audit.publish_failed;
  p.seq_holes = r.audit.seq_gaps;
  p.seq_late = r.audit.seq_late;
  p.seq_duplicate = r.audit.seq_duplicate;
}

// Lockstep: the simulator waits for every command of a tick before stepping,
// so simulated seconds per wall second is the whole system's throughput.
void lockstep(const SweepOptions& opt, int agents, SweepPoint& p) {
  timing::LaunchOptions l;
  l.bin_dir = opt.bin_dir;
  l.scenario = opt.scenario;
  l.agents = agents;
  l.mode = "lockstep";
  l.duration_s = opt.lockstep_duration_s;
  l.out_dir = opt.run_root + "/lockstep-" + std::to_string(agents);
  l.report = false;
  l.sample_period_s = 1.0;
  const timing::LaunchResult r = timing::runLaunch(l, 240 + 60 * opt.lockstep_duration_s);
  try {
    const timing::RunLog log = timing::readRunLog(l.out_dir + "/swarm.lcmlog");
    if (log.sim_last && log.sim_last->tick >= log.running_ticks && log.running_ticks > 0) {
      p.lockstep_factor = log.sim_last->realtime_factor;
      return;
    }
    p.lockstep_error = "no final simulator status (swarm-launch exit " + std::to_string(r.exit_code) + ")";
  } catch (const std::exception& e) {
    p.lockstep_error = e.what();
  }
}

}  // namespace

SweepPoint runPoint(const SweepOptions& opt, int agents) {
  SweepPoint p;
  p.agents = agents;
  timing::TimingOptions t;
  t.bin_dir = opt.bin_dir;
  t.scenario = opt.scenario;
  t.agents = agents;
  t.duration_s = opt.duration_s;
  t.sim_fifo = opt.sim_fifo;
  t.run_dir = opt.run_root + "/realtime-" + std::to_string(agents);
  t.report = false;  // the figures come from the log and /proc; swarm-report is not timed
  const timing::TimingResult r = timing::runTiming(t);
  fromTiming(r, p);
  if (opt.lockstep_duration_s > 0) lockstep(opt, agents, p);
  return p;
}

nlohmann::json pointJson(const SweepPoint& p) {
  nlohmann::json j{{"agents", p.agents},
                   {"physical_drones", p.physical},
                   {"error", p.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.error)},
                   {"realtime_factor", p.realtime_factor},
                   {"ticks", p.ticks},
                   {"deadline_misses", p.deadline_misses},
                   {"deadlines", p.deadlines},
                   {"deadlines_skipped", p.deadlines_skipped},
                   {"miss_rate", p.miss_rate},
                   {"tick_rate_min_hz", p.tick_rate_min_hz},
                   {"loop_rate_min_hz", p.loop_rate_min_hz},
                   {"lateness_p99_median_us", p.lateness_p99_median_us},
                   {"lateness_max_us", p.lateness_max_us},
                   {"bare_loop_lateness_p99_us", p.bare_lateness_p99_us},
                   {"end_to_end_p50_us", p.e2e_p50_us},
                   {"end_to_end_p99_us", p.e2e_p99_us},
                   {"receive_rate_per_agent_hz", {{"median", p.rx_median_hz}, {"max", p.rx_max_hz}}},
                   {"wakeups_per_agent_hz", {{"median", p.wakeups_median_hz}, {"max", p.wakeups_max_hz}}},
                   {"cpu_per_agent_cores", {{"median", p.cpu_median}, {"max", p.cpu_max}}},
                   {"vm_rss_per_agent_mb", {{"median", p.rss_median_mb}, {"max", p.rss_max_mb}}},
                   {"rss_anon_per_agent_mb", p.anon_median_mb},
                   {"pss_per_agent_mb", p.pss_median_mb},
                   {"sim_tick_cost_us", {{"mean", p.sim_tick_mean_us}, {"p99", p.sim_tick_p99_us}}},
                   {"sim_cpu_cores", p.sim_cpu},
                   {"sim_vm_rss_mb", p.sim_rss_mb},
                   {"logger_cpu_cores", p.logger_cpu},
                   {"total_cpu_cores", p.total_cpu},
                   {"messages",
                    {{"reported", p.msgs_reported},
                     {"missing", p.msgs_missing},
                     {"kernel_rcvbuf_drops", p.kernel_drops},
                     {"publish_failed", p.publish_failed},
                     {"seq_holes", p.seq_holes},
                     {"seq_late", p.seq_late},
                     {"seq_duplicate", p.seq_duplicate}}}};
  j["lockstep_sim_s_per_wall_s"] = p.lockstep_factor ? nlohmann::json(*p.lockstep_factor) : nlohmann::json(nullptr);
  if (!p.lockstep_error.empty()) j["lockstep_error"] = p.lockstep_error;
  return j;
}

}  // namespace swarm::bench
