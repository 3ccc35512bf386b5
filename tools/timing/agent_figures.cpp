#include "agent_figures.hpp"

#include <algorithm>
#include <cmath>

namespace swarm::timing {

std::vector<AgentFigures> agentFigures(const RunLog& log, const LaunchResult& run, int64_t from_wall_us,
                                       int64_t to_wall_us) {
  std::map<int, const AgentProcessLog*> latest;
  for (const auto& [key, p] : log.agents) {
    const AgentProcessLog*& l = latest[key.first];
    if (!l || (p.last && l->last && p.last->wall_utime > l->last->wall_utime)) l = &p;
  }
  std::vector<AgentFigures> out;
  for (const auto& [id, p] : latest) {
    if (!p->last) continue;
    const swarmmsg::agent_status_t& s = *p->last;
    AgentFigures f;
    f.id = id;
    f.pid = p->pid;
    f.done = p->done();
    f.realtime = p->realtime;
    f.ticks = s.ticks;
    f.deadline_misses = s.deadline_misses;
    f.deadlines_skipped = s.deadlines_skipped;
    f.tick_rate_hz = s.tick_rate_hz;
    f.period_mean_us = s.period_mean_us;
    f.period_p99_us = s.period_p99_us;
    f.period_max_us = s.period_max_us;
    f.lateness_p50_us = s.lateness_p50_us;
    f.lateness_p99_us = s.lateness_p99_us;
    f.lateness_max_us = s.lateness_max_us;
    f.compute_mean_us = s.compute_mean_us;
    f.compute_max_us = s.compute_max_us;
    f.msgs_received = s.msgs_received;
    f.msgs_sent = s.msgs_sent;
    f.msgs_lost = s.msgs_lost;
    f.msgs_rejected = s.msgs_rejected;
    f.msgs_late = s.msgs_late;
    f.msgs_duplicate = s.msgs_duplicate;
    f.msgs_publish_failed = s.msgs_publish_failed;
    if (p->first_running && p->last_running && p->last_running->wall_utime > p->first_running->wall_utime)
      f.receive_rate_hz = static_cast<double>(p->last_running->msgs_received - p->first_running->msgs_received) /
                          ((p->last_running->wall_utime - p->first_running->wall_utime) * 1e-6);
    auto t = run.processes.find("agent-" + std::to_string(id));
    if (t != run.processes.end() && t->second.pid == p->pid) {
      f.use = useIn(t->second, from_wall_us, to_wall_us);
      f.scheduling = schedulingText(t->second.detail);
      f.mlocked = t->second.detail.vm_lck_kb > 0;
      f.cpus = t->second.detail.cpus;
    }
    out.push_back(f);
  }
  return out;
}

Spread spreadOf(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.max = v.back();
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

FleetFigures fleetFigures(const std::vector<AgentFigures>& agents, double period_us) {
  FleetFigures f;
  f.agents = static_cast<int>(agents.size());
  std::vector<double> rate, tick_rate, p99err, late50, late99, comp, rx, cpu, wake, rss, anon, pss;
  f.loop_rate_min_hz = f.tick_rate_min_hz = agents.empty() ? 0 : 1e300;
  for (const AgentFigures& a : agents) {
    f.ticks += a.ticks;
    f.deadline_misses += a.deadline_misses;
    f.deadlines_skipped += a.deadlines_skipped;
    f.msgs_lost += a.msgs_lost;
    f.msgs_late += a.msgs_late;
    f.msgs_duplicate += a.msgs_duplicate;
    f.msgs_publish_failed += a.msgs_publish_failed;
    tick_rate.push_back(a.tick_rate_hz);
    f.tick_rate_min_hz = std::min(f.tick_rate_min_hz, a.tick_rate_hz);
    const double hz = a.period_mean_us > 0 ? 1e6 / a.period_mean_us : 0;
    rate.push_back(hz);
    f.loop_rate_min_hz = std::min(f.loop_rate_min_hz, hz);
    p99err.push_back(std::fabs(a.period_p99_us - period_us));
    f.period_max_us = std::max(f.period_max_us, a.period_max_us);
    late50.push_back(a.lateness_p50_us);
    late99.push_back(a.lateness_p99_us);
    f.lateness_max_us = std::max(f.lateness_max_us, a.lateness_max_us);
    comp.push_back(a.compute_mean_us);
    f.compute_max_us = std::max(f.compute_max_us, a.compute_max_us);
    rx.push_back(a.receive_rate_hz);
    if (a.use) {
      cpu.push_back(a.use->cpu_cores);
      wake.push_back(a.use->wakeups_per_s);
      rss.push_back(a.use->vm_rss_kb / 1024.0);
      anon.push_back(a.use->rss_anon_kb / 1024.0);
      if (a.use->pss_kb >= 0) pss.push_back(a.use->pss_kb / 1024.0);
    }
    ++f.realtime_reported[a.realtime.empty() ? "(not reported)" : a.realtime];
    if (!a.scheduling.empty()) ++f.scheduling_seen[a.scheduling];
    if (!a.cpus.empty()) ++f.cpus_seen[a.cpus];
    f.mlocked += a.mlocked;
    f.not_done += !a.done;
  }
  f.deadlines = f.ticks + f.deadlines_skipped;
  f.miss_rate = f.deadlines > 0 ? static_cast<double>(f.deadline_misses) / static_cast<double>(f.deadlines) : 0;
  f.tick_rate_hz = spreadOf(tick_rate);
  f.loop_rate_hz = spreadOf(rate).mean;
  f.period_p99_error_us = spreadOf(p99err);
  f.lateness_p50_us = spreadOf(late50);
  f.lateness_p99_us = spreadOf(late99);
  f.compute_mean_us = spreadOf(comp);
  f.receive_rate_hz = spreadOf(rx);
  f.cpu_cores = spreadOf(cpu);
  f.wakeups_per_s = spreadOf(wake);
  f.vm_rss_mb = spreadOf(rss);
  f.rss_anon_mb = spreadOf(anon);
  f.pss_mb = spreadOf(pss);
  return f;
}

}  // namespace swarm::timing
